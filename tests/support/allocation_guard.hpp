// AllocationGuard: counts heap allocations made by the current thread while it is alive, so a
// test can prove that a real-time path allocates nothing. Linking allocation_guard.cpp into a
// test executable counts every path to the heap (the C allocation functions, aligned ones
// included, and so every form of operator new), in sanitized and plain builds alike.
#pragma once

#include <cstddef>

namespace graspd::testing {

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;
  // Heap allocations (any C allocation function, any operator new) by this thread since
  // construction.
  std::size_t allocations() const;

 private:
  std::size_t start_;
};

}  // namespace graspd::testing
