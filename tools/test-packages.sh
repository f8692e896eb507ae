#!/usr/bin/env bash
# Installs the Debian packages of tools/package.sh where a user would: in a minimal Debian 12 root
# of the package's architecture (debootstrap; arm64 and armhf run under qemu-user-static through
# binfmt_misc), with apt from the .deb file, then renders a scene with the installed CLI.
# Per architecture:
#   1. apt-get install ./gazelight_*.deb: the CLI pulls only the libraries dpkg-shlibdeps found
#      (no Mesa, LLVM or SDL2 appears in the root);
#   2. gazelight hmd list, and gazelight run helicopter --frames 5 --display png:DIR writes PNGs;
#   3. apt-get install ./gazelight-gles_*.deb, and gazelight-gears draws into PNGs through the
#      installed libGLESv1_CM and libEGL;
#   4. where they are made (amd64): gazelight-bench, and gazelight bench prints its Mesa rows;
#      gazelight-window, and --display window presents frames (SDL2's offscreen driver).
# Usage (as root): tools/test-packages.sh [--roots-only] [amd64|arm64|armhf|all ...]   (default: all)
#   --roots-only: only make the cached roots (no packages needed)
# The .deb files come from build/packages/<arch>/ (tools/package.sh release|aarch64|armhf). The
# debootstrapped roots are cached in build/package-roots/<arch>/base and copied afresh to
# build/package-roots/<arch>/run for each test, which is left there to look at. The mirror is the
# one this machine's apt uses, and the root gets this machine's apt sources (bookworm with its
# updates and security suites). A binfmt_misc entry this script registers is removed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

