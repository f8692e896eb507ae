#!/usr/bin/env bash
# Instructions per stereo frame of the helicopter demo at V8 size (2 × 640×480, one render thread), on
# aarch64, armhf and x86-64, counted by the project's qemu-user plugin (tools/qemu-insncount/): qemu's
# timings mean nothing, its count of executed guest instructions is exact and repeatable. The x86
# build runs under qemu-x86_64 with the same plugin, so all three are counted the same way.
#
# Per frame = (count with 2N measured frames − count with N) / N: start-up, scene loading and the
# warm-up frames cancel out. The ARM builds are the cross presets (tools/test-arm.sh builds them).
#
# Usage: tools/arm-insncount.sh [N]   (default N = 10); prints a markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-10}
plugin=build/qemu-insncount/libinsncount.so
mkdir -p "$(dirname "$plugin")"
gcc -O2 -Wall -Wextra -shared -fPIC -fvisibility=hidden tools/qemu-insncount/insncount.c -o "$plugin"

# count QEMU BUILD_DIR FRAMES: instructions of one bench run
count() {
  local qemu=$1 build=$2 n=$3
  "$qemu" -plugin "$plugin" -L / "$build/apps/gazelight" bench --scene helicopter --hmd v8 --threads 1 \
    --no-mesa --warmup 3 --frames "$n" --rounds 1 2>&1 >/dev/null | sed -n 's/^insncount: //p'
}

echo "| build | qemu | instructions per stereo frame |"
echo "|---|---|---|"
for spec in "x86-64 (SSE2):qemu-x86_64:build/release" "aarch64 (Cortex-A53):qemu-aarch64:build/aarch64" \
            "armhf (Cortex-A7 NEON):qemu-arm:build/armhf"; do
  IFS=: read -r name qemu build <<<"$spec"
  if [[ ! -x $build/apps/gazelight ]]; then
    echo "arm-insncount: $build/apps/gazelight is missing: build it first (cmake --build --preset ${build#build/})" >&2
    exit 1
  fi
  one=$(count "$qemu" "$build" "$frames")
  two=$(count "$qemu" "$build" $((2 * frames)))
  [[ -n $one && -n $two ]] || { echo "arm-insncount: no count from $qemu (plugin not loaded?)" >&2; exit 1; }
  echo "| $name | $qemu | $(((two - one) / frames)) |"
done
