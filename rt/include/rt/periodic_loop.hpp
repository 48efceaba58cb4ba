// PeriodicLoop: the clock of a fixed-rate real-time loop. It sleeps with
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) until absolute deadlines t₀ + k·T, so errors
// never accumulate; when a cycle overruns (work ends after the next deadline) it counts the
// deadlines missed and moves the deadline past now on the same grid — it never bursts to catch
// up. Each cycle's wake-up latency (wake − deadline) and execution time (endCycle − wake) go
// into TimingHistograms that other threads read without locks.
//
// Use from the loop thread:
//   PeriodicLoop loop(1'000'000);            // 1 kHz
//   loop.start();
//   while (running) { (void)loop.waitForNextCycle(); work(); loop.endCycle(); }
// or loop.run(running, work). Times in ns on CLOCK_MONOTONIC. After construction nothing
// allocates, locks or throws.
#pragma once

#include <atomic>
#include <cstdint>

#include "rt/timing_histogram.hpp"

namespace graspd::rt {

struct CycleTiming {
  std::int64_t deadline_ns = 0;        // the deadline this cycle woke for
  std::int64_t wake_ns = 0;            // when it actually woke
  std::uint64_t missed_before = 0;     // deadlines skipped since the previous cycle (overrun)
  std::uint64_t cycle = 0;             // 0, 1, 2, … (cycles run, skipped ones not counted)
};

class PeriodicLoop {
 public:
  // period_ns > 0; throws std::invalid_argument ("period_ns must be > 0") otherwise.
  explicit PeriodicLoop(std::int64_t period_ns);

  std::int64_t periodNs() const noexcept { return period_ns_; }

  // First deadline one period from now.
  void start() noexcept;
  // Sleeps until the next deadline (after an overrun: the first grid deadline after now).
  [[nodiscard]] CycleTiming waitForNextCycle() noexcept;
  // Marks the end of the cycle's work: records its execution time.
  void endCycle() noexcept;

  // Runs work() once per period until keep_running reads false (checked every cycle).
  template <typename Work>
  void run(const std::atomic<bool>& keep_running, Work&& work) noexcept {
    start();
    while (keep_running.load(std::memory_order_relaxed)) {
      const CycleTiming timing = waitForNextCycle();
      work(timing);
      endCycle();
    }
  }

  // Any thread, lock-free.
  const TimingHistogram& wakeLatency() const noexcept { return wake_latency_; }
  const TimingHistogram& execution() const noexcept { return execution_; }
  std::uint64_t overruns() const noexcept { return overruns_.load(std::memory_order_relaxed); }
  std::uint64_t missedDeadlines() const noexcept { return missed_.load(std::memory_order_relaxed); }
  std::uint64_t cycles() const noexcept { return cycles_.load(std::memory_order_relaxed); }

 private:
  std::int64_t period_ns_;
  std::int64_t next_deadline_ns_ = 0;
  std::int64_t wake_ns_ = 0;
  TimingHistogram wake_latency_;
  TimingHistogram execution_;
  std::atomic<std::uint64_t> overruns_{0};  // cycles whose work ran past the next deadline
  std::atomic<std::uint64_t> missed_{0};    // deadlines skipped in all
  std::atomic<std::uint64_t> cycles_{0};
};

}  // namespace graspd::rt
