// SpscQueue: a bounded lock-free queue for exactly one producer thread and one consumer thread
// (e.g. the control loop pushing log records or events, a normal thread popping them).
//
// A ring of Capacity slots (a power of two) with a head index written only by the consumer and a
// tail index written only by the producer; acquire/release on those two indices orders the slot
// contents. No allocation after construction, no locks, wait-free on both sides.
// tryPush fails (returns false) when the queue is full: the caller decides what a lost element
// means (count it), hence [[nodiscard]].
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <new>
#include <type_traits>

namespace graspd::rt {

// Separates indices written by different threads onto their own cache lines.
inline constexpr std::size_t kCacheLine = 64;

template <typename T, std::size_t Capacity>
class SpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                "Capacity must be a power of two ≥ 2");
  static_assert(std::is_nothrow_copy_assignable_v<T>, "elements are copied on the hot path");

 public:
  // Producer side only.
  [[nodiscard]] bool tryPush(const T& value) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == Capacity) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == Capacity) return false;
    }
    slots_[tail & kMask] = value;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer side only. False when empty (out untouched).
  [[nodiscard]] bool tryPop(T& out) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_) return false;
    }
    out = slots_[head & kMask];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Either side: a snapshot that may be stale by the time it is used.
  std::size_t sizeApprox() const noexcept {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  static constexpr std::size_t kMask = Capacity - 1;
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};  // written by the consumer
  std::size_t tail_cache_ = 0;                            // consumer's copy of tail_
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};  // written by the producer
  std::size_t head_cache_ = 0;                            // producer's copy of head_
  alignas(kCacheLine) std::array<T, Capacity> slots_{};
};

}  // namespace graspd::rt
