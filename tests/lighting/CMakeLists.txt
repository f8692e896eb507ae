# Lighting: unit tests (hand-computed values, validation, JSON), the Mesa conformance test and the
# light-eval CLI test.
set(LIGHTING_JSON_SOURCE ${PROJECT_SOURCE_DIR}/scene/src/lighting_json.cpp)

gazelight_add_test(lighting_unit_test
  SOURCES lighting_unit_test.cpp lighting_json_test.cpp ${LIGHTING_JSON_SOURCE}
  LIBS gazelight::lighting nlohmann_json::nlohmann_json
  LABELS lighting)
target_include_directories(lighting_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/scene/include)

if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(lighting_mesa_test
    SOURCES lighting_mesa_test.cpp
    LIBS gazelight::lighting gazelight_lighting_gl gazelight_mesa_reference
    LABELS lighting mesa)
endif()

gazelight_add_test(light_eval_cli_test
  SOURCES light_eval_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json gazelight_test_cli
  LABELS lighting cli)
target_compile_definitions(light_eval_cli_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(light_eval_cli_test gazelight)
