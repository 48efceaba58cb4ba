// The one clock of graspd's real-time side: CLOCK_MONOTONIC in integer nanoseconds (never the
// wall clock, which jumps). Real-time safe: clock_gettime through the vDSO, no allocation.
#pragma once

#include <cstdint>
#include <ctime>

namespace graspd::rt {

inline constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

// Now on CLOCK_MONOTONIC, ns.
inline std::int64_t monotonicNowNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNanosecondsPerSecond + ts.tv_nsec;
}

inline timespec toTimespec(std::int64_t ns) noexcept {
  return timespec{static_cast<time_t>(ns / kNanosecondsPerSecond),
                  static_cast<long>(ns % kNanosecondsPerSecond)};
}

}  // namespace graspd::rt
