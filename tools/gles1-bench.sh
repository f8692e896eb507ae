#!/usr/bin/env bash
# gazelight-gears through gazelight's GL ES 1.1 and through Mesa's (llvmpipe, LP_NUM_THREADS=0, EGL
# surfaceless pbuffer) on one CPU, alternating A B A B, each round FRAMES frames; prints each
# round's p50 and the median of the rounds' p50s with their ratio.
#   tools/gles1-bench.sh [BUILD_DIR] [ROUNDS] [FRAMES] [CPU]
set -euo pipefail
build=${1:-build/release}
rounds=${2:-5}
frames=${3:-600}
cpu=${4:-1}
gears=$build/apps/gles1_gears/gazelight-gears
mesa=$build/apps/gles1_gears/gazelight-gears-mesa
for program in "$gears" "$mesa"; do
  [ -x "$program" ] || { echo "gles1-bench: $program is not built (cmake --build $build)" >&2; exit 2; }
done
p50() { sed -n 's/^frame ms: p50 \([0-9.]*\) .*/\1/p'; }
ours=() theirs=()
for ((round = 1; round <= rounds; ++round)); do
  [ -t 2 ] && printf '\rround %d/%d' "$round" "$rounds" >&2
  ours+=("$(taskset -c "$cpu" "$gears" --pbuffer --frames "$frames" --times | p50)")
  theirs+=("$(EGL_PLATFORM=surfaceless LP_NUM_THREADS=0 MALLOC_TRIM_THRESHOLD_=268435456 \
    taskset -c "$cpu" "$mesa" --pbuffer --frames "$frames" --times | p50)")
done
[ -t 2 ] && printf '\r%20s\r' '' >&2
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
a=$(median "${ours[@]}")
b=$(median "${theirs[@]}")
echo "gazelight-gears, $frames frames x $rounds rounds on CPU $cpu (p50 ms per stereo frame)"
echo "  gazelight GL ES 1.1:           ${ours[*]}  median $a"
echo "  Mesa llvmpipe LP_NUM_THREADS=0: ${theirs[*]}  median $b"
awk -v a="$a" -v b="$b" 'BEGIN {printf "  gazelight / Mesa: %.3f (%.2fx)\n", a / b, b / a}'
