#!/usr/bin/env bash
# Quick start, step 1: install dependencies, build the release preset, run the helicopter demo
# headless (PNG frames and a latency summary under out/helicopter).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
# The main job: the helicopter scene over its whole scripted head path (10 s at the V8's 60 Hz = 600
# stereo frames), view-dependent lighting on, headless: every 5th side-by-side frame as PNG under
# out/helicopter, then the per-frame latency summary (also out/helicopter/latency.txt and .png).
build/release/apps/gazelight run scenes/helicopter.json --display png:out/helicopter,every=5 --out out/helicopter
