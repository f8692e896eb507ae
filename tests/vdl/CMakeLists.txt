# The view-dependent light controllers (docs/view-dependent-lighting.md).
gazelight_add_test(view_dependent_test SOURCES view_dependent_test.cpp LIBS gazelight::lighting LABELS lighting vdl)
gazelight_add_test(view_dependent_vector_test SOURCES view_dependent_vector_test.cpp LIBS gazelight::lighting
                   LABELS lighting vdl)
gazelight_add_test(vdl_eval_cli_test SOURCES vdl_eval_cli_test.cpp LIBS nlohmann_json::nlohmann_json gazelight_test_cli LABELS vdl cli)
target_compile_definitions(vdl_eval_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(vdl_eval_cli_test gazelight)
