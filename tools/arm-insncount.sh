#!/usr/bin/env bash
# Instructions per stereo frame of the helicopter demo at V8 size (2 × 640×480, one render thread), on
# x86-64, aarch64 and armhf, counted by the project's qemu-user plugin (tools/qemu-insncount/): qemu's
# timings mean nothing, its count of executed guest instructions is exact and repeatable. The x86
# build runs under qemu-x86_64 with the same plugin, so all three are counted the same way (qemu's
# default x86 CPU has no AVX, so glibc picks its SSE2 string and math functions, as the portable
# build's code is SSE2). The ARM builds run with the boards' -cpu (cortex-a53, cortex-a7).
#
# Per frame = (count(W warm-up + 1 + N frames) − count(W warm-up + 1 frame)) / N, W = 30: both runs
# load the scene and render the same first W + 1 frames of the head path, so the difference is
# exactly frames W+1 .. W+N (at 60 Hz; `gazelight bench`'s default window is frames 30..229).
# Also prints instructions per frame by module (the functions' own instructions grouped by
# namespace, gazelight::raster etc.; code in shared libraries, libc/libm/libstdc++, is one row).
#
# Usage: tools/arm-insncount.sh [N [x86-64|aarch64|armhf ...]]   (default: N = 50, as in
# docs/performance.md, and all three); prints two markdown tables. Builds: x86-64 build/release
# (or GAZELIGHT_X86_BUILD), ARM cmake --build --preset aarch64|armhf --target gazelight.
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-50}
shift || true
wanted=("$@")
((${#wanted[@]})) || wanted=(x86-64 aarch64 armhf)
[[ $frames =~ ^[1-9][0-9]*$ ]] || {
  echo "arm-insncount: N must be a positive number of frames, not '$frames'" >&2
  exit 2
}
warmup=30
plugin=build/qemu-insncount/libinsncount.so
work=build/qemu-insncount/runs
mkdir -p "$work"
if [[ ! $plugin -nt tools/qemu-insncount/insncount.c ]]; then
  gcc -O2 -Wall -Wextra -shared -fPIC -fvisibility=hidden tools/qemu-insncount/insncount.c -o "$plugin"
fi
command -v c++filt >/dev/null || { echo "arm-insncount: c++filt (binutils) is needed" >&2; exit 1; }

# count NAME QEMU CPU BUILD MEASURED: runs the bench once; $work/NAME-MEASURED.log is the plugin's
# output (kept: a log newer than the program and the plugin is reused, the count being exact).
count() {
  local name=$1 qemu=$2 cpu=$3 build=$4 measured=$5 log=$work/$1-$5.log
  if [[ $log -nt $build/apps/gazelight && $log -nt $plugin ]] && grep -q '^insncount: ' "$log"; then
    return 0
  fi
  local cpu_args=()
  [[ -n $cpu ]] && cpu_args=(-cpu "$cpu")
  if ! "$qemu" "${cpu_args[@]}" -plugin "$plugin,symbols=on" -L / "$build/apps/gazelight" bench \
    --scene helicopter --hmd v8 --threads 1 --no-mesa --warmup "$warmup" --frames "$measured" --rounds 1 \
    >/dev/null 2>"$log.part"; then
    echo "arm-insncount: $qemu $build/apps/gazelight bench failed:" >&2
    grep -v '^insncount' "$log.part" | tail -5 >&2
    exit 1
  fi
  grep -q '^insncount: ' "$log.part" || {
    echo "arm-insncount: no count from $qemu (plugin not loaded?), see $log.part" >&2
    exit 1
  }
  mv "$log.part" "$log"
}

# per_module LOG_ONE LOG_TWO: "module instructions-per-frame" lines from the per-function counts
per_module() {
  for log in "$1" "$2"; do sed -n 's/^insncount-symbol: //p' "$log" | c++filt | sed "s|^|$log |"; done |
    awk -v one="$1" -v n="$frames" '{
      log_file = $1; count = $2; $1 = ""; $2 = ""; name = substr($0, 3)
      module = "other (main program: std, glm, start-up)"
      if (name == "(shared libraries)") module = "shared libraries (libc, libm, libstdc++)"
      else if (match(name, /^([^ (]+ )?gazelight::[a-z_]+::/)) {
        module = substr(name, RSTART, RLENGTH - 2); sub(/^[^ (]+ /, "", module)
      }
      per_frame[module] += (log_file == one ? -count : count) / n
    }
    END { for (m in per_frame) printf "%s\t%.0f\n", m, per_frame[m] }'
}

specs=()
tags=()
for target in "${wanted[@]}"; do
  case $target in
    x86-64) specs+=("x86-64 (SSE2):qemu-x86_64::${GAZELIGHT_X86_BUILD:-build/release}") ;;
    aarch64) specs+=("aarch64 (Cortex-A53):qemu-aarch64:cortex-a53:build/aarch64") ;;
    armhf) specs+=("armhf (Cortex-A7 NEON):qemu-arm:cortex-a7:build/armhf") ;;
    *) echo "arm-insncount: unknown build '$target' (expected x86-64, aarch64 or armhf)" >&2; exit 2 ;;
  esac
  tags+=("$target")
