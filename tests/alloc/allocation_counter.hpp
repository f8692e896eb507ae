// Counts heap allocations made by this process, by replacing the global operator new (see
// allocation_counter.cpp). Tests use it to prove the steady-state frame loop allocates nothing.
#pragma once

#include <cstdint>

namespace gazelight::test {

/// Allocations (operator new calls of any form) since the program started.
uint64_t allocation_count();

/// Counts the allocations made during its lifetime.
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  uint64_t allocations() const { return allocation_count() - start_; }

 private:
  uint64_t start_;
};

}  // namespace gazelight::test
