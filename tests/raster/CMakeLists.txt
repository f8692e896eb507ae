# Rasterizer tests: unit tests, golden images (label golden) and the coverage comparison against
# Mesa's OSMesa (label mesa). Every test here also carries the label raster, set on the directory:
# gtest_discover_tests (CMake 3.25) cannot give one test several labels through PROPERTIES.
set_property(DIRECTORY APPEND PROPERTY LABELS raster)

add_library(gazelight_raster_test_support STATIC raster_test_support.cpp)
target_include_directories(gazelight_raster_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_raster_test_support PUBLIC gazelight::raster)
gazelight_configure_target(gazelight_raster_test_support)

gazelight_add_test(raster_unit_tests
  SOURCES watertight_test.cpp fill_rule_test.cpp fill_path_test.cpp depth_test.cpp cull_test.cpp
          attribute_test.cpp texture_test.cpp target_test.cpp hostile_test.cpp
          tile_renderer_test.cpp
  LIBS gazelight_raster_test_support gazelight_test_frames
  LABELS raster)

# Regenerate the golden files with tools/update-golden.sh.
gazelight_add_test(raster_golden_tests
  SOURCES golden_test.cpp
  LIBS gazelight_raster_test_support gazelight_test_support
  LABELS golden)

if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(raster_mesa_tests
    SOURCES mesa_coverage_test.cpp
    LIBS gazelight_raster_test_support gazelight_test_support gazelight_mesa_reference
    LABELS mesa)
endif()
