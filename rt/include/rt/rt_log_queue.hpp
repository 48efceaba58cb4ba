// RtLogQueue: logging from the control loop without I/O. The loop formats a short message into
// a fixed-size record (vsnprintf into a preallocated slot: no allocation, no lock)
// and pushes it on an SPSC queue; a normal thread drains the records into the real logger
// (spdlog, daemon/logging/rt_log_drain.hpp). A full queue drops the record and counts it, so the
// loop never waits; the drain reports the count.
//
// One producer thread (the loop) and one consumer thread (the drain). Times: CLOCK_MONOTONIC ns.
#pragma once

#include <atomic>
#include <cstdarg>
#include <cstdint>

#include "rt/spsc_queue.hpp"

namespace graspd::rt {

enum class LogLevel : std::uint8_t { Debug, Info, Warn, Error };
const char* toString(LogLevel level) noexcept;

struct RtLogRecord {
  static constexpr int kTextBytes = 160;  // longer messages are truncated (and say "…")
  std::int64_t time_ns = 0;
  LogLevel level = LogLevel::Info;
  char text[kTextBytes] = {};
};

class RtLogQueue {
 public:
  static constexpr std::size_t kCapacity = 256;

  // Loop side. False when the queue was full (the record is dropped and counted).
  bool logFromRt(LogLevel level, const char* format, ...) noexcept
      __attribute__((format(printf, 3, 4)));

  // Drain side: pops one record; false when empty.
  [[nodiscard]] bool popFromNonRt(RtLogRecord& out) noexcept { return queue_.tryPop(out); }
  // Records dropped because the queue was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  SpscQueue<RtLogRecord, kCapacity> queue_;
  RtLogRecord scratch_;  // formatted here, then copied into the ring
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace graspd::rt
