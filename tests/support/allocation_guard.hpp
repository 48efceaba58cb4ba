// AllocationGuard: counts heap allocations made by the current thread while it is alive, so a
// test can prove that a real-time path allocates nothing. Linking allocation_guard.cpp into a
// test executable counts every path to the heap (the C allocation functions, aligned ones
// included, and so every form of operator new), in sanitized and plain builds alike.
#pragma once

#include <cstddef>

namespace graspd::testing {

// WatchedThread: counts the heap allocations of ANOTHER thread, found by its name (the service's
// "graspd_loop"), from construction on — what AllocationGuard, counting only its own thread,
// cannot see. One watch at a time per process.
class WatchedThread {
 public:
  // Finds the thread by its name in /proc/self/task/*/comm; found() is false when none has it.
  explicit WatchedThread(const char* name);
  ~WatchedThread();
  WatchedThread(const WatchedThread&) = delete;
  WatchedThread& operator=(const WatchedThread&) = delete;
  bool found() const { return tid_ > 0; }
  std::size_t allocations() const;

 private:
  int tid_ = 0;
};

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
