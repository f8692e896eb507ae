// Heap allocations counted by `gazelight bench`: the gazelight executable replaces the global
// operator new with a counting one (bench_allocations.cpp). Only the bench reads the count. Sanitizer
// builds keep the sanitizer's own operator new, so there nothing is counted.
#pragma once

#include <cstdint>

namespace gazelight::apps {

/// False in sanitizer builds (no counting there).
bool allocation_counting_available();
/// operator new calls (any form, any thread) since the program started.
uint64_t allocations_so_far();

}  // namespace gazelight::apps
