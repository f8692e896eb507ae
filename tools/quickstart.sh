#!/usr/bin/env bash
# Quick start, step 1: install dependencies, build the release preset, run the helicopter demo
# headless (PNG frames and a latency summary under out/helicopter).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
# The main job: the helicopter scene over its scripted head path, view-dependent lighting on,
# headless to PNG frames under out/helicopter, then the per-frame latency summary.
build/release/apps/gazelight run scenes/helicopter.json --frames 120 --out out/helicopter
