# Shared part of the ARM toolchain files: cross-compiling for Debian 12 with the distribution's cross
# compiler (g++-<triplet>) and the target architecture's multiarch development packages
# (tools/install-cross-deps.sh). Expects GAZELIGHT_CROSS_TRIPLET, GAZELIGHT_CROSS_PROCESSOR,
# GAZELIGHT_CROSS_CPU_FLAGS, GAZELIGHT_CROSS_QEMU and GAZELIGHT_CROSS_QEMU_CPU (qemu-user's emulator
# and its -cpu argument).

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR ${GAZELIGHT_CROSS_PROCESSOR})
set(CMAKE_C_COMPILER ${GAZELIGHT_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${GAZELIGHT_CROSS_TRIPLET}-g++)
string(JOIN " " cpu_flags ${GAZELIGHT_CROSS_CPU_FLAGS})
set(CMAKE_C_FLAGS_INIT "${cpu_flags}")
set(CMAKE_CXX_FLAGS_INIT "${cpu_flags}")

# Debian multiarch: the target's libraries and CMake packages live in /usr/lib/<triplet>, the
# cross C library in /usr/<triplet>; headers in /usr/include are shared by every architecture.
# Searching only these roots (and never the build machine's /usr/lib/x86_64-linux-gnu) keeps an
# x86 library from being linked by mistake; programs (ninja, python) are the build machine's.
set(CMAKE_LIBRARY_ARCHITECTURE ${GAZELIGHT_CROSS_TRIPLET})
set(CMAKE_FIND_ROOT_PATH /usr/${GAZELIGHT_CROSS_TRIPLET} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config (stb, libdrm, osmesa) must read the target's .pc files, not the build machine's.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/${GAZELIGHT_CROSS_TRIPLET}/pkgconfig:/usr/share/pkgconfig")
unset(ENV{PKG_CONFIG_PATH})

# ctest (and gtest_discover_tests at build time) run the target's programs through qemu-user. No
# binfmt_misc registration is needed. The loader and C library come from the multiarch packages
# (libc6:arm64 / libc6:armhf, under /, -L /), not from the cross toolchain's copy in
# /usr/<triplet>: with Debian 12's libc6-*-cross (2.36-8cross1) under qemu-user 7.2, a dynamically
# linked program spins forever in its first pthread_create on aarch64 and crashes on armhf (measured
# with a 3-line std::thread program; the multiarch libc 2.36-9+deb12u15 runs it).
find_program(GAZELIGHT_CROSS_QEMU_PATH ${GAZELIGHT_CROSS_QEMU} NO_CMAKE_FIND_ROOT_PATH)
if(NOT GAZELIGHT_CROSS_QEMU_PATH)
  message(FATAL_ERROR "${GAZELIGHT_CROSS_QEMU} (qemu-user) is needed to run the ${GAZELIGHT_CROSS_PROCESSOR} "
                      "tests: run tools/install-cross-deps.sh")
endif()
set(CMAKE_CROSSCOMPILING_EMULATOR ${GAZELIGHT_CROSS_QEMU_PATH} -cpu ${GAZELIGHT_CROSS_QEMU_CPU}
                                  -L /)
