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
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(lighting)
add_subdirectory(hmd)
add_subdirectory(platform)
add_subdirectory(scene)
add_subdirectory(apps)

if(GAZELIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAZELIGHT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/GazelightInstall.cmake)
