// Latest-value buffers between one writer thread and one reader thread: the reader always gets
// the newest complete value, never a torn one, and neither side ever waits.
//
// TripleBuffer<T> is the lock-free core: three slots; the writer fills its private back slot
// and swaps it with the shared middle slot in one atomic exchange (marking it fresh); the reader
// swaps its private front slot with the middle one only when the middle is fresh. The exchange
// with acq_rel publishes the slot contents. Wait-free, no allocation, T copied once per side.
//
// The two named wrappers say which thread may call what (realtime_tools' convention, but without
// its mutex): ToRtBuffer carries a value from a normal thread into the control loop
// (writeFromNonRt / readFromRt), FromRtBuffer carries the loop's output out (writeFromRt /
// readFromNonRt). Each has exactly one writer thread and one reader thread.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace graspd::rt {

template <typename T>
class TripleBuffer {
  static_assert(std::is_nothrow_copy_assignable_v<T>, "values are copied on the hot path");

 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) : slots_{initial, initial, initial} {}

  // Writer thread only.
  void write(const T& value) noexcept {
    slots_[back_] = value;
    const std::uint8_t previous = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
  }

  // Reader thread only: copies the newest value into out. Returns true when it is newer than the
  // one returned by the previous read (false: out holds the same value again).
  bool read(T& out) noexcept {
    const bool fresh = takeFresh();
    out = slots_[front_];
    return fresh;
  }

  // Reader thread only: the newest value in place, valid until the next read on this side.
  const T& readInPlace(bool* fresh = nullptr) noexcept {
    const bool was_fresh = takeFresh();
    if (fresh != nullptr) *fresh = was_fresh;
    return slots_[front_];
  }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  bool takeFresh() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    return true;
  }

  std::array<T, 3> slots_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;  // writer's slot
  alignas(64) std::uint8_t front_ = 2;  // reader's slot
};

// A value from a normal thread (worker, supervisor, driver I/O) to the control loop.
template <typename T>
class ToRtBuffer {
 public:
  ToRtBuffer() = default;
  explicit ToRtBuffer(const T& initial) : buffer_(initial) {}
  void writeFromNonRt(const T& value) noexcept { buffer_.write(value); }
  bool readFromRt(T& out) noexcept { return buffer_.read(out); }
  const T& readInPlaceFromRt(bool* fresh = nullptr) noexcept { return buffer_.readInPlace(fresh); }

 private:
  TripleBuffer<T> buffer_;
};

// A value from the control loop to a normal thread (state snapshots, commands to a driver).
template <typename T>
class FromRtBuffer {
 public:
  FromRtBuffer() = default;
  explicit FromRtBuffer(const T& initial) : buffer_(initial) {}
  void writeFromRt(const T& value) noexcept { buffer_.write(value); }
  bool readFromNonRt(T& out) noexcept { return buffer_.read(out); }

 private:
  TripleBuffer<T> buffer_;
};

}  // namespace graspd::rt
