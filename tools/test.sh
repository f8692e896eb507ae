#!/usr/bin/env bash
# Quick start, step 2: every test, in the release build and in the ASan+UBSan build.
# Usage: tools/test.sh [release|asan|debug|aarch64|armhf ...]   (default: release asan)
# The ARM presets (aarch64, armhf) go through tools/test-arm.sh after the x86 ones: cross packages,
# cross build, the suite under qemu-user, and the images compared byte for byte with the x86 release
# build's CLI (build/release: already built when `release` is in the list, else only its CLI is built;
# GAZELIGHT_X86_BUILD=DIR takes another x86 release build directory instead).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
presets=("$@")
((${#presets[@]})) || presets=(release asan)
jobs=$(nproc)
arm_presets=()
for preset in "${presets[@]}"; do
  if [[ $preset == aarch64 || $preset == armhf ]]; then
    arm_presets+=("$preset")
    continue
  fi
  echo "=== gazelight: building preset '$preset'"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  echo "=== gazelight: testing preset '$preset'"
  ctest --preset "$preset" -j"$jobs"
done
if ((${#arm_presets[@]})); then
  GAZELIGHT_X86_BUILD=${GAZELIGHT_X86_BUILD:-build/release} tools/test-arm.sh "${arm_presets[@]}"
fi
echo "=== gazelight: all tests passed in: ${presets[*]}"
