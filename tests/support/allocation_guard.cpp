// Allocation counting for AllocationGuard. Every path to the heap is counted in every build:
// malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign, valloc, pvalloc, and
// through them every form of operator new (plain, array, aligned, nothrow: libstdc++ builds
// them all on malloc and aligned_alloc) and Eigen's aligned allocator. Under AddressSanitizer
// (the CI build) its official allocation hooks see every one of them; otherwise this
// executable interposes each function over glibc's. tests/test_online_control.cpp proves each
// path is seen.
#include "support/allocation_guard.hpp"

#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
thread_local std::size_t allocation_count = 0;
thread_local int own_tid = 0;
std::atomic<int> watched_tid{0};
std::atomic<std::size_t> watched_count{0};

// Every allocation of any thread passes here: its own count, and the watched thread's.
inline void countAllocation() {
  ++allocation_count;
  const int watched = watched_tid.load(std::memory_order_relaxed);
  if (watched == 0) return;
  if (own_tid == 0) own_tid = static_cast<int>(syscall(SYS_gettid));
  if (own_tid == watched) watched_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void onMalloc(const volatile void*, std::size_t) {
  countAllocation();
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
  countAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  countAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  countAllocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  countAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  countAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  countAllocation();
  // POSIX: a power of two that is a multiple of sizeof(void*), else EINVAL.
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p && size != 0) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t size) {
  countAllocation();
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) {
  countAllocation();
  return __libc_pvalloc(size);
}
}  // extern "C"
   // NOLINTEND(readability-identifier-naming)

#endif

namespace graspd::testing {

WatchedThread::WatchedThread(const char* name) {
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm(task.path() / "comm");
    std::string line;
    if (std::getline(comm, line) && line == name) tid_ = std::stoi(task.path().filename().string());
  }
  watched_count.store(0);
  watched_tid.store(tid_);
}

WatchedThread::~WatchedThread() { watched_tid.store(0); }

std::size_t WatchedThread::allocations() const { return watched_count.load(); }

AllocationGuard::AllocationGuard() : start_(allocation_count) {}
AllocationGuard::~AllocationGuard() = default;
std::size_t AllocationGuard::allocations() const {
  return allocation_count - start_;
}

}  // namespace graspd::testing
