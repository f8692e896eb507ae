cmake_minimum_required(VERSION 3.25)
project(gazelight VERSION 0.1.0 DESCRIPTION "Fixed-point software rasterizer for head-mounted displays"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GAZELIGHT_BUILD_TESTS "Build the test suite" ON)
option(GAZELIGHT_BUILD_BENCH "Build the benchmarks" ON)
option(GAZELIGHT_WITH_OSMESA "Build the Mesa (OSMesa) reference comparisons" ON)
option(GAZELIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(cmake/GazelightOptions.cmake)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The image decoders: Debian's prebuilt libstb, except in the fuzz build, which compiles the same
# headers with its instrumentation (fuzz/stb_image_instrumented.cpp).
if(GAZELIGHT_FUZZ)
  add_library(gazelight_stb_instrumented STATIC fuzz/stb_image_instrumented.cpp)
  target_include_directories(gazelight_stb_instrumented SYSTEM PUBLIC ${STB_INCLUDE_DIRS})
  # Two kinds of UB inside stb_image 2.27 that do no harm, so their checks are off for this one
  # source (every other check on): its JPEG bit reader shifts by 32 or more on corrupt
  # entropy-coded data (garbage pixels; github.com/nothings/stb/issues/1293, fixed upstream after
  # 2.27), and an empty first PNG IDAT chunk makes it memcpy 0 bytes to a null buffer.
  target_compile_options(gazelight_stb_instrumented PRIVATE -fno-sanitize=shift,nonnull-attribute)
  # In the export set only because the platform library links it; a fuzz build is not installed.
  install(TARGETS gazelight_stb_instrumented EXPORT gazelightTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          COMPONENT dev)
  set(GAZELIGHT_STB gazelight_stb_instrumented)
else()
  set(GAZELIGHT_STB PkgConfig::STB)
endif()
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(lighting)
add_subdirectory(hmd)
add_subdirectory(platform)
add_subdirectory(scene)
add_subdirectory(engine)
# gles1/'s install rules name no component: its libraries, with the helper headers it installs
# beside them, make the gazelight-gles package (cmake/GazelightPackaging.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME gles)
add_subdirectory(gles1)
unset(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME)
# Installed, libEGL finds the libGLESv1_CM beside it (not a GPU driver's of the same soname), also
# when a program loads it by path.
set_target_properties(gazelight_egl PROPERTIES INSTALL_RPATH "$ORIGIN")
add_subdirectory(apps)
add_subdirectory(tools/make-textures)
add_subdirectory(tools/bird-emulator)

include(cmake/GazelightInstall.cmake)
include(cmake/GazelightPackaging.cmake)  # after the installed targets, before the tests of its packages

if(GAZELIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAZELIGHT_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
if(GAZELIGHT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

