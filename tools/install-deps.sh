#!/usr/bin/env bash
# Installs every Debian 12 package gazelight needs to build, test and benchmark. Run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  file                      # cpack's dpkg-shlibdeps step (the Debian packages, tools/package.sh)
  libglm-dev libstb-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev
  libmeshoptimizer-dev      # levels of detail: mesh simplification at scene load (scene/src/mesh_levels.cpp)
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev            # Mesa's software GL: the reference for coverage and lighting tests
  libgles-dev libegl-dev    # the Khronos GL ES 1.1 and EGL headers libGLESv1_CM and libEGL implement
  libgles1 libegl-mesa0     # Mesa's own GL ES 1.1 and EGL: the conformance reference (tests/gles1_conformance)
  libgl1-mesa-dri           # llvmpipe (swrast_dri.so), which Mesa's EGL renders with; libegl-mesa0 lacks it without recommends
  clang-format clang-tidy
  clang-14 libclang-rt-14-dev   # the fuzz preset: libFuzzer, ASan and UBSan runtimes (tools/fuzz.sh)
  libdrm-dev                # the DRM/KMS display backend
  libusb-1.0-0-dev          # USB head trackers (hmd/src/tracking/usb_*)
  qemu-system-x86 busybox-static python3   # HIL tests: Debian's kernel under QEMU (tests/hil)
  libsdl2-dev               # the desktop preview window (--display window; optional at build time)
  xvfb x11-apps             # the preview window's screenshot test (Xvfb, xwd)
)

source "$(dirname "${BASH_SOURCE[0]}")/install-missing-packages.sh"
install_missing_packages "build dependencies" "${packages[@]}"
