# Compiler options shared by every gazelight target, applied through gazelight_configure_target().

# The rasterizer's float attribute interpolation is part of its specification: the same operations
# in the same order give the same bits on every path and every CPU. Fused multiply-add would change
# rounding, so contraction is off everywhere.
add_compile_options(-ffp-contract=off)
# No code reads errno after a maths call; without errno, lrint() and sqrt() compile to single
# instructions instead of library calls.
add_compile_options(-fno-math-errno)

if(GAZELIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build (fuzz/, docs/reliability.md): clang's libFuzzer with ASan and UBSan. Every library
# gets the fuzzer's coverage instrumentation (fuzzer-no-link); only the fuzz targets link libFuzzer.
option(GAZELIGHT_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
if(GAZELIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAZELIGHT_FUZZ needs clang (libFuzzer): use the fuzz preset (clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Libraries and programs compile per source by default: clang-tidy reads the release build's
# compile_commands.json one source at a time. The sanitizer and ARM presets, which nobody lints and
# CI builds from scratch, batch them as the tests are batched (below), which saves much of their
# compile CPU (docs/performance.md, "What the ARM builds cost in CI").
option(GAZELIGHT_UNITY_LIBRARIES "Compile the libraries' and programs' sources in unity batches" OFF)

function(gazelight_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion $<$<CONFIG:Debug>:-O0 -g>)
  # Test targets are batched by gazelight_unity_batches() (GAZELIGHT_UNITY_TESTS).
  file(RELATIVE_PATH relative_dir "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  if(GAZELIGHT_UNITY_LIBRARIES AND NOT relative_dir MATCHES "^tests(/|$)")
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# Declares a module library gazelight_<name> with alias gazelight::<name>, public headers in
# <module>/include, exported for find_package(gazelight).
function(gazelight_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(gazelight_${name} ${ARG_SOURCES})
  add_library(gazelight::${name} ALIAS gazelight_${name})
  set_target_properties(gazelight_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME gazelight_${name})
  target_include_directories(gazelight_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(gazelight_${name} PUBLIC cxx_std_20)
  target_link_libraries(gazelight_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  gazelight_configure_target(gazelight_${name})
  install(TARGETS gazelight_${name} EXPORT gazelightTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endfunction()

# Test binaries compile their sources in unity batches: each gtest TU spends most of its compile
# CPU on the same headers (gtest, GLM, the module headers), so one parse per batch of up to eight
# sources instead of one per source saves it in every build (release, asan, the ARM ones). GCC
# still reports a warning at its own source line. tools/unity-clash-check.py lists file-scope names
# that two sources of a batch share (a redefinition, or a silent overload); rename them, or keep a
# source out of its batch with the SKIP_UNITY_BUILD_INCLUSION source property.
option(GAZELIGHT_UNITY_TESTS "Compile each test binary's sources in unity batches" ON)
function(gazelight_unity_batches target)
  if(GAZELIGHT_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
