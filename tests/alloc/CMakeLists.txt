# Heap-allocation proofs. Sanitizer builds replace operator new themselves, so these run in the
# non-sanitized builds only (ASan reports its own leaks and errors in the others).
if(NOT GAZELIGHT_SANITIZE)
  add_library(gazelight_allocation_counter STATIC allocation_counter.cpp)
  target_include_directories(gazelight_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  gazelight_add_test(raster_allocation_test SOURCES raster_allocation_test.cpp
                     LIBS gazelight::raster gazelight_allocation_counter LABELS alloc)
endif()
