// PeriodicLoop: absolute-deadline sleeping with overrun accounting (see the header).
#include "rt/periodic_loop.hpp"

#include <cerrno>
#include <ctime>
#include <stdexcept>

#include "rt/monotonic_clock.hpp"

namespace graspd::rt {

PeriodicLoop::PeriodicLoop(std::int64_t period_ns) : period_ns_(period_ns) {
  if (period_ns <= 0) throw std::invalid_argument("period_ns must be > 0");
}

void PeriodicLoop::start() noexcept { next_deadline_ns_ = monotonicNowNs() + period_ns_; }

CycleTiming PeriodicLoop::waitForNextCycle() noexcept {
  CycleTiming timing;
  const std::int64_t now = monotonicNowNs();
  if (now > next_deadline_ns_) {
    // Overrun: skip the deadlines already past, stay on the grid t₀ + k·T.
    const auto missed = static_cast<std::uint64_t>((now - next_deadline_ns_) / period_ns_ + 1);
    next_deadline_ns_ += static_cast<std::int64_t>(missed) * period_ns_;
    timing.missed_before = missed;
    overruns_.fetch_add(1, std::memory_order_relaxed);
    missed_.fetch_add(missed, std::memory_order_relaxed);
  }
  const timespec deadline = toTimespec(next_deadline_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  wake_ns_ = monotonicNowNs();
  timing.deadline_ns = next_deadline_ns_;
  timing.wake_ns = wake_ns_;
  timing.cycle = cycles_.fetch_add(1, std::memory_order_relaxed);
  wake_latency_.record(wake_ns_ - next_deadline_ns_);
  next_deadline_ns_ += period_ns_;
  return timing;
}

void PeriodicLoop::endCycle() noexcept { execution_.record(monotonicNowNs() - wake_ns_); }

}  // namespace graspd::rt
