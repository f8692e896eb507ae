# The `gazelight` CLI: `gazelight run` (the stereo frame loop in-process: cameras, eye images,
# frame-sequential late latching, reports; its steady-state allocations; the command run as a
# separate process), scene names, and every other subcommand run as a user runs it, a separate
# process with its exit code, messages and files.
gazelight_add_test(run_loop_test SOURCES run_loop_test.cpp run_reports_test.cpp run_pose_source_test.cpp
                   LIBS gazelight_run_loop
                   LABELS apps run)
# Counts allocations by replacing the global operator new (core/allocation_counter), so not in
# sanitizer builds.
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
# folder, GAZELIGHT_SCENE_PATH first, and an unknown name; the bench's Mesa program and the window
# module found where they are installed (tests/apps/install_cli.cmake). A cross
# build runs the installed binary under the emulator.
add_test(NAME install.cli_scene_names
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DRUNNER=${GAZELIGHT_EMULATOR_SCRIPT}
                 -DBIN_DIR=${CMAKE_INSTALL_BINDIR} -DDATA_DIR=${CMAKE_INSTALL_DATADIR}
                 -DLIB_DIR=${CMAKE_INSTALL_LIBDIR} -DHAS_MESA_PROGRAM=$<TARGET_EXISTS:gazelight-bench-mesa>
                 -DHAS_WINDOW_MODULE=$<TARGET_EXISTS:gazelight_display_sdl>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_cli.cmake)
set_tests_properties(install.cli_scene_names PROPERTIES LABELS "install;apps;run;cli" TIMEOUT 300)

# `gazelight render` (the scene tests' temporary directories: tests/scene/scene_test_support.hpp).
gazelight_add_test(scene_cli_test SOURCES render_cli_test.cpp LIBS gazelight::platform gazelight_test_cli GTest::gmock
                   LABELS scene cli)
target_include_directories(scene_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)
target_compile_definitions(scene_cli_test PRIVATE GAZELIGHT_EXECUTABLE="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(scene_cli_test gazelight)

# `gazelight light-eval` and `gazelight vdl-eval`: JSON in, JSON out, exit codes.
gazelight_add_test(light_eval_cli_test
  SOURCES light_eval_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json gazelight_test_cli
  LABELS lighting cli)
target_compile_definitions(light_eval_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(light_eval_cli_test gazelight)
gazelight_add_test(vdl_eval_cli_test SOURCES vdl_eval_cli_test.cpp LIBS nlohmann_json::nlohmann_json gazelight_test_cli LABELS vdl cli)
target_compile_definitions(vdl_eval_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(vdl_eval_cli_test gazelight)
gazelight_add_test(hmd_cli_test SOURCES hmd_cli_test.cpp LIBS gazelight::platform gazelight_test_cli LABELS hmd cli)
target_compile_definitions(hmd_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(hmd_cli_test gazelight)
gazelight_add_test(figure_cli_test SOURCES figure_cli_test.cpp LIBS gazelight::engine gazelight_test_cli LABELS figure cli)
target_compile_definitions(figure_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(figure_cli_test gazelight)

# `gazelight track show` / `record` against the bird emulator on a pseudo-terminal.
gazelight_add_test(track_command_test
  SOURCES track_command_test.cpp
  LIBS gazelight::platform gazelight::hmd gazelight_bird_emulator nlohmann_json::nlohmann_json gazelight_test_cli
  LABELS "tracking;pty")
add_dependencies(track_command_test gazelight)
target_compile_definitions(track_command_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")

# `gazelight bench`, the frame-latency harness, run end to end.
gazelight_add_test(bench_cli_test SOURCES bench_cli_test.cpp LIBS nlohmann_json::nlohmann_json gazelight_test_cli LABELS bench cli)
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
# Which `gazelight bench` the test expects: Mesa rows measured, or reported as built without OSMesa.
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_BENCH_HAS_OSMESA=$<BOOL:${GAZELIGHT_WITH_OSMESA}>)
# Whether its allocation counter is compiled in (everywhere but the sanitizer builds).
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_BENCH_COUNTS_ALLOCATIONS=$<NOT:$<BOOL:${GAZELIGHT_SANITIZE}>>)
add_dependencies(bench_cli_test gazelight)
# Every shipped scene rendered by gazelight and by Mesa's llvmpipe through the bench, compared.
if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(scene_accuracy_test SOURCES scene_accuracy_test.cpp
                     LIBS gazelight_test_cli gazelight_test_support LABELS bench mesa cli)
  gazelight_runnable_path(bench_mesa_for_tests gazelight-bench-mesa)
  target_compile_definitions(scene_accuracy_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}"
                                                         GAZELIGHT_BENCH_MESA="${bench_mesa_for_tests}")
  add_dependencies(scene_accuracy_test gazelight gazelight-bench-mesa)
endif()

# Inputs and outputs of every subcommand: devices, FIFOs, directories, link loops, the memory budget.
gazelight_add_test(cli_io_test SOURCES cli_io_test.cpp LIBS gazelight_test_cli GTest::gmock Threads::Threads
                   LABELS apps cli io)
target_compile_definitions(cli_io_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(cli_io_test gazelight)

# What the CLI links (its ELF dynamic section), and the Mesa program and window module it starts or
# loads only when asked, named when they are missing (a copy of the CLI alone in a folder).
gazelight_add_test(cli_dependencies_test SOURCES cli_dependencies_test.cpp elf_needed.cpp
                   LIBS gazelight::core nlohmann_json::nlohmann_json gazelight_test_cli LABELS apps cli)
target_compile_definitions(cli_dependencies_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}"
                           GAZELIGHT_CLI_FILE="$<TARGET_FILE:gazelight>" GAZELIGHT_RUNNER="${GAZELIGHT_EMULATOR_SCRIPT}")
add_dependencies(cli_dependencies_test gazelight)
if(TARGET gazelight-bench-mesa)
  target_compile_definitions(cli_dependencies_test PRIVATE GAZELIGHT_TEST_HAS_MESA_PROGRAM=1
                             GAZELIGHT_BENCH_MESA_FILE="$<TARGET_FILE:gazelight-bench-mesa>")
else()
  target_compile_definitions(cli_dependencies_test PRIVATE GAZELIGHT_TEST_HAS_MESA_PROGRAM=0)
endif()
if(TARGET gazelight_display_sdl)
  target_compile_definitions(cli_dependencies_test PRIVATE GAZELIGHT_TEST_HAS_WINDOW_MODULE=1
                             GAZELIGHT_WINDOW_MODULE_FILE="$<TARGET_FILE:gazelight_display_sdl>")
else()
  target_compile_definitions(cli_dependencies_test PRIVATE GAZELIGHT_TEST_HAS_WINDOW_MODULE=0)
endif()
