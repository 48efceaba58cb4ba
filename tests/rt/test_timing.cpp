// TimingHistogram (against sorted samples) and PeriodicLoop (absolute deadlines, overrun
// accounting without bursts), with the allocation guard on the loop's per-cycle calls.
#include <algorithm>
#include <random>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "rt/monotonic_clock.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/timing_histogram.hpp"
#include "support/allocation_guard.hpp"

using graspd::rt::PeriodicLoop;
using graspd::rt::TimingHistogram;
using graspd::rt::TimingMark;
using graspd::rt::TimingStats;

TEST_CASE("TimingHistogram percentiles bound the sorted samples within one bin", "[rt]") {
  std::mt19937 rng(3);
  std::lognormal_distribution<double> latency(std::log(20'000.0), 0.8);  // ~20 µs, long tail
  std::vector<std::int64_t> samples;
  TimingHistogram histogram;
  for (int i = 0; i < 50'000; ++i) {
    const auto ns = static_cast<std::int64_t>(latency(rng));
    samples.push_back(ns);
    histogram.record(ns);
  }
  std::sort(samples.begin(), samples.end());
  const auto stats = histogram.stats();
  CHECK(stats.count == samples.size());
  CHECK(stats.min_ns == samples.front());
  CHECK(stats.max_ns == samples.back());
  double sum = 0;
  for (auto s : samples) sum += static_cast<double>(s);
  CHECK(stats.mean_ns == Approx(sum / static_cast<double>(samples.size())).epsilon(1e-12));
  auto check = [&](double fraction, std::int64_t reported) {
    // The exact order statistic (nearest rank), and the width of the bin it falls in.
    const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(samples.size()))) - 1;
    const std::int64_t exact = samples[rank];
    const std::int64_t width = exact < 1'000'000 ? TimingHistogram::kFineWidthNs : TimingHistogram::kCoarseWidthNs;
    CHECK(reported >= exact);          // an upper bound …
    CHECK(reported <= exact + width);  // … at most one bin high
  };
  check(0.50, stats.p50_ns);
  check(0.99, stats.p99_ns);
  check(0.999, stats.p999_ns);
}

