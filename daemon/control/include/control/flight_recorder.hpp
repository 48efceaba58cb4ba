// FlightRecorder: the last N control cycles (commands, sensor values, timing, sequencer state)
// in a ring allocated once, written by the control loop every cycle and copied out by the
// supervisor when a fault happens (daemon/records writes the copy to the record directory).
//
// One writer (the loop), any number of readers; each slot carries a sequence number (a seqlock):
// the writer makes it odd, writes, makes it even; a reader keeps a slot only if it read the same
// even number before and after copying, so a slot overwritten mid-copy is skipped, never torn.
// recordFromRt is noexcept, lock-free and allocation-free. Units as loop_interface.hpp; joint
// values stored as float (µrad resolution is plenty for a record).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "control/loop_interface.hpp"

namespace graspd::control {

struct CycleRecord {
  std::uint64_t cycle = 0;
  std::int64_t time_ns = 0;
  std::int64_t wake_latency_ns = 0;
  std::uint8_t mode = 0, fault = 0, sequencer_state = 0;
  std::uint8_t hand_status = 0, tactile_status = 0, arm_status = 0;
  std::uint8_t joint_count = 0, finger_count = 0;
  std::uint32_t contacts = 0;  // bit f: finger f in tactile contact
  std::uint32_t stopped = 0;   // bit f: finger f frozen by contact stop
  std::array<float, kMaxJoints> joint_position{}, motor_position{}, joint_torque{}, motor_command{};
  std::array<float, kMaxFingers> load{};
  std::array<float, 3> wrist_position{};
};

class FlightRecorder {
 public:
  explicit FlightRecorder(std::size_t capacity);  // allocates every slot now
  std::size_t capacity() const noexcept { return capacity_; }

  void recordFromRt(const CycleRecord& record) noexcept;
  // The records in the ring, oldest first (slots being overwritten while copying are left out).
  std::vector<CycleRecord> copyFromNonRt() const;
  std::uint64_t written() const noexcept { return next_.load(std::memory_order_acquire); }

 private:
  struct Slot {
    std::atomic<std::uint64_t> sequence{0};
    CycleRecord record;
  };
  std::size_t capacity_;
  std::unique_ptr<Slot[]> slots_;
  std::atomic<std::uint64_t> next_{0};  // records written so far
};

}  // namespace graspd::control
