// Counts the heap allocations this process makes by replacing the global operator new
// (allocation_counter.cpp, linked into the executable from the gazelight_allocation_counter OBJECT
// library). `gazelight bench` reports the count per frame; the allocation tests prove that the
// steady-state frame loop makes none. Sanitizer builds keep the sanitizer's own operator new, so
// there nothing is counted.
#pragma once

#include <cstdint>

namespace gazelight {

/// False in sanitizer builds: operator new is the sanitizer's and allocations_so_far() stays 0.
bool allocation_counting_available();

/// operator new calls (any form, any thread) since the program started.
uint64_t allocations_so_far();

/// Counts the allocations made during its lifetime.
class AllocationScope {
 public:
  AllocationScope() : start_(allocations_so_far()) {}
  uint64_t allocations() const { return allocations_so_far() - start_; }

 private:
  uint64_t start_;
};

}  // namespace gazelight
