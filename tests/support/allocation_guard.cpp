// Allocation counting for AllocationGuard. Every path to the heap is counted in every build:
// malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign, valloc, pvalloc, and
// through them every form of operator new (plain, array, aligned, nothrow: libstdc++ builds
// them all on malloc and aligned_alloc) and Eigen's aligned allocator. Under AddressSanitizer
// (the CI build) its official allocation hooks see every one of them; otherwise this
// executable interposes each function over glibc's. tests/test_online_control.cpp proves each
// path is seen.
#include "support/allocation_guard.hpp"

#include <cerrno>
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

// The C library's own names, interposed: they are not ours to rename.
// NOLINTBEGIN(readability-identifier-naming)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* __libc_valloc(std::size_t);
void* __libc_pvalloc(std::size_t);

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
void* memalign(std::size_t alignment, std::size_t size) {
  ++allocation_count;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++allocation_count;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++allocation_count;
  // POSIX: a power of two that is a multiple of sizeof(void*), else EINVAL.
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p && size != 0) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t size) {
  ++allocation_count;
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) {
  ++allocation_count;
  return __libc_pvalloc(size);
}
}  // extern "C"
   // NOLINTEND(readability-identifier-naming)

#endif

namespace graspd::testing {

AllocationGuard::AllocationGuard() : start_(allocation_count) {}
AllocationGuard::~AllocationGuard() = default;
std::size_t AllocationGuard::allocations() const {
  return allocation_count - start_;
}

}  // namespace graspd::testing
