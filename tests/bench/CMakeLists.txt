# `gazelight bench`, the frame-latency harness (issue 5), run end to end.
gazelight_add_test(bench_cli_test SOURCES bench_cli_test.cpp LIBS nlohmann_json::nlohmann_json gazelight_test_cli LABELS bench cli)
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
# Which `gazelight bench` the test expects: Mesa rows measured, or reported as built without OSMesa.
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_BENCH_HAS_OSMESA=$<BOOL:${GAZELIGHT_WITH_OSMESA}>)
add_dependencies(bench_cli_test gazelight)
