# Rasterizer tests: unit tests, golden images (label golden), the coverage comparison against
# Mesa's OSMesa (label mesa), the bit-exactness of every fill path (label equivalence) and the
# allocation proof (label alloc). Each binary's labels are listed with it (the allocation test is
# not labelled raster).

add_library(gazelight_raster_test_support STATIC raster_test_support.cpp)
target_include_directories(gazelight_raster_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gazelight_raster_test_support PUBLIC gazelight::raster)
gazelight_configure_target(gazelight_raster_test_support)

gazelight_add_test(raster_unit_tests
  SOURCES watertight_test.cpp fill_rule_test.cpp fill_path_test.cpp depth_test.cpp cull_test.cpp
          attribute_test.cpp texture_test.cpp target_test.cpp hostile_test.cpp fragment_ops_test.cpp
          tile_renderer_test.cpp
  LIBS gazelight_raster_test_support gazelight_test_frames
  LABELS raster)

# Regenerate the golden files with tools/update-golden.sh.
gazelight_add_test(raster_golden_tests
  SOURCES golden_test.cpp
  LIBS gazelight_raster_test_support gazelight_test_support
  LABELS raster golden)

if(GAZELIGHT_WITH_OSMESA)
  gazelight_add_test(raster_mesa_tests
    SOURCES mesa_coverage_test.cpp
    LIBS gazelight_raster_test_support gazelight_test_support gazelight_mesa_reference
    LABELS raster mesa)
endif()

# Bit-exactness of every fill path against the scalar reference.
gazelight_add_test(fill_path_equivalence_test SOURCES fill_path_equivalence_test.cpp
                   LIBS gazelight::raster gazelight::scene gazelight_test_frames LABELS raster equivalence)

# Heap-allocation proof, with the counting operator new of core/allocation_counter. Sanitizer builds
# replace operator new themselves, so it runs in the non-sanitized builds only (ASan reports its own
# leaks and errors in the others).
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(raster_allocation_test SOURCES raster_allocation_test.cpp
                     LIBS gazelight::raster gazelight_allocation_counter LABELS alloc)
endif()
