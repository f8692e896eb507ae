#!/usr/bin/env bash
# Regenerates the golden images in tests/golden/ from the current rasterizer.
# Run it only after an intended change of the output, then look at every changed PNG before
# committing it (git diff --stat tests/golden; open the files).
# Usage: tools/update-golden.sh [build-dir]   (default: build/release, configured if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build/release}
if [[ ! -f "$build_dir/build.ninja" && ! -f "$build_dir/Makefile" ]]; then
  cmake --preset release >/dev/null
  build_dir=build/release
fi
cmake --build "$build_dir" --target raster_golden_tests
# check_golden() writes tests/golden/<name>.png instead of comparing when this is set.
GAZELIGHT_UPDATE_GOLDEN=1 ctest --test-dir "$build_dir" -L golden --output-on-failure
echo "Regenerated golden images:"
git status --short -- tests/golden || ls -l tests/golden
