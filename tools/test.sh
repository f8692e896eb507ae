#!/usr/bin/env bash
# Quick start, step 2: every test, in the release build, the ASan+UBSan build and the two ARM cross
# builds (aarch64 Cortex-A53, armhf Cortex-A7) under qemu-user.
# Usage: tools/test.sh [release|asan|debug|fuzz|aarch64|armhf ...]
#        (default: release asan fuzz aarch64 armhf)
# With release in the list, its Debian packages are also made and installed in a debootstrapped
# Debian 12 amd64 root (tools/package.sh, tools/test-packages.sh amd64).
# The fuzz preset (clang-14, libFuzzer) builds the fuzz targets, replays their seeds and regression
# inputs, then fuzzes every target for GAZELIGHT_CI_FUZZ_SECONDS each (default 20: 14 targets, under
# 5 minutes of fuzzing; docs/reliability.md).
# The ARM presets (aarch64, armhf) go through tools/test-arm.sh after the x86 ones: cross packages,
# cross build, the suite under qemu-user, and the images compared byte for byte with the x86 release
# build's CLI (build/release: already built when `release` is in the list, else only its CLI is built;
# GAZELIGHT_X86_BUILD=DIR takes another x86 release build directory instead).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
presets=("$@")
((${#presets[@]})) || presets=(release asan fuzz aarch64 armhf)
jobs=$(nproc)
x86_presets=()
arm_presets=()
for preset in "${presets[@]}"; do
  if [[ $preset == aarch64 || $preset == armhf ]]; then arm_presets+=("$preset"); else x86_presets+=("$preset"); fi
done
# The cross packages (about 90 s of apt, mostly download and unpacking) install while the first x86
# preset builds; they are waited for before its tests, since hil.boot runs apt-get itself.
cross_install_pid=
cross_install_log=build/install-cross-deps.log
if ((${#arm_presets[@]})) && ((${#x86_presets[@]})); then
  mkdir -p build
  echo "=== gazelight: installing the ARM cross packages in the background (log: $cross_install_log)"
  tools/install-cross-deps.sh "${arm_presets[@]}" >"$cross_install_log" 2>&1 &
  cross_install_pid=$!
fi
finish_cross_install() {
  [[ -n $cross_install_pid ]] || return 0
  local status=0
  wait "$cross_install_pid" || status=$?
  cross_install_pid=
  cat "$cross_install_log"
  if ((status != 0)); then
    echo "test: installing the ARM cross packages failed (exit $status, log above)" >&2
    exit 1
  fi
}
for preset in "${x86_presets[@]}"; do
  echo "=== gazelight: building preset '$preset'"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  finish_cross_install
  echo "=== gazelight: testing preset '$preset'"
  ctest --preset "$preset" -j"$jobs"
  if [[ $preset == fuzz ]]; then
    echo "=== gazelight: fuzzing every target for ${GAZELIGHT_CI_FUZZ_SECONDS:-20} s"
    # A fixed seed: CI repeats the same mutations from the committed corpus, so a run fails on a
    # parser change, not on the luck of a draw (open-ended exploration is tools/fuzz.sh's job).
    GAZELIGHT_FUZZ_NO_BUILD=1 tools/fuzz.sh all "${GAZELIGHT_CI_FUZZ_SECONDS:-20}" -seed=1
  fi
done
# The release build's Debian packages installed with apt in a fresh Debian 12 amd64 root, as a user
# would (one to two minutes; the arm64 and armhf roots take minutes more under qemu-user, so they
# stay with tools/test-packages.sh: docs/hmd-setup.md, "Checking the packages").
if [[ " ${x86_presets[*]} " == *" release "* ]]; then
  echo "=== gazelight: installing the release build's Debian packages in a Debian 12 amd64 root"
  GAZELIGHT_PACKAGE_JOBS=$jobs tools/package.sh release
  tools/test-packages.sh amd64
fi
if ((${#arm_presets[@]})); then
  GAZELIGHT_X86_BUILD=${GAZELIGHT_X86_BUILD:-build/release} tools/test-arm.sh "${arm_presets[@]}"
fi
echo "=== gazelight: all tests passed in: ${presets[*]}"
