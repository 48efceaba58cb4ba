// RtLogQueue: fixed-size records formatted on the loop, drained elsewhere (see the header).
#include "rt/rt_log_queue.hpp"

#include <cstdio>
#include <cstring>

#include "rt/monotonic_clock.hpp"

namespace graspd::rt {

const char* toString(LogLevel level) noexcept {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warn: return "warn";
    case LogLevel::Error: return "error";
  }
  return "unknown";
}

bool RtLogQueue::logFromRt(LogLevel level, const char* format, ...) noexcept {
  scratch_.time_ns = monotonicNowNs();
  scratch_.level = level;
  va_list args;
  va_start(args, format);
  const int written = std::vsnprintf(scratch_.text, sizeof scratch_.text, format, args);
  va_end(args);
  if (written >= static_cast<int>(sizeof scratch_.text)) {
    // Mark the truncation with "..." in the last bytes.
    std::memcpy(scratch_.text + sizeof scratch_.text - 4, "...", 4);
  }
  if (queue_.tryPush(scratch_)) return true;
  dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

}  // namespace graspd::rt
