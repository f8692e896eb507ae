# `gazelight run`: the stereo frame loop in-process (cameras, eye images, frame-sequential late
# latching, reports), its steady-state allocations, and the command run as a separate process.
gazelight_add_test(run_loop_test SOURCES run_loop_test.cpp run_reports_test.cpp LIBS gazelight_run_loop
                   LABELS apps run)
# Counts allocations by replacing the global operator new (tests/alloc), so not in sanitizer builds.
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(run_allocation_test SOURCES run_allocation_test.cpp
                     LIBS gazelight_run_loop gazelight_allocation_counter LABELS apps run alloc)
endif()
gazelight_add_test(run_cli_test SOURCES run_cli_test.cpp LIBS gazelight::platform GTest::gmock LABELS apps run cli)
if(DEFINED GAZELIGHT_CLI_FOR_TESTS)
  target_compile_definitions(run_cli_test PRIVATE GAZELIGHT_EXECUTABLE="${GAZELIGHT_CLI_FOR_TESTS}")
else()
  target_compile_definitions(run_cli_test PRIVATE GAZELIGHT_EXECUTABLE="$<TARGET_FILE:gazelight>")
endif()
add_dependencies(run_cli_test gazelight)
# The preview window under Xvfb, compared with a screenshot (fails, naming the package, without Xvfb).
gazelight_add_test(run_window_test SOURCES run_window_test.cpp LIBS gazelight::platform LABELS apps run window)
if(DEFINED GAZELIGHT_CLI_FOR_TESTS)
  target_compile_definitions(run_window_test PRIVATE GAZELIGHT_EXECUTABLE="${GAZELIGHT_CLI_FOR_TESTS}")
else()
  target_compile_definitions(run_window_test PRIVATE GAZELIGHT_EXECUTABLE="$<TARGET_FILE:gazelight>")
endif()
add_dependencies(run_window_test gazelight)
# Scene names and files: the resolver's rules in-process (apps/scene_lookup.hpp).
gazelight_add_test(scene_lookup_test SOURCES scene_lookup_test.cpp LIBS gazelight_scene_lookup GTest::gmock
                   LABELS apps cli)
# The installed CLI: `cmake --install` into a scratch prefix, then scenes by name from an unrelated
# folder, GAZELIGHT_SCENE_PATH first, and an unknown name (tests/apps/install_cli.cmake). A cross
# build runs the installed binary under the emulator.
add_test(NAME install.cli_scene_names
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DRUNNER=${GAZELIGHT_EMULATOR_SCRIPT}
                 -DBIN_DIR=${CMAKE_INSTALL_BINDIR} -DDATA_DIR=${CMAKE_INSTALL_DATADIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_cli.cmake)
set_tests_properties(install.cli_scene_names PROPERTIES LABELS "install;apps;run;cli" TIMEOUT 300)
