# Cross build for 64-bit ARM boards with Cortex-A53 cores (Raspberry Pi 3 / Zero 2 W, Allwinner H5,
# Amlogic S905, ...): cmake --preset aarch64, or -DCMAKE_TOOLCHAIN_FILE=<this file>.
# Needs tools/install-cross-deps.sh aarch64. AArch64 always has NEON (Advanced SIMD).
set(GAZELIGHT_CROSS_TRIPLET aarch64-linux-gnu)
set(GAZELIGHT_CROSS_PROCESSOR aarch64)
set(GAZELIGHT_CROSS_CPU_FLAGS -mcpu=cortex-a53)
set(GAZELIGHT_CROSS_QEMU qemu-aarch64)
set(GAZELIGHT_CROSS_QEMU_CPU cortex-a53)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
