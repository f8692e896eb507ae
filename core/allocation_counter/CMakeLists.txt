# The counting global operator new of `gazelight bench` and the allocation tests. A replacement
# operator new must be linked into the executable itself, so this is an OBJECT library (linking it
# adds its object file). Sanitizer builds keep the sanitizer's operator new: counting is compiled
# out there. Not installed: it is a measuring tool, not part of the library.
add_library(gazelight_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(gazelight_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(gazelight_allocation_counter
                           PRIVATE GAZELIGHT_COUNT_ALLOCATIONS=$<IF:$<BOOL:${GAZELIGHT_SANITIZE}>,0,1>)
gazelight_configure_target(gazelight_allocation_counter)
