# `gazelight bench`, the frame-latency harness, run end to end.
gazelight_add_test(bench_cli_test SOURCES bench_cli_test.cpp LIBS nlohmann_json::nlohmann_json gazelight_test_cli LABELS bench cli)
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
# Which `gazelight bench` the test expects: Mesa rows measured, or reported as built without OSMesa.
target_compile_definitions(bench_cli_test PRIVATE GAZELIGHT_BENCH_HAS_OSMESA=$<BOOL:${GAZELIGHT_WITH_OSMESA}>)
add_dependencies(bench_cli_test gazelight)
# Every shipped scene rendered by gazelight and by Mesa's llvmpipe through the bench, compared.
if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(scene_accuracy_test SOURCES scene_accuracy_test.cpp
                     LIBS gazelight_test_cli gazelight_test_support LABELS bench mesa cli)
  target_compile_definitions(scene_accuracy_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
  add_dependencies(scene_accuracy_test gazelight)
endif()
