#!/usr/bin/env bash
# Style checks: clang-format (every C++ file) and clang-tidy (every module and app source, with the
# compile commands of BUILD_DIR). Usage: tools/lint.sh format|tidy [BUILD_DIR [SHARD/SHARDS]]
# SHARD/SHARDS (e.g. 2/4) analyses only every SHARDS-th unity batch of sources from the SHARD-th on,
# one at a time,
# so that ctest can run the shards next to the other tests instead of one long test on every core.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: tools/lint.sh format|tidy [BUILD_DIR [SHARD/SHARDS]]}
build_dir=${2:-build/release}
shard=${3:-}
case "$mode" in
  format)
    # Existing files only: a tracked file deleted in the working tree is not there to check.
    git ls-files -co --exclude-standard '*.cpp' '*.hpp' '*.h' | grep -v '^build/' |
      while read -r f; do [ -f "$f" ] && echo "$f"; done | xargs clang-format --dry-run --Werror
    echo "clang-format: clean"
    ;;
  tidy)
    [ -f "$build_dir/compile_commands.json" ] || { echo "no $build_dir/compile_commands.json" >&2; exit 2; }
    jobs=$(nproc)
    shard_index=1
    shard_count=1
    if [ -n "$shard" ]; then
      [[ "$shard" =~ ^([0-9]+)/([0-9]+)$ ]] && ((BASH_REMATCH[1] >= 1 && BASH_REMATCH[1] <= BASH_REMATCH[2])) ||
        { echo "shard '$shard' is not K/N with 1 <= K <= N" >&2; exit 2; }
      shard_index=${BASH_REMATCH[1]}
      shard_count=${BASH_REMATCH[2]}
      jobs=1
    fi
    out=$(mktemp)
    # clang rejects libstdc++'s long double declarations under -mgeneral-regs-only (the fixed-point
    # lighting kernel's no-FPU guard, which GCC honours): analyse that file without the flag.
    database=$(mktemp -d)
    sed 's/ -mgeneral-regs-only//g' "$build_dir/compile_commands.json" >"$database/compile_commands.json"
    # Sources that compile with the same flags are linted in unity batches of 8, dealt round robin
    # over the shards (tools/tidy-batches.py: the shared headers are parsed once per batch, not
    # once per source). The batches live in a temporary directory, so the configuration is named.
    batches=$(mktemp -d)
    mapfile -t sources < <(git ls-files -co --exclude-standard '*.cpp' |
      grep -E '^(raster|lighting|platform|hmd|scene|engine|gles1|apps)/' | while read -r f; do [ -f "$f" ] && echo "$f"; done)
    command -v clang-tidy >/dev/null || { echo "clang-tidy is not installed (tools/install-deps.sh)" >&2; exit 2; }
    # Every step's failure is a lint failure: a missing or crashing clang-tidy, or no batch list,
    # must never read as "clean".
    list=$(mktemp)
    errors=$(mktemp)
    if ! python3 tools/tidy-batches.py "$database" "$batches" "$shard_index" "$shard_count" "${sources[@]}" >"$list"; then
      echo "clang-tidy: tools/tidy-batches.py failed" >&2
      exit 2
    fi
    [ -s "$list" ] || { echo "clang-tidy: no sources to analyse${shard:+ in shard $shard}" >&2; exit 2; }
    status=0
    xargs -r -P "$jobs" -n 1 clang-tidy --quiet --config-file=.clang-tidy -p "$batches" <"$list" >"$out" 2>"$errors" ||
      status=$?
    rm -rf "$database" "$batches" "$list"
    if grep -E "(warning|error):" "$out"; then
      echo "clang-tidy: findings above" >&2
      rm -f "$out" "$errors"
      exit 1
    fi
    if ((status != 0)); then
      # clang-tidy exits non-zero on errors (a source that does not compile), not on warnings.
      grep -v -E "^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter" "$errors" >&2 || true
      echo "clang-tidy: failed (exit status $status)" >&2
      rm -f "$out" "$errors"
      exit 1
    fi
    rm -f "$out" "$errors"
    echo "clang-tidy: clean${shard:+ (shard $shard)}"
    ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