roots_only=0
if [[ ${1:-} == --roots-only ]]; then roots_only=1; shift; fi
archs=("$@")
((${#archs[@]})) || archs=(all)
if [[ " ${archs[*]} " == *" all "* ]]; then archs=(amd64 arm64 armhf); fi

fail() { echo "test-packages: $*" >&2; exit 1; }
((EUID == 0)) || fail "needs root (debootstrap, chroot)"
# debootstrap, and qemu-user-static for the ARM roots (beside tools/install-cross-deps.sh's
# dynamically linked qemu-user, which cannot start programs inside a chroot).
tools=(debootstrap file)
[[ " ${archs[*]} " == *" arm"* ]] && tools+=(qemu-user-static)
source tools/install-missing-packages.sh
install_missing_packages "package test tools" "${tools[@]}"

# The mirror this machine's apt uses (deb822 sources, or a one-line sources.list).
mirror=$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\).*/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null |
         grep -v -- '-security' | head -n1 || true)
if [[ -z $mirror && -f /etc/apt/sources.list ]]; then
  mirror=$(awk '$1 == "deb" && $0 !~ /security/ { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' \
           /etc/apt/sources.list)
fi
[[ -n $mirror ]] || fail "no Debian mirror found in /etc/apt/sources.list{,.d}"

mounted=()
registered=()
binfmt_mounted=0
cleanup() {
  local m
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  for m in "${registered[@]}"; do echo -1 >"/proc/sys/fs/binfmt_misc/$m" 2>/dev/null || true; done
  ((binfmt_mounted == 0)) || umount /proc/sys/fs/binfmt_misc 2>/dev/null || true
}
trap cleanup EXIT

# Deletes a root, first unmounting whatever is mounted inside it (debootstrap mounts /proc and /sys
# in the root it makes; one it left behind must not be walked by rm).
remove_root() {
  local root m
  [[ -e $1 ]] || return 0
  root=$(realpath "$1")
  while read -r m; do umount -l "$m" 2>/dev/null || true; done < <(awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/mounts | sort -r)
  rm -rf --one-file-system "$root"
}

# arm64/armhf programs start through qemu-user-static: a binfmt_misc entry with the F flag (the
# interpreter is opened when registered, so it also runs inside the chroot).
ensure_binfmt() {
  local name=$1
  if [[ ! -e /proc/sys/fs/binfmt_misc/register ]]; then
    mount -t binfmt_misc binfmt_misc /proc/sys/fs/binfmt_misc
    binfmt_mounted=1
  fi
  [[ -e /proc/sys/fs/binfmt_misc/$name ]] && return 0
  local conf=/usr/lib/binfmt.d/$name.conf
  [[ -f $conf ]] || fail "$conf is missing: apt-get install qemu-user-static"
  cat "$conf" >/proc/sys/fs/binfmt_misc/register
  registered+=("$name")
}

in_root() {   # in_root ROOT COMMAND...: runs COMMAND in the chroot with a plain environment
  local root=$1
  shift
  chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LC_ALL=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive "$@"
}

results=()
for arch in "${archs[@]}"; do
  case "$arch" in
    amd64) binfmt='' qemu_cpu='' ;;
    arm64) binfmt=qemu-aarch64 qemu_cpu=cortex-a53 ;;
    armhf) binfmt=qemu-arm qemu_cpu=cortex-a7 ;;
    *) fail "unknown architecture '$arch' (expected amd64, arm64, armhf or all)" ;;
  esac
  debs=build/packages/$arch
  cli_deb=$(ls "$debs"/gazelight_*_"$arch".deb 2>/dev/null | head -n1 || true)
  gles_deb=$(ls "$debs"/gazelight-gles_*_"$arch".deb 2>/dev/null | head -n1 || true)
  ((roots_only)) || [[ -n $cli_deb && -n $gles_deb ]] ||
    fail "no gazelight and gazelight-gles packages in $debs: run tools/package.sh first"
  [[ -z $binfmt ]] || ensure_binfmt "$binfmt"

  dir=build/package-roots/$arch
  base=$dir/base
  run=$dir/run
  arch_start=$SECONDS
  if [[ ! -f $base/.gazelight-root-ready ]]; then
    echo "=== gazelight: debootstrap of a Debian 12 $arch root into $base (from $mirror)"
    remove_root "$base"
    mkdir -p "$dir"
    debootstrap --arch="$arch" --variant=minbase bookworm "$base" "$mirror" >"$dir/debootstrap.log" 2>&1 ||
      { tail -n 20 "$dir/debootstrap.log" >&2; fail "debootstrap $arch failed (log: $dir/debootstrap.log)"; }
    rm -f "$base"/etc/apt/sources.list
    cp -a /etc/apt/sources.list.d/. "$base"/etc/apt/sources.list.d/ 2>/dev/null || true
    [[ ! -f /etc/apt/sources.list ]] || cp /etc/apt/sources.list "$base"/etc/apt/sources.list
    cp /etc/resolv.conf "$base"/etc/resolv.conf
    in_root "$base" apt-get update -q >"$dir/apt-update.log" 2>&1 ||
      { tail -n 20 "$dir/apt-update.log" >&2; fail "apt-get update in the $arch root failed"; }
    in_root "$base" apt-get clean
    touch "$base/.gazelight-root-ready"
    echo "=== gazelight: $arch root made in $((SECONDS - arch_start)) s"
  fi
  made=$((SECONDS - arch_start))
  if ((roots_only)); then
    results+=("$arch: root $( ((made > 0)) && echo "made in ${made} s" || echo cached) in $base")
    continue
  fi

  test_start=$SECONDS
  remove_root "$run"
  cp -a "$base" "$run"
  cp /etc/resolv.conf "$run"/etc/resolv.conf
  mount -t proc proc "$run/proc"
  mounted+=("$PWD/$run/proc")
  mkdir -p "$run/tmp/debs"
  cp "$debs"/*.deb "$run/tmp/debs/"

  echo "=== gazelight: $arch: apt-get install ./$(basename "$cli_deb")"
  in_root "$run" apt-get install -y --no-install-recommends "./tmp/debs/$(basename "$cli_deb")" \
    >"$dir/install.log" 2>&1 || { tail -n 30 "$dir/install.log" >&2; fail "$arch: installing gazelight failed"; }
  sed -n '/^The following NEW packages/,/^[0-9]* upgraded/p' "$dir/install.log" | sed 's/^/  /'
  # What the CLI pulled in: none of the bench's or the window's libraries.
  unwanted=$(in_root "$run" dpkg-query -W -f '${Package}\n' | grep -E '^(libosmesa|libllvm|libsdl2|libgl1|libegl|libgles)' || true)
  [[ -z $unwanted ]] || fail "$arch: installing gazelight pulled in: $unwanted"

  profiles=$(in_root "$run" gazelight hmd list) || fail "$arch: gazelight hmd list failed"
  grep -q v8 <<<"$profiles" || fail "$arch: gazelight hmd list names no v8 profile: $profiles"
  echo "  gazelight hmd list: $(wc -l <<<"$profiles") lines"
  run_start=$SECONDS
  in_root "$run" env ${qemu_cpu:+QEMU_CPU=$qemu_cpu} \
    gazelight run helicopter --frames 5 --display png:/tmp/out >"$dir/run.log" 2>&1 ||
    { tail -n 20 "$dir/run.log" >&2; fail "$arch: gazelight run helicopter failed"; }
  pngs=$(find "$run/tmp/out" -name '*.png' -size +0 | wc -l)
  ((pngs > 0)) || fail "$arch: gazelight run helicopter wrote no PNG into /tmp/out"
  file -b "$(find "$run/tmp/out" -name '*.png' | head -n1)" | grep -q '^PNG image data' ||
    fail "$arch: /tmp/out holds no valid PNG"
  echo "  gazelight run helicopter --frames 5: $pngs PNG files in $((SECONDS - run_start)) s"

  echo "=== gazelight: $arch: apt-get install ./$(basename "$gles_deb")"
  in_root "$run" apt-get install -y --no-install-recommends "./tmp/debs/$(basename "$gles_deb")" \
    >"$dir/install-gles.log" 2>&1 || { tail -n 30 "$dir/install-gles.log" >&2; fail "$arch: installing gazelight-gles failed"; }
  in_root "$run" env ${qemu_cpu:+QEMU_CPU=$qemu_cpu} \
    gazelight-gears --hmd v8 --frames 2 --display png:/tmp/gears >"$dir/gears.log" 2>&1 ||
    { tail -n 20 "$dir/gears.log" >&2; fail "$arch: gazelight-gears failed"; }
  gears=$(find "$run/tmp/gears" -name '*.png' -size +0 | wc -l)
  ((gears > 0)) || fail "$arch: gazelight-gears wrote no PNG into /tmp/gears"
  echo "  gazelight-gears --frames 2: $gears PNG files"

  # The packages made for amd64 only: the Mesa rows of the bench, and the preview window (SDL2's
  # offscreen driver: no display server in the root).
  bench_deb=$(ls "$debs"/gazelight-bench_*_"$arch".deb 2>/dev/null | head -n1 || true)
  if [[ -n $bench_deb ]]; then
    echo "=== gazelight: $arch: apt-get install ./$(basename "$bench_deb")"
    in_root "$run" apt-get install -y --no-install-recommends "./tmp/debs/$(basename "$bench_deb")" \
      >"$dir/install-bench.log" 2>&1 || { tail -n 30 "$dir/install-bench.log" >&2; fail "$arch: installing gazelight-bench failed"; }
    in_root "$run" sh -c 'cd /tmp && gazelight bench --frames 3 --warmup 1 --rounds 1' >"$dir/bench.log" 2>&1 ||
      { tail -n 20 "$dir/bench.log" >&2; fail "$arch: gazelight bench failed"; }
    mesa_rows=$(grep -cE '^ *Mesa (llvmpipe|softpipe)( [^ ]+)? +[0-9]+\.[0-9]+ ' "$dir/bench.log" || true)
    ((mesa_rows > 0)) || { tail -n 20 "$dir/bench.log" >&2; fail "$arch: gazelight bench printed no Mesa row"; }
    echo "  gazelight bench --frames 3: $mesa_rows Mesa rows"
  fi
  window_deb=$(ls "$debs"/gazelight-window_*_"$arch".deb 2>/dev/null | head -n1 || true)
  if [[ -n $window_deb ]]; then
    echo "=== gazelight: $arch: apt-get install ./$(basename "$window_deb")"
    in_root "$run" apt-get install -y --no-install-recommends "./tmp/debs/$(basename "$window_deb")" \
      >"$dir/install-window.log" 2>&1 || { tail -n 30 "$dir/install-window.log" >&2; fail "$arch: installing gazelight-window failed"; }
    in_root "$run" sh -c 'cd /tmp && SDL_VIDEODRIVER=offscreen gazelight run helicopter --frames 2 --display window' \
      >"$dir/window.log" 2>&1 || { tail -n 20 "$dir/window.log" >&2; fail "$arch: gazelight run --display window failed"; }
    grep -q '^frames presented: 2;' "$dir/window.log" || { tail -n 20 "$dir/window.log" >&2; fail "$arch: the window presented no frames"; }
    echo "  gazelight run --display window (SDL offscreen): 2 frames presented"
  fi

  umount -l "$PWD/$run/proc"
  unset 'mounted[-1]'
  results+=("$arch: passed (root $( ((made > 0)) && echo "made in ${made} s" || echo cached), test $((SECONDS - test_start)) s)")
done

echo "=== gazelight: package install tests"
printf '  %s\n' "${results[@]}"
