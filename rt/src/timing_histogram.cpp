// TimingHistogram: fixed bins written by one thread, read by any (see the header).
#include "rt/timing_histogram.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <vector>

namespace graspd::rt {

int TimingHistogram::binOf(std::int64_t duration_ns) noexcept {
  const std::int64_t d = std::max<std::int64_t>(duration_ns, 0);
  const std::int64_t fine_end = kFineBins * kFineWidthNs;
  if (d < fine_end) return static_cast<int>(d / kFineWidthNs);
  const std::int64_t coarse = (d - fine_end) / kCoarseWidthNs;
  if (coarse < kCoarseBins) return kFineBins + static_cast<int>(coarse);
  return kBins - 1;
}

std::int64_t TimingHistogram::binUpperEdgeNs(int bin) const noexcept {
  if (bin < kFineBins) return (bin + 1) * kFineWidthNs;
  if (bin < kFineBins + kCoarseBins)
    return kFineBins * kFineWidthNs + (bin - kFineBins + 1) * kCoarseWidthNs;
  return max_ns_.load(std::memory_order_relaxed);
}

void TimingHistogram::record(std::int64_t duration_ns) noexcept {
  const std::int64_t d = std::max<std::int64_t>(duration_ns, 0);
  // One writer: load + store is enough and cheaper than read-modify-write.
  auto& bin = bins_[static_cast<std::size_t>(binOf(d))];
  bin.store(bin.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  sum_ns_.store(sum_ns_.load(std::memory_order_relaxed) + d, std::memory_order_relaxed);
  if (d < min_ns_.load(std::memory_order_relaxed)) min_ns_.store(d, std::memory_order_relaxed);
  if (d > max_ns_.load(std::memory_order_relaxed)) max_ns_.store(d, std::memory_order_relaxed);
  count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

void TimingHistogram::reset() noexcept {
  for (auto& bin : bins_) bin.store(0, std::memory_order_relaxed);
  sum_ns_.store(0, std::memory_order_relaxed);
  min_ns_.store(std::numeric_limits<std::int64_t>::max(), std::memory_order_relaxed);
  max_ns_.store(0, std::memory_order_relaxed);
  count_.store(0, std::memory_order_release);
}

TimingStats TimingHistogram::stats() const noexcept {
  TimingStats s;
  std::array<std::uint64_t, kBins> counts{};
  std::uint64_t total = 0;
  for (int b = 0; b < kBins; ++b) {
    counts[static_cast<std::size_t>(b)] = bins_[static_cast<std::size_t>(b)].load(std::memory_order_relaxed);
    total += counts[static_cast<std::size_t>(b)];
  }
  s.count = total;
  if (total == 0) return s;
  s.min_ns = min_ns_.load(std::memory_order_relaxed);
  s.max_ns = max_ns_.load(std::memory_order_relaxed);
  s.mean_ns = static_cast<double>(sum_ns_.load(std::memory_order_relaxed)) / static_cast<double>(total);
  // The smallest bin whose cumulative count reaches the fraction, reported as its upper edge.
  auto percentile = [&](double fraction) {
    const auto needed = static_cast<std::uint64_t>(fraction * static_cast<double>(total) + 0.999999);
    std::uint64_t cumulative = 0;
    for (int b = 0; b < kBins; ++b) {
      cumulative += counts[static_cast<std::size_t>(b)];
      if (cumulative >= std::max<std::uint64_t>(needed, 1))
        return std::min(binUpperEdgeNs(b), std::max(s.max_ns, s.min_ns));
    }
    return s.max_ns;
  };
  s.p50_ns = percentile(0.50);
  s.p99_ns = percentile(0.99);
  s.p999_ns = percentile(0.999);
  return s;
}

void TimingHistogram::mark(TimingMark& out) const noexcept {
  static_assert(std::tuple_size_v<decltype(TimingMark::bins)> == kBins, "TimingMark holds every bin");
  for (int b = 0; b < kBins; ++b)
    out.bins[static_cast<std::size_t>(b)] = bins_[static_cast<std::size_t>(b)].load(std::memory_order_relaxed);
  out.sum_ns = sum_ns_.load(std::memory_order_relaxed);
}

TimingStats TimingHistogram::statsSince(const TimingMark& mark) const noexcept {
  TimingStats s;
  TimingMark now;
  this->mark(now);
  std::uint64_t total = 0;
  int first = -1, last = -1;
  for (int b = 0; b < kBins; ++b) {
    const auto k = static_cast<std::size_t>(b);
    now.bins[k] = now.bins[k] >= mark.bins[k] ? now.bins[k] - mark.bins[k] : 0;
    total += now.bins[k];
    if (now.bins[k] != 0 && first < 0) first = b;
    if (now.bins[k] != 0) last = b;
  }
  s.count = total;
  if (total == 0) return s;
  s.min_ns = first == 0 ? 0 : binUpperEdgeNs(first - 1);
  s.max_ns = binUpperEdgeNs(last);
  s.mean_ns = static_cast<double>(now.sum_ns - mark.sum_ns) / static_cast<double>(total);
  auto percentile = [&](double fraction) {
    const auto needed = std::max<std::uint64_t>(static_cast<std::uint64_t>(fraction * static_cast<double>(total) + 0.999999), 1);
    std::uint64_t cumulative = 0;
    for (int b = first; b <= last; ++b) {
      cumulative += now.bins[static_cast<std::size_t>(b)];
      if (cumulative >= needed) return binUpperEdgeNs(b);
    }
    return s.max_ns;
  };
  s.p50_ns = percentile(0.50);
  s.p99_ns = percentile(0.99);
  s.p999_ns = percentile(0.999);
  return s;
}

std::string toString(const TimingStats& stats) {
  char text[200];
  std::snprintf(text, sizeof text,
                "n=%llu min=%.1fus p50=%.0fus p99=%.0fus p99.9=%.0fus max=%.1fus mean=%.1fus",
                static_cast<unsigned long long>(stats.count), stats.min_ns / 1e3,
                stats.p50_ns / 1e3, stats.p99_ns / 1e3, stats.p999_ns / 1e3, stats.max_ns / 1e3,
                stats.mean_ns / 1e3);
  return text;
}

}  // namespace graspd::rt
