#!/usr/bin/env bash
# Fuzzes one parser, or every one, with libFuzzer under ASan and UBSan (fuzz/, docs/reliability.md).
# Usage: tools/fuzz.sh TARGET|all SECONDS [LIBFUZZER_ARGS...]
# Builds the fuzz preset (build/fuzz, clang-14) when needed, then runs build/fuzz/fuzz/fuzz_TARGET
# single-process on fuzz/corpus/TARGET (read only: new inputs go to build/fuzz/corpus/TARGET) with
# -max_total_time=SECONDS, a 10 s timeout per input and a 2 GB RSS limit. A crash, leak, timeout
# or out-of-memory input is written to build/fuzz/findings/TARGET/ and the script exits non-zero;
# `all` runs every target for SECONDS each and reports every target with a finding.
# Environment: GAZELIGHT_FUZZ_BUILD_JOBS (default: nproc) for the build; GAZELIGHT_FUZZ_NO_BUILD=1
# uses the binaries as they are.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: tools/fuzz.sh TARGET|all SECONDS [LIBFUZZER_ARGS...]}
seconds=${2:?usage: tools/fuzz.sh TARGET|all SECONDS [LIBFUZZER_ARGS...]}
shift 2
build=build/fuzz
mapfile -t targets < <(sed -n '/^set(GAZELIGHT_FUZZ_TARGETS/,/)/p' fuzz/targets.cmake |
  sed 's/set(GAZELIGHT_FUZZ_TARGETS//; s/)//' | tr -s ' \n' '\n' | grep -v '^$')
if [[ $target != all ]] && ! printf '%s\n' "${targets[@]}" | grep -qx "$target"; then
  echo "fuzz: unknown target '$target'; targets: all ${targets[*]}" >&2
  exit 2
fi
if [[ ${GAZELIGHT_FUZZ_NO_BUILD:-0} != 1 ]]; then
  [[ -f $build/build.ninja ]] || cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j"${GAZELIGHT_FUZZ_BUILD_JOBS:-$(nproc)}"
fi

run_one() {
  local name=$1 findings=$build/findings/$1 work=$build/corpus/$1
  shift
  mkdir -p "$findings" "$work"
  local dict=()
  [[ -f fuzz/dict/$name.dict ]] && dict=(-dict="fuzz/dict/$name.dict")
  echo "=== fuzz: $name for ${seconds} s (findings: $findings)"
  # The first folder receives new inputs; the seeds in fuzz/corpus stay as committed.
  local status=0
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$build/fuzz/fuzz_$name" "$work" "fuzz/corpus/$name" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$@" >"$build/findings/$name.log" 2>&1 || status=$?
  grep -E '^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::|==[0-9]+==ERROR|SUMMARY|.*Test unit written)' \
    "$build/findings/$name.log" || true
  if ((status != 0)); then
    echo "fuzz: $name found a problem (exit $status); log: $build/findings/$name.log, inputs: $findings/" >&2
    return 1
  fi
}

failed=()
if [[ $target == all ]]; then
  for name in "${targets[@]}"; do run_one "$name" "$@" || failed+=("$name"); done
else
  run_one "$target" "$@" || failed+=("$target")
fi
if ((${#failed[@]})); then
  echo "fuzz: findings in: ${failed[*]} (make each a regression input: fuzz/regressions/TARGET/)" >&2
  exit 1
fi
echo "=== fuzz: no findings in: ${target/all/${targets[*]}}"
