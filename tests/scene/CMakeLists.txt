# Scene module tests: the loader's values and error messages, the JSON form of the lighting types,
# OBJ files, primitives, transforms, the scene renderer, and the lit demo scene against Mesa. The
# `gazelight render` command is tested with the CLI (tests/apps/render_cli_test.cpp).
gazelight_add_test(scene_loader_test SOURCES scene_loader_test.cpp
                   LIBS gazelight::scene gazelight::platform GTest::gmock LABELS scene)
gazelight_add_test(scene_geometry_test SOURCES primitives_test.cpp obj_loader_test.cpp obj_materials_test.cpp
                                               transform_test.cpp mesh_levels_test.cpp authored_levels_test.cpp
                   LIBS gazelight::scene gazelight::platform GTest::gmock LABELS scene)
gazelight_add_test(scene_renderer_test SOURCES scene_renderer_test.cpp
                   LIBS gazelight::scene gazelight::platform LABELS scene)
# Counts allocations by replacing the global operator new (core/allocation_counter), so not in
# sanitizer builds.
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(scene_allocation_test SOURCES scene_allocation_test.cpp
                     LIBS gazelight::scene gazelight_allocation_counter LABELS scene alloc)
endif()
# scene/vdl_request: the vdl-eval request read in one pass, against the same lights read one by one.
gazelight_add_test(vdl_request_test SOURCES vdl_request_test.cpp
                   LIBS gazelight::scene GTest::gmock LABELS scene vdl)
# scene/lighting_json: JSON → lighting state (GL's names and defaults, errors naming the JSON path).
gazelight_add_test(lighting_json_test SOURCES lighting_json_test.cpp
                   LIBS gazelight::scene nlohmann_json::nlohmann_json LABELS lighting)
# The lit demo scene rendered by gazelight and by Mesa's fixed-function GL, compared as images.
if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(lit_scene_mesa_test SOURCES lit_scene_mesa_test.cpp
                     LIBS gazelight::scene gazelight_lighting_gl gazelight_test_support gazelight_mesa_reference LABELS lighting mesa)
endif()
