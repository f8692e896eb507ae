# Debian packages of a build (tools/package.sh, docs/hmd-setup.md, "Installing on the board from the packages"):
# one .deb per install component, for the build's own architecture (amd64, or arm64 / armhf from
# the cross presets), with the run-time Depends read off the binaries by dpkg-shlibdeps.
#
# component  package           contents
# runtime    gazelight         the CLI and the shipped scenes (the HMD profiles are built in)
# window     gazelight-window  the SDL2 preview module, lib/gazelight/gazelight-display-sdl.so
# gles       gazelight-gles    libGLESv1_CM.so.1 and libEGL.so.1 in lib/gazelight, gazelight-gears,
#                              and the gazelight/gles1 headers gles1/ installs with them
# bench      gazelight-bench   gazelight-bench-mesa, the Mesa (OSMesa) rows of `gazelight bench`
# dev        gazelight-dev     headers, static libraries, the CMake package (find_package)
#
# A package is made only when the build has its files: the ARM presets build without OSMesa and
# SDL2, so they make gazelight, gazelight-gles and gazelight-dev.

# Which Debian architecture the binaries are for.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(GAZELIGHT_DEB_ARCH amd64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(GAZELIGHT_DEB_ARCH arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^armv7")
  set(GAZELIGHT_DEB_ARCH armhf)
else()
  set(GAZELIGHT_DEB_ARCH "")
  message(STATUS "gazelight: no Debian architecture for ${CMAKE_SYSTEM_PROCESSOR}, no packages")
endif()

# `package` and cpack install what the packaged targets built, not the whole tree: tools/package.sh
# builds gazelight_packaged first, so a package does not wait for the test suite to compile.
# (cmake --install never builds; it too takes what was built.)
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
add_custom_target(gazelight_packaged)
foreach(target gazelight gazelight-bench-mesa gazelight_display_sdl gazelight_gles1 gazelight_egl
               gazelight-gears gazelight_raster gazelight_lighting gazelight_hmd gazelight_platform
               gazelight_scene gazelight_engine)
  if(TARGET ${target})
    add_dependencies(gazelight_packaged ${target})
  endif()
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_PACKAGE_NAME gazelight)
set(CPACK_PACKAGE_VENDOR "gazelight")
set(CPACK_PACKAGE_CONTACT "gazelight maintainers <maintainers@gazelight.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# Each package's first description line is its own synopsis: CPack puts the package summary in
# front of a component's description unless the summary is CPack's default, so it is that.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # <package>_<version>-<release>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${GAZELIGHT_DEB_ARCH})
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends from the ELF files' NEEDED entries, through the shlibs/symbols files of the packages that
# hold those libraries. A cross build's libraries are the target's multiarch packages
# (tools/install-cross-deps.sh), which dpkg-shlibdeps reads with <triplet>-objdump once
# DEB_HOST_ARCH names the target (set for cpack by CPackProjectConfig.cmake below).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(gazelight_same_version "gazelight (= ${PROJECT_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE})")

set(CPACK_COMPONENTS_ALL runtime window gles bench dev)
if(NOT TARGET gazelight_display_sdl)
  list(REMOVE_ITEM CPACK_COMPONENTS_ALL window)
endif()
if(NOT TARGET gazelight-bench-mesa)
  list(REMOVE_ITEM CPACK_COMPONENTS_ALL bench)
endif()

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME gazelight)
string(JOIN "\n" CPACK_COMPONENT_RUNTIME_DESCRIPTION
       "gazelight's command-line tool for head-mounted displays"
       "The gazelight CLI renders scenes for an HMD with a fixed-point software"
       "rasterizer, on fbdev, KMS or into PNG files, with the built-in HMD profiles"
       "and the shipped scenes (demo, lit-demo, helicopter, tv-room).")
set(runtime_suggests gazelight-gles)
if(TARGET gazelight_display_sdl)
  list(APPEND runtime_suggests gazelight-window)
endif()
if(TARGET gazelight-bench-mesa)
  list(APPEND runtime_suggests gazelight-bench)
endif()
list(JOIN runtime_suggests ", " CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS)

set(CPACK_DEBIAN_WINDOW_PACKAGE_NAME gazelight-window)
set(CPACK_DEBIAN_WINDOW_PACKAGE_DEPENDS "${gazelight_same_version}")
string(JOIN "\n" CPACK_COMPONENT_WINDOW_DESCRIPTION
       "gazelight's desktop preview window (--display window)"
       "The SDL2 module the gazelight CLI loads for --display window and"
       "--tracker window: the only gazelight file that needs SDL2.")

set(CPACK_DEBIAN_GLES_PACKAGE_NAME gazelight-gles)
string(JOIN "\n" CPACK_COMPONENT_GLES_DESCRIPTION
       "OpenGL ES 1.1 and EGL on gazelight's rasterizer"
       "libGLESv1_CM.so.1 and libEGL.so.1 in /usr/lib/gazelight, off the loader's"
       "default path so that they never shadow a GPU driver's; the gazelight-gears"
       "demo; the gazelight/gles1 stereo and EGL window headers.")

set(CPACK_DEBIAN_BENCH_PACKAGE_NAME gazelight-bench)
set(CPACK_DEBIAN_BENCH_PACKAGE_DEPENDS "${gazelight_same_version}")
string(JOIN "\n" CPACK_COMPONENT_BENCH_DESCRIPTION
       "Mesa reference rows of gazelight bench"
       "gazelight-bench-mesa renders the bench's frames with Mesa's OSMesa"
       "(llvmpipe), which gazelight bench compares its own frame times with.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME gazelight-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# The static libraries need nothing at run time; what a consumer's find_package(gazelight) looks
# for (cmake/gazelightConfig.cmake.in) is listed by hand.
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "${gazelight_same_version}, libglm-dev, nlohmann-json3-dev (>= 3.10), libtinyobjloader-dev, libmeshoptimizer-dev, libstb-dev, libdrm-dev, libusb-1.0-0-dev, pkg-config")
string(JOIN "\n" CPACK_COMPONENT_DEV_DESCRIPTION
       "gazelight's headers, static libraries and CMake package"
       "find_package(gazelight) gives gazelight::raster, gazelight::lighting,"
       "gazelight::hmd, gazelight::platform, gazelight::scene and gazelight::engine.")

# cpack runs dpkg-shlibdeps for the target architecture: DEB_HOST_ARCH in its environment.
set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackProjectConfig.cmake)
file(WRITE ${CPACK_PROJECT_CONFIG_FILE} "set(ENV{DEB_HOST_ARCH} \"${GAZELIGHT_DEB_ARCH}\")\n")

if(GAZELIGHT_DEB_ARCH)
  include(CPack)
endif()
