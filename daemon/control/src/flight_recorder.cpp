// The control loop's flight recorder; see flight_recorder.hpp.
#include "control/flight_recorder.hpp"

#include <stdexcept>

namespace graspd::control {

FlightRecorder::FlightRecorder(std::size_t capacity)
    : capacity_(capacity), slots_(std::make_unique<Slot[]>(capacity)) {
  if (capacity == 0) throw std::invalid_argument("flight_recorder_cycles: expected > 0");
}

void FlightRecorder::recordFromRt(const CycleRecord& record) noexcept {
  const std::uint64_t n = next_.load(std::memory_order_relaxed);
  Slot& slot = slots_[n % capacity_];
  const std::uint64_t s = slot.sequence.load(std::memory_order_relaxed);
  slot.sequence.store(s + 1, std::memory_order_relaxed);  // odd: being written
  std::atomic_thread_fence(std::memory_order_release);
  slot.record = record;
  slot.sequence.store(s + 2, std::memory_order_release);  // even: complete
  next_.store(n + 1, std::memory_order_release);
}

std::vector<CycleRecord> FlightRecorder::copyFromNonRt() const {
  const std::uint64_t end = next_.load(std::memory_order_acquire);
  const std::uint64_t begin = end > capacity_ ? end - capacity_ : 0;
  std::vector<CycleRecord> out;
  out.reserve(static_cast<std::size_t>(end - begin));
  for (std::uint64_t n = begin; n < end; ++n) {
    const Slot& slot = slots_[n % capacity_];
    const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
    CycleRecord copy = slot.record;
    std::atomic_thread_fence(std::memory_order_acquire);
    const std::uint64_t after = slot.sequence.load(std::memory_order_relaxed);
    // A slot is record n's only while it has been written (n / capacity + 1) times.
    if (before == after && before % 2 == 0 && before == 2 * (n / capacity_ + 1))
      out.push_back(copy);
  }
  return out;
}

}  // namespace graspd::control
