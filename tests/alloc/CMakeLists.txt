# Heap-allocation proofs, with the counting operator new of core/allocation_counter. Sanitizer builds
# replace operator new themselves, so these run in the non-sanitized builds only (ASan reports its
# own leaks and errors in the others).
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(raster_allocation_test SOURCES raster_allocation_test.cpp
                     LIBS gazelight::raster gazelight_allocation_counter LABELS alloc)
endif()
