// TimingHistogram: durations (wake-up latency, execution time) of a periodic loop in a fixed
// number of bins, recorded by one thread and read by any other without locks.
//
// Bins: 1 µs wide from 0 to 1 ms (kFineBins), 50 µs wide from 1 ms to 51 ms (kCoarseBins), and
// one overflow bin; a percentile is the upper edge of the bin where it falls (a bound, never an
// under-estimate, at most one bin width high). min, max and the mean are exact.
//
// Concurrency: record() is for one writer thread (the loop; no allocation, no locks, a handful
// of relaxed atomic stores). stats() may run on any thread at any time; it sees each counter
// atomically but not all counters at one instant, so a snapshot taken while the loop runs can
// be off by the samples recorded during the copy — fine for a report, never used for control.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <string>

namespace graspd::rt {

struct TimingStats {
  std::uint64_t count = 0;
  std::int64_t min_ns = 0;
  std::int64_t max_ns = 0;
  double mean_ns = 0.0;
  std::int64_t p50_ns = 0;   // bin upper edges, see the header
  std::int64_t p99_ns = 0;
  std::int64_t p999_ns = 0;
};

// "n=… min=…µs p50=… p99=… p99.9=… max=… mean=…" (allocates: not for the loop).
std::string toString(const TimingStats& stats);

// A copy of a histogram's counts at one moment, so that the durations recorded since can be
// told apart (a goal's, beside those since start). About 16 KB: for the supervisor, not the loop.
struct TimingMark {
  std::array<std::uint64_t, 2001> bins{};
  std::int64_t sum_ns = 0;
};

class TimingHistogram {
 public:
  static constexpr int kFineBins = 1000;           // 1 µs each, 0–1 ms
  static constexpr std::int64_t kFineWidthNs = 1'000;
  static constexpr int kCoarseBins = 1000;         // 50 µs each, 1–51 ms
  static constexpr std::int64_t kCoarseWidthNs = 50'000;
  static constexpr int kBins = kFineBins + kCoarseBins + 1;  // + overflow

  // Writer thread only. Negative durations count as 0.
  void record(std::int64_t duration_ns) noexcept;
  // Writer thread only (readers must not be relying on counts during a reset).
  void reset() noexcept;

  // Any thread.
  TimingStats stats() const noexcept;
  // Any thread: the counts now, and the statistics of what was recorded since such a mark. min
  // and max since a mark are bin edges (lower and upper), not exact.
  void mark(TimingMark& out) const noexcept;
  TimingStats statsSince(const TimingMark& mark) const noexcept;
  std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  // Upper edge of bin b, ns (the overflow bin reports the largest sample seen).
  std::int64_t binUpperEdgeNs(int bin) const noexcept;
  static int binOf(std::int64_t duration_ns) noexcept;

 private:
  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::int64_t> sum_ns_{0};
  std::atomic<std::int64_t> min_ns_{std::numeric_limits<std::int64_t>::max()};
  std::atomic<std::int64_t> max_ns_{0};
};

}  // namespace graspd::rt
