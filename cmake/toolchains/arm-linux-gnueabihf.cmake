# Cross build for 32-bit ARM boards with Cortex-A7 cores (Raspberry Pi 2, Allwinner H3 / A20, i.MX7,
# ...), NEON with VFPv4 and the hard-float ABI (Debian armhf): cmake --preset armhf, or
# -DCMAKE_TOOLCHAIN_FILE=<this file>. Needs tools/install-cross-deps.sh armhf.
set(GAZELIGHT_CROSS_TRIPLET arm-linux-gnueabihf)
set(GAZELIGHT_CROSS_PROCESSOR armv7l)
set(GAZELIGHT_CROSS_CPU_FLAGS -mcpu=cortex-a7 -mfpu=neon-vfpv4 -mfloat-abi=hard)
set(GAZELIGHT_CROSS_QEMU qemu-arm)
set(GAZELIGHT_CROSS_QEMU_CPU cortex-a7)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
# GCC's -Wpsabi notes ("parameter passing for argument of type ... changed in GCC 7.1") concern
# mixing objects built before and after GCC 7.1; every object here is built by one GCC 12.
string(APPEND CMAKE_CXX_FLAGS_INIT " -Wno-psabi")
