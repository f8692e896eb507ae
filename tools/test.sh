#!/usr/bin/env bash
# Quick start, step 2: every test, in the release build and in the ASan+UBSan build.
# Usage: tools/test.sh [release|asan ...]   (default: release asan)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
presets=("$@")
((${#presets[@]})) || presets=(release asan)
jobs=$(nproc)
for preset in "${presets[@]}"; do
  echo "=== gazelight: building preset '$preset'"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  echo "=== gazelight: testing preset '$preset'"
  ctest --preset "$preset" -j"$jobs"
done
echo "=== gazelight: all tests passed in: ${presets[*]}"
