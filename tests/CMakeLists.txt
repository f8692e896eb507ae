find_package(GTest REQUIRED)
include(GoogleTest)
# Compile options for the test programs and their helpers only, after the build type's: the release and ARM
# presets build them at -O1 (less compile CPU per test file) while the libraries under test keep -O3.
set(GAZELIGHT_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options for everything under tests/")
add_compile_options(${GAZELIGHT_TEST_COMPILE_OPTIONS})
include(${PROJECT_SOURCE_DIR}/cmake/GazelightEmulator.cmake)
# The CLI as tests start it (a path, through the shell): under the emulator in a cross build.
gazelight_runnable_path(GAZELIGHT_CLI_FOR_TESTS gazelight)

# gazelight_add_test(NAME SOURCES ... LIBS ... [LABELS ...]): one GoogleTest binary, every test in it
# registered with ctest.
function(gazelight_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GAZELIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAZELIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gazelight_configure_target(${name})
  gazelight_unity_batches(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # Labels are set by a second include that runs after the discovered tests' file (which lists the
  # binary's tests in ${name}_TESTS): a list passed through gtest_discover_tests' PROPERTIES loses
  # its escaping in the post-build discovery command, so only the first label would survive.
  if(ARG_LABELS)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_file}"
         "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()

if(GAZELIGHT_WITH_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
elseif(CMAKE_CROSSCOMPILING)
  message(STATUS "gazelight: Mesa comparison tests (label mesa) off in this cross build: llvmpipe "
                 "JIT-compiles its shaders with LLVM, which under qemu-user takes over 10 minutes per "
                 "test; the x86 build runs them")
endif()

# One directory per module, named after the module whose code its tests exercise (tests/hmd/tracking
# mirrors hmd's tracking/); tests/apps runs the `gazelight` CLI. Shared helpers are in support/
# (module-local ones are <topic>_test_support.hpp next to their tests), golden images in golden/,
# the QEMU hardware-in-the-loop suite in hil/ and the installed-package consumer in consumer/.
add_subdirectory(support)
add_subdirectory(raster)
add_subdirectory(lighting)
add_subdirectory(platform)
add_subdirectory(hmd)
add_subdirectory(scene)
add_subdirectory(engine)
add_subdirectory(gles1)
add_subdirectory(apps)
add_subdirectory(gles1_conformance)  # OpenGL ES 1.1 programs run on Mesa and on gazelight's library
add_subdirectory(hil)
add_subdirectory(package)  # the Debian packages: contents and Depends (cmake/GazelightPackaging.cmake)
add_subdirectory(fuzz)  # the fuzz targets' corpora and regression inputs (fuzz/)

# find_package(gazelight) from an installed tree, as a user's own project does. Sanitizer builds
# skip it: their static libraries need the sanitizer runtime at the consumer's link.
if(NOT GAZELIGHT_SANITIZE)
  add_test(NAME install.consumer_project
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE} -DRUNNER=${GAZELIGHT_EMULATOR_SCRIPT}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer-test -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
  set_tests_properties(install.consumer_project PROPERTIES LABELS install TIMEOUT 300)
endif()

# Style: clang-format and clang-tidy must be clean (release build only: the checks do not depend
# on the build type).
if(NOT GAZELIGHT_SANITIZE)
  add_test(NAME lint.clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/lint.sh format)
  set_tests_properties(lint.clang_format PROPERTIES LABELS lint TIMEOUT 1800)
  # clang-tidy in shards of one process each, the costliest tests of the suite: COST makes ctest
  # start them first (before it has timings of its own), so the short tests fill the other core.
  set(tidy_shards 4)
  foreach(shard RANGE 1 ${tidy_shards})
    add_test(NAME lint.clang_tidy.${shard}
             COMMAND ${PROJECT_SOURCE_DIR}/tools/lint.sh tidy ${PROJECT_BINARY_DIR} ${shard}/${tidy_shards})
    set_tests_properties(lint.clang_tidy.${shard} PROPERTIES LABELS lint TIMEOUT 1800 COST 150)
  endforeach()
  # The lint itself: a missing, crashing or complaining clang-tidy must fail it.
  add_test(NAME lint.self_test COMMAND ${PROJECT_SOURCE_DIR}/tests/lint/lint_self_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(lint.self_test PROPERTIES LABELS lint TIMEOUT 300)
endif()
# The unity batches of the test binaries share no file-scope names (tools/unity-clash-check.py).
if(GAZELIGHT_UNITY_TESTS)
  add_test(NAME lint.unity_batches COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/unity-clash-check.py ${PROJECT_BINARY_DIR})
  set_tests_properties(lint.unity_batches PROPERTIES LABELS lint TIMEOUT 60)
endif()

# The shipped demo textures are exactly what tools/make-textures generates.
gazelight_runnable_path(texture_generator gazelight_make_textures)
add_test(NAME assets.textures_are_generated
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=${texture_generator}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/generated-textures
                 -P ${PROJECT_SOURCE_DIR}/tools/make-textures/check.cmake)
set_tests_properties(assets.textures_are_generated PROPERTIES LABELS assets)
