// AllocationGuard: counts heap allocations made by the current thread while it is alive, so a
// test can prove that a real-time path allocates nothing. Linking allocation_guard.cpp into a
// test executable replaces the global operator new/delete with counting versions.
#pragma once

#include <cstddef>

namespace graspd::testing {

class AllocationGuard {
 public:
  AllocationGuard();
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;
  // Allocations (operator new of any form) by this thread since construction.
  std::size_t allocations() const;

 private:
  std::size_t start_;
};

}  // namespace graspd::testing
