#!/usr/bin/env bash
# Installs what the ARM cross builds need (cmake/toolchains/, tools/test-arm.sh) on Debian 12, as root:
# the cross compilers, qemu-user to run the ARM binaries, and the ARM (:arm64 / :armhf) development
# packages of the libraries gazelight links, through Debian multiarch. Header-only packages that are
# "Architecture: all" (GLM, nlohmann-json, CLI11) serve every architecture from the native install.
# SDL2 (the optional desktop preview window) is left out: the boards show frames through fbdev/KMS.
# Usage: tools/install-cross-deps.sh [aarch64|armhf ...]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh   # the native build (cmake, ninja, headers) and the x86 reference images

targets=("$@")
((${#targets[@]})) || targets=(aarch64 armhf)

packages=(qemu-user)   # the dynamically linked qemu-user: it loads TCG plugins (instruction counts)
for target in "${targets[@]}"; do
  case "$target" in
    aarch64) arch=arm64 triplet=aarch64-linux-gnu ;;
    armhf) arch=armhf triplet=arm-linux-gnueabihf ;;
    *) echo "install-cross-deps: unknown target '$target' (expected aarch64 or armhf)" >&2; exit 2 ;;
  esac
  dpkg --print-foreign-architectures | grep -qx "$arch" || dpkg --add-architecture "$arch"
  packages+=("g++-$triplet"
             "libstb-dev:$arch" "libtinyobjloader-dev:$arch" "libmeshoptimizer-dev:$arch"
             "libdrm-dev:$arch" "libusb-1.0-0-dev:$arch"
             "libgtest-dev:$arch" "libgmock-dev:$arch")
  # Not installed: the aarch64/armhf presets build without the Mesa comparisons and benchmarks
  # (GAZELIGHT_WITH_OSMESA=OFF, GAZELIGHT_BUILD_BENCH=OFF). libosmesa6-dev:$arch and
  # libbenchmark-dev:$arch install cleanly from Debian 12 if a build turns them on.
done

source "$(dirname "${BASH_SOURCE[0]}")/install-missing-packages.sh"
install_missing_packages "cross-build dependencies" "${packages[@]}"
