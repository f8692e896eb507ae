#!/usr/bin/env bash
# Quick start, step 1: install dependencies, build the release preset, run the main demo headless.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
mkdir -p out
build/release/apps/gazelight render scenes/demo.json --out out/demo.png --width 640 --height 480
