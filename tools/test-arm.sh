#!/usr/bin/env bash
# Cross-builds gazelight for ARM (cmake/toolchains/, presets aarch64 and armhf), runs the unit test
# suite through ctest under qemu-user, and checks that the ARM builds render the same bytes as the
# x86 build: `gazelight render` of the demo scenes and three frames of `gazelight run` (the golden
# tests in tests/raster compare against tests/golden/*.png, made on x86, inside the suite).
#
# Not run on ARM (excluded by the presets' test filter):
#   hil   boots an x86-64 Debian kernel under qemu-system-x86_64 (the tests are not even configured);
#   lint  clang-format / clang-tidy check sources, not the target: the x86 build runs them;
#   window the SDL2 preview window under Xvfb: the board builds have no SDL2 (fbdev/KMS only).
#
# Usage: tools/test-arm.sh [aarch64|armhf ...]   (default: aarch64 armhf)
# GAZELIGHT_X86_BUILD: the x86 build directory that renders the reference images (default
# build/release; configured as a release build if it does not exist, only the CLI is built).
# GAZELIGHT_X86_CLI: an already built x86 `gazelight` to use instead (nothing is built for x86).
# At the end it prints wall and CPU time (user + sys of everything it ran) per phase.
set -euo pipefail
cd "$(dirname "$0")/.."

targets=("$@")
((${#targets[@]})) || targets=(aarch64 armhf)
for target in "${targets[@]}"; do
  [[ $target == aarch64 || $target == armhf ]] || {
    echo "test-arm: unknown target '$target' (expected aarch64 or armhf)" >&2
    exit 2
  }
done
jobs=$(nproc)
x86_build=${GAZELIGHT_X86_BUILD:-build/release}
# children_cpu: CPU seconds (user + sys) of this script's finished child processes so far (cutime and
# cstime of /proc/$$/stat; a command substitution's own `times` would only see the subshell's)
children_cpu() { awk -v hz="$(getconf CLK_TCK)" '{ printf "%d", ($16 + $17) / hz }' "/proc/$$/stat"; }
phase_start=$SECONDS
phase_cpu=$(children_cpu)
timing=()
phase_done() { # phase_done NAME: records the wall and CPU time since the previous phase
  local cpu
  cpu=$(children_cpu)
  timing+=("$(printf '%-28s %5d s wall %6d s CPU' "$1" $((SECONDS - phase_start)) $((cpu - phase_cpu)))")
  phase_start=$SECONDS
  phase_cpu=$cpu
}

tools/install-cross-deps.sh "${targets[@]}"
phase_done "install"

x86_cli=${GAZELIGHT_X86_CLI:-}
if [[ -n $x86_cli ]]; then
  [[ -x $x86_cli ]] || { echo "test-arm: GAZELIGHT_X86_CLI=$x86_cli is not an executable" >&2; exit 2; }
else
  echo "=== gazelight: x86 reference CLI in $x86_build"
  [[ -f $x86_build/CMakeCache.txt ]] || cmake -S . -B "$x86_build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$x86_build" --target gazelight -j"$jobs"
  x86_cli=$x86_build/apps/gazelight
  phase_done "x86 CLI build"
fi

# render_outputs CLI DIR: the images compared between x86 and ARM, written under DIR.
render_outputs() {
  local cli=$1 dir=$2
  rm -rf "$dir"
  mkdir -p "$dir"
  "$cli" render scenes/demo.json --out "$dir/demo.png" >/dev/null
  "$cli" render scenes/lit-demo.json --out "$dir/lit-demo-float.png" >/dev/null
  "$cli" render scenes/lit-demo.json --lighting fixed --out "$dir/lit-demo-fixed.png" >/dev/null
  "$cli" run scenes/helicopter.json --frames 3 --out "$dir/helicopter" >/dev/null
  rm -f "$dir/helicopter/latency.txt" "$dir/helicopter/latency.png" # timings, not output
}

failed=()
for target in "${targets[@]}"; do
  build=build/$target
  echo "=== gazelight: building preset '$target'"
  cmake --preset "$target" >/dev/null
  cmake --build --preset "$target" -j"$jobs"
  phase_done "$target build"

  echo "=== gazelight: testing preset '$target' under qemu-user"
  ctest --preset "$target" -j"$jobs" || failed+=("$target: ctest")
  phase_done "$target ctest"

  echo "=== gazelight: $target renders the same bytes as x86"
  compare=$build/arm-compare
  render_outputs "$x86_cli" "$compare/x86"
  render_outputs "$build/emulated/gazelight" "$compare/$target"
  expected=$(cd "$compare/x86" && find . -name '*.png' | sort)
  frames=$(cd "$compare/x86" && find helicopter -name 'frame*.png' | wc -l)
  [[ $(echo "$expected" | wc -l) -ge 6 && $frames -ge 3 ]] ||
    failed+=("$target: expected 3 rendered images and at least 3 frames, got: $expected")
  for image in $expected; do
    if cmp "$compare/x86/$image" "$compare/$target/$image"; then
      echo "identical: $image"
    else
      failed+=("$target: $compare/$target/$image differs from $compare/x86/$image")
    fi
  done
  phase_done "$target image comparison"
done

echo "=== gazelight: wall time per phase"
printf '%s\n' "${timing[@]}"
if ((${#failed[@]})); then
  printf 'FAILED: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "=== gazelight: ARM builds pass their tests and match x86 bit for bit: ${targets[*]}"
