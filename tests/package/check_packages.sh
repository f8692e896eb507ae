#!/usr/bin/env bash
# The Debian packages of a build (cmake/GazelightPackaging.cmake), made by cpack into a scratch
# folder and checked: which packages, what each holds, and that each Depends is what its binaries
# need. The CLI's Depends must name the package of every library its ELF NEEDED entries list (looked
# up with dpkg -S in the build's multiarch library folders) and none of Mesa's, LLVM's or SDL2's.
# Usage: check_packages.sh BUILD_DIR WORK_DIR DEB_ARCH TRIPLET VERSION HAS_BENCH HAS_WINDOW
set -euo pipefail
build=$1 work=$2 arch=$3 triplet=$4 version=$5 has_bench=$6 has_window=$7
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
for tool in cpack dpkg-deb dpkg-shlibdeps dpkg readelf file; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (tools/install-deps.sh installs it)" >&2; exit 1; }
done

# Every install rule names a component: a rule without one would be in no package.
unspecified=$(grep -rl --include=cmake_install.cmake 'STREQUAL "Unspecified"' "$build" || true)
[[ -z $unspecified ]] || fail "install rules without a COMPONENT (in no package): $unspecified"

rm -rf "$work"
mkdir -p "$work"
(cd "$build" && cpack --config CPackConfig.cmake -B "$work") >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; echo "FAIL: cpack failed" >&2; exit 1; }

expected=(gazelight gazelight-gles gazelight-dev)
[[ $has_bench == 1 ]] && expected+=(gazelight-bench)
[[ $has_window == 1 ]] && expected+=(gazelight-window)
made=$(cd "$work" && ls -- *.deb | sort | tr '\n' ' ')
want=$(for p in "${expected[@]}"; do echo "${p}_${version}-1_${arch}.deb"; done | sort | tr '\n' ' ')
[[ $made == "$want" ]] || fail "cpack made [$made], expected [$want]"

deb() { echo "$work/${1}_${version}-1_${arch}.deb"; }
# Each package's file list and Depends, read once into files (grep -q on a pipe would end the
# pipe's writer early, which pipefail reports as a failure).
for p in "${expected[@]}"; do
  [[ -f $(deb "$p") ]] || continue
  dpkg-deb -c "$(deb "$p")" | awk '{print $6}' | sed 's|^\./|/|' >"$work/$p.files"
  dpkg-deb -f "$(deb "$p")" Depends | tr ',' '\n' | sed 's/^ *//' >"$work/$p.depends"
done
depends() { paste -sd, "$work/$1.depends" | sed 's/,/, /g'; }
has_file() { grep -qx -- "$2" "$work/$1.files" || fail "$1 lacks $2"; }
lacks_match() { ! grep -qE -- "$2" "$work/$1.files" || fail "$1 holds files matching $2: $(grep -E -- "$2" "$work/$1.files" | head -n3 | tr '\n' ' ')"; }
depends_on() {   # the exact entry ("gazelight (= 0.1.0-1)") or a package name with any version
  grep -qxF -- "$2" "$work/$1.depends" || grep -qxF -- "$2" < <(sed 's/ (.*//' "$work/$1.depends") ||
    fail "$1 Depends lacks '$2': $(depends "$1")"
}
same_version="gazelight (= ${version}-1)"

for p in "${expected[@]}"; do
  [[ -f $(deb "$p") ]] || continue
  [[ $(dpkg-deb -f "$(deb "$p")" Architecture) == "$arch" ]] || fail "$p is not Architecture: $arch"
  [[ $(dpkg-deb -f "$(deb "$p")" Version) == "${version}-1" ]] || fail "$p is not Version: ${version}-1"
done

if [[ -f $(deb gazelight) ]]; then
  has_file gazelight /usr/bin/gazelight
  has_file gazelight /usr/share/gazelight/scenes/helicopter.json
  has_file gazelight /usr/share/gazelight/scenes/head-paths/office_lookaround.csv
  lacks_match gazelight '^/usr/(include|lib)/|\.py$|gazelight-bench-mesa|gazelight-display-sdl'
  # Depends from the binary: the package of every NEEDED library, and nothing heavy.
  mkdir -p "$work/cli"
  dpkg-deb -x "$(deb gazelight)" "$work/cli"
  cli_depends=$(depends gazelight)
  echo "gazelight Depends: $cli_depends"
  if grep -qiE 'osmesa|llvm|sdl|libgl|libegl|libgles' <<<"$cli_depends"; then
    fail "gazelight Depends names Mesa, LLVM or SDL2: $cli_depends"
  fi
  grep -q ELF <<<"$(file -b "$work/cli/usr/bin/gazelight")" || fail "/usr/bin/gazelight is no ELF file"
  needed=$(readelf -d "$work/cli/usr/bin/gazelight" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
  [[ -n $needed ]] || fail "/usr/bin/gazelight lists no NEEDED libraries"
  for soname in $needed; do
    owner=
    for dir in /usr/lib/$triplet /lib/$triplet; do
      [[ -e $dir/$soname ]] || continue
      owner=$(dpkg -S "$dir/$soname" 2>/dev/null | head -n1 | cut -d: -f1) && [[ -n $owner ]] && break
    done
    [[ -n $owner ]] || { fail "no package holds $soname in /usr/lib/$triplet or /lib/$triplet"; continue; }
    depends_on gazelight "$owner"
  done
fi

if [[ -f $(deb gazelight-gles) ]]; then
  has_file gazelight-gles /usr/lib/gazelight/libGLESv1_CM.so.1
  has_file gazelight-gles /usr/lib/gazelight/libEGL.so.1
  has_file gazelight-gles /usr/bin/gazelight-gears
  # gazelight's own libGLESv1_CM and libEGL, never Mesa's (libgles1, libegl1).
  if grep -qE '^(libgles1|libegl1)( |$)' "$work/gazelight-gles.depends"; then
    fail "gazelight-gles Depends names Mesa's GL ES: $(depends gazelight-gles)"
  fi
fi

if [[ -f $(deb gazelight-dev) ]]; then
  depends_on gazelight-dev "$same_version"
  has_file gazelight-dev /usr/lib/cmake/gazelight/gazelightConfig.cmake
  has_file gazelight-dev /usr/lib/libgazelight_raster.a
  has_file gazelight-dev /usr/include/gazelight/raster/rasterizer.hpp
  lacks_match gazelight-dev '^/usr/bin/|^/usr/share/gazelight/'
fi

if [[ $has_bench == 1 && -f $(deb gazelight-bench) ]]; then
  has_file gazelight-bench /usr/bin/gazelight-bench-mesa
  depends_on gazelight-bench "$same_version"
  depends_on gazelight-bench libosmesa6
fi

if [[ $has_window == 1 && -f $(deb gazelight-window) ]]; then
  has_file gazelight-window /usr/lib/gazelight/gazelight-display-sdl.so
  depends_on gazelight-window "$same_version"
  depends_on gazelight-window libsdl2-2.0-0
fi

if ((failures)); then
  echo "$failures package checks failed" >&2
  exit 1
fi
echo "packages checked: $made"
