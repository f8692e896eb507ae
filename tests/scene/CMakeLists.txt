# Scene module tests: the loader's values and error messages, OBJ files, primitives, transforms, the
# scene renderer, and the `gazelight render` command run as a separate process.
gazelight_add_test(scene_loader_test SOURCES scene_loader_test.cpp
                   LIBS gazelight::scene gazelight::platform GTest::gmock LABELS scene)
gazelight_add_test(scene_geometry_test SOURCES primitives_test.cpp obj_loader_test.cpp obj_materials_test.cpp
                                               transform_test.cpp
                   LIBS gazelight::scene gazelight::platform GTest::gmock LABELS scene)
gazelight_add_test(scene_renderer_test SOURCES scene_renderer_test.cpp
                   LIBS gazelight::scene gazelight::platform LABELS scene)
# Counts allocations by replacing the global operator new (tests/alloc), so not in sanitizer builds.
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(scene_allocation_test SOURCES scene_allocation_test.cpp
                     LIBS gazelight::scene gazelight_allocation_counter LABELS scene alloc)
endif()
gazelight_add_test(scene_cli_test SOURCES cli_test.cpp LIBS gazelight::platform gazelight_test_cli GTest::gmock
                   LABELS scene cli)
target_compile_definitions(scene_cli_test PRIVATE GAZELIGHT_EXECUTABLE="${GAZELIGHT_CLI_FOR_TESTS}")
add_dependencies(scene_cli_test gazelight)
