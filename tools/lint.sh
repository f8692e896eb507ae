#!/usr/bin/env bash
# Style checks: clang-format (every C++ file) and clang-tidy (every module and app source, with the
# compile commands of BUILD_DIR). Usage: tools/lint.sh format|tidy [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: tools/lint.sh format|tidy [BUILD_DIR]}
build_dir=${2:-build/release}
case "$mode" in
  format)
    # Existing files only: a tracked file deleted in the working tree is not there to check.
    git ls-files -co --exclude-standard '*.cpp' '*.hpp' '*.h' | grep -v '^build/' |
      while read -r f; do [ -f "$f" ] && echo "$f"; done | xargs clang-format --dry-run --Werror
    echo "clang-format: clean"
    ;;
  tidy)
    [ -f "$build_dir/compile_commands.json" ] || { echo "no $build_dir/compile_commands.json" >&2; exit 2; }
    out=$(mktemp)
    # clang rejects libstdc++'s long double declarations under -mgeneral-regs-only (the fixed-point
    # lighting kernel's no-FPU guard, which GCC honours): analyse that file without the flag.
    database=$(mktemp -d)
    sed 's/ -mgeneral-regs-only//g' "$build_dir/compile_commands.json" >"$database/compile_commands.json"
    git ls-files -co --exclude-standard '*.cpp' | grep -E '^(raster|lighting|platform|hmd|scene|engine|apps)/' |
      while read -r f; do [ -f "$f" ] && echo "$f"; done | xargs -P "$(nproc)" -n 4 clang-tidy --quiet -p "$database" >"$out" 2>/dev/null || true
    rm -rf "$database"
    if grep -E "(warning|error):" "$out"; then
      echo "clang-tidy: findings above" >&2
      rm -f "$out"
      exit 1
    fi
    rm -f "$out"
    echo "clang-tidy: clean"
    ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