done
names=()
totals=()
declare -A modules=()
for spec in "${specs[@]}"; do
  IFS=: read -r name qemu cpu build <<<"$spec"
  if [[ ! -x $build/apps/gazelight ]]; then
    echo "arm-insncount: $build/apps/gazelight is missing: build it first" \
      "(cmake --build $build --target gazelight)" >&2
    exit 1
  fi
  tag=${tags[${#names[@]}]}
  # The two runs are independent: side by side on two cores.
  count "$tag" "$qemu" "$cpu" "$build" 1 &
  first=$!
  count "$tag" "$qemu" "$cpu" "$build" $((1 + frames))
  wait "$first"
  one=$(sed -n 's/^insncount: //p' "$work/$tag-1.log")
  two=$(sed -n 's/^insncount: //p' "$work/$tag-$((1 + frames)).log")
  names+=("$name")
  totals+=("$(((two - one) / frames))")
  while IFS=$'\t' read -r module per_frame; do
    modules[$module]+="${modules[$module]:+ }$tag=$per_frame"
  done < <(per_module "$work/$tag-1.log" "$work/$tag-$((1 + frames)).log")
done

# millions TAG LIST: the value of TAG in "tag=value ..." in millions, or 0
millions() { awk -v tag="$1" '{ for (i = 1; i <= NF; ++i) if (index($i, tag "=") == 1)
  { printf "%.1f", substr($i, length(tag) + 2) / 1e6; found = 1 } } END { if (!found) printf "0" }' <<<"$2"; }

echo "Instructions per stereo frame (helicopter, V8 2×640×480, 1 thread, frames $((warmup + 1))..$((warmup + frames)))"
echo
echo "| build | instructions per stereo frame | vs ${names[0]%% *} |"
echo "|---|---|---|"
for i in "${!names[@]}"; do
  echo "| ${names[$i]} | $(awk -v t="${totals[$i]}" 'BEGIN { printf "%.1f M", t / 1e6 }') |" \
    "$(awk -v t="${totals[$i]}" -v r="${totals[0]}" 'BEGIN { printf "%.2f", t / r }') |"
done
echo
header="| module (own instructions, millions per frame) |"
rule="|---|"
for tag in "${tags[@]}"; do header+=" $tag |"; rule+="---|"; done
echo "$header"
echo "$rule"
for module in "${!modules[@]}"; do
  list=${modules[$module]}
  row="| $module |"
  for tag in "${tags[@]}"; do row+=" $(millions "$tag" "$list") |"; done
  echo "$(millions "${tags[-1]}" "$list")	$row" # sorted by the last build's count
done | sort -t$'\t' -k1,1 -g -r | cut -f2- | awk -F'|' '{ s = 0; for (i = 3; i < NF; ++i) s += $i; if (s >= 0.1) print }'
