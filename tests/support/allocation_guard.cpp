// Allocation counting for AllocationGuard: every path to the heap ends in malloc (operator new
// in libstdc++, Eigen's aligned allocator), so malloc is what is counted. Under AddressSanitizer
// (the CI build) its official allocation hooks do the counting; otherwise this executable
// interposes malloc, calloc and realloc over glibc's.
#include "support/allocation_guard.hpp"

#include <cstddef>

namespace {
thread_local std::size_t allocation_count = 0;
}  // namespace

#if defined(__SANITIZE_ADDRESS__)

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void onMalloc(const volatile void*, std::size_t) {
  ++allocation_count;
}
void onFree(const volatile void*) {}
[[maybe_unused]] const int installed = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
}  // namespace

#else

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  ++allocation_count;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++allocation_count;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++allocation_count;
  return __libc_realloc(p, size);
}
}

#endif

namespace graspd::testing {

AllocationGuard::AllocationGuard() : start_(allocation_count) {}
AllocationGuard::~AllocationGuard() = default;
std::size_t AllocationGuard::allocations() const {
  return allocation_count - start_;
}

}  // namespace graspd::testing
