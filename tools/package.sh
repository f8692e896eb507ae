#!/usr/bin/env bash
# Debian packages of the release and ARM presets (cmake/GazelightPackaging.cmake): configures the
# preset if needed, builds its packaged programs and libraries (target gazelight_packaged, not the
# test suite), and runs cpack, which reads each package's Depends off its binaries with
# dpkg-shlibdeps. The .deb files go to build/packages/<arch>/.
# Usage: tools/package.sh [release|aarch64|armhf|all ...]   (default: release)
# The ARM presets need tools/install-cross-deps.sh first (the cross compilers and the target's
# multiarch libraries, which dpkg-shlibdeps reads). GAZELIGHT_PACKAGE_JOBS sets the build's -j
# (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."

presets=("$@")
((${#presets[@]})) || presets=(release)
if [[ " ${presets[*]} " == *" all "* ]]; then presets=(release aarch64 armhf); fi
jobs=${GAZELIGHT_PACKAGE_JOBS:-$(nproc)}

for tool in cpack dpkg-shlibdeps dpkg-deb file; do
  command -v "$tool" >/dev/null || {
    echo "package: $tool is missing (tools/install-deps.sh installs it)" >&2
    exit 1
  }
done

for preset in "${presets[@]}"; do
  case "$preset" in
    release) arch=amd64 ;;
    aarch64) arch=arm64 ;;
    armhf) arch=armhf ;;
    *) echo "package: unknown preset '$preset' (expected release, aarch64, armhf or all)" >&2; exit 2 ;;
  esac
  build=build/$preset
  out=build/packages/$arch
  echo "=== gazelight: packaging preset '$preset' ($arch) into $out"
  start=$SECONDS
  [[ -f $build/CPackConfig.cmake ]] || cmake --preset "$preset" >/dev/null
  # A build configured before the packaging rules existed: regenerate it.
  [[ -f $build/CPackConfig.cmake ]] || cmake "$build" >/dev/null
  cmake --build "$build" -j"$jobs" --target gazelight_packaged
  rm -rf "$out" "$build/packages"
  mkdir -p "$out"
  (cd "$build" && cpack --config CPackConfig.cmake >/dev/null)
  mv "$build"/packages/*.deb "$out"/
  for deb in "$out"/*.deb; do
    printf '%-44s Depends: %s\n' "$(basename "$deb")" "$(dpkg-deb -f "$deb" Depends)"
  done
  echo "=== gazelight: $arch packages in $((SECONDS - start)) s"
done