TEST_CASE("TimingHistogram bins: edges and overflow", "[rt]") {
  CHECK(TimingHistogram::binOf(-5) == 0);
  CHECK(TimingHistogram::binOf(999) == 0);
  CHECK(TimingHistogram::binOf(1000) == 1);
  CHECK(TimingHistogram::binOf(999'999) == 999);
  CHECK(TimingHistogram::binOf(1'000'000) == 1000);
  CHECK(TimingHistogram::binOf(1'049'999) == 1000);
  CHECK(TimingHistogram::binOf(51'000'000) == TimingHistogram::kBins - 1);
  TimingHistogram h;
  h.record(80'000'000);  // 80 ms: overflow, reported as the max itself
  CHECK(h.stats().p50_ns == 80'000'000);
}

TEST_CASE("PeriodicLoop sleeps to absolute deadlines on the t0 + k·T grid", "[rt]") {
  PeriodicLoop loop(2'000'000);  // 2 ms
  loop.start();
  const auto first = loop.waitForNextCycle();
  loop.endCycle();
  std::int64_t previous = first.deadline_ns;
  std::int64_t skipped = 0;
  for (int i = 0; i < 20; ++i) {
    const auto t = loop.waitForNextCycle();
    loop.endCycle();
    // Whole periods after the last one, no drift: exactly one, unless the machine stalled the
    // thread past a deadline (a shared 2-core VM does), when the missed slots are skipped, not
    // squeezed in, and counted as overruns.
    const std::int64_t step = t.deadline_ns - previous;
    CHECK(step % 2'000'000 == 0);
    CHECK(step >= 2'000'000);
    skipped += step / 2'000'000 - 1;
    CHECK(t.wake_ns >= t.deadline_ns);  // never wakes early
    previous = t.deadline_ns;
  }
  CHECK((first.deadline_ns - previous) % 2'000'000 == 0);
  // Every skipped slot is a missed deadline, and every overrun misses at least one.
  CHECK(loop.missedDeadlines() >= static_cast<std::uint64_t>(skipped));
  CHECK((loop.overruns() == 0) == (loop.missedDeadlines() == 0));
  CHECK(loop.cycles() == 21);
  CHECK(loop.wakeLatency().count() == 21);
}

TEST_CASE("PeriodicLoop counts the deadlines an overrun misses and does not burst", "[rt]") {
  PeriodicLoop loop(1'000'000);  // 1 ms
  loop.start();
  const auto before = loop.waitForNextCycle();
  std::this_thread::sleep_for(std::chrono::microseconds(3'500));  // overrun: ~3.5 periods
  loop.endCycle();
  const auto after = loop.waitForNextCycle();
  loop.endCycle();
  // Work ended ≥ 3.5 ms after `before`'s deadline: deadlines +1, +2, +3 ms are past, so at least
  // 3 are missed, and the next cycle is on the grid, after now (no burst of catch-up cycles).
  CHECK(after.missed_before >= 3);
  CHECK((after.deadline_ns - before.deadline_ns) % 1'000'000 == 0);
  CHECK(after.deadline_ns - before.deadline_ns == static_cast<std::int64_t>(after.missed_before + 1) * 1'000'000);
  CHECK(loop.overruns() == 1);
  CHECK(loop.missedDeadlines() == after.missed_before);
  // The cycle after is on the grid again, the next free slot: a thread preempted for more than a
  // period between two cycles (a clean-clone CI run saw missed_before 1 here) counts the slots it
  // skipped instead of running them.
  const auto next = loop.waitForNextCycle();
  CHECK(next.deadline_ns - after.deadline_ns == static_cast<std::int64_t>(next.missed_before + 1) * 1'000'000);
  CHECK(loop.missedDeadlines() == after.missed_before + next.missed_before);
  CHECK(loop.execution().stats().max_ns >= 3'500'000);
}

TEST_CASE("PeriodicLoop's per-cycle calls do not allocate", "[rt][realtime]") {
  PeriodicLoop loop(200'000);
  loop.start();
  graspd::testing::AllocationGuard guard;
  for (int i = 0; i < 50; ++i) {
    (void)loop.waitForNextCycle();
    loop.endCycle();
  }
  (void)loop.wakeLatency().stats();
  CHECK(guard.allocations() == 0);
}

TEST_CASE("PeriodicLoop refuses a non-positive period", "[rt]") {
  CHECK_THROWS_WITH(PeriodicLoop(0), "period_ns must be > 0");
}

TEST_CASE("TimingHistogram statistics since a mark see only what was recorded after it", "[rt]") {
  // A goal's statistics beside those since start: 100 samples of 5 µs, a mark, then 10 of
  // 300.4 µs and 1 of 2.02 ms. Since the mark: 11 samples; 1 µs bins up to 1 ms, 50 µs beyond, so
  // 300.4 µs falls in [300, 301) µs and 2.02 ms in [2.0, 2.05) ms.
  TimingHistogram h;
  for (int k = 0; k < 100; ++k) h.record(5'000);
  TimingMark mark;
  h.mark(mark);
  for (int k = 0; k < 10; ++k) h.record(300'400);
  h.record(2'020'000);
  const TimingStats since = h.statsSince(mark);
  CHECK(since.count == 11);
  CHECK(since.min_ns == 300'000);   // the lower edge of the first bin used
  CHECK(since.p50_ns == 301'000);   // the upper edge of the 6th sample's bin
  CHECK(since.p99_ns == 2'050'000); // the 11th sample's bin, [2.0, 2.05) ms
  CHECK(since.max_ns == 2'050'000);
  CHECK(since.mean_ns == Approx((10 * 300'400.0 + 2'020'000.0) / 11.0));
  const TimingStats all = h.stats();
  CHECK(all.count == 111);
  CHECK(all.min_ns == 5'000);
  // Nothing since a fresh mark.
  h.mark(mark);
  CHECK(h.statsSince(mark).count == 0);
}
