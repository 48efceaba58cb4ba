// bench/cyclictest_floor.hpp reads cyclictest's histogram in the loop's own terms: percentiles
// as upper edges of 1 µs bins at ⌈p·n⌉ (rt::TimingHistogram's rule), overflows counted and
// answered by the maximum; output without a histogram is an error that says so. The expected
// values are counted by hand from the histograms below.
#include <catch2/catch.hpp>

#include "../../bench/cyclictest_floor.hpp"

using graspd::bench::parseCyclictestHistogram;

TEST_CASE("cyclictest's histogram gives upper-edge percentiles at the ceiling rank, as the loop's histogram does") {
  // 1000 wake-ups: 500 in [5, 6) µs, 480 in [6, 7), 19 in [40, 41), 1 in [120, 121).
  const std::string output =
      "# /dev/cpu_dma_latency set to 0us\n# Histogram\n000004 000000\n000005 000500\n000006 000480\n"
      "000040 000019\n000120 000001\n# Total: 000001000\n# Min Latencies: 00005\n# Avg Latencies: 00006\n"
      "# Max Latencies: 00120\n# Histogram Overflows: 00000\n# Histogram Overflow at cycle number:\n# Thread 0:\n";
  const auto f = parseCyclictestHistogram(output);
  REQUIRE(f.error.empty());
  CHECK(f.count == 1000);
  CHECK(f.overflows == 0);
  CHECK(f.p50_ns == 6000);    // rank 500 is the last in [5, 6)
  CHECK(f.p99_ns == 41000);   // rank 990: 980 by 7 µs, then the bin [40, 41)
  CHECK(f.p999_ns == 41000);  // rank 999, still in [40, 41)
  CHECK(f.max_ns == 121000);  // 120 µs, truncated like the bins: below 121
}

TEST_CASE("Wake-ups past cyclictest's histogram are counted, and a percentile among them is the maximum") {
  // 995 in the bins, 5 past them, the worst at 25 ms.
  const std::string output = "000010 000990\n000500 000005\n# Max Latencies: 25000\n# Histogram Overflows: 00005\n";
  const auto f = parseCyclictestHistogram(output);
  REQUIRE(f.error.empty());
  CHECK(f.count == 1000);
  CHECK(f.overflows == 5);
  CHECK(f.p50_ns == 11000);
  CHECK(f.p99_ns == 11000);      // rank 990 is the last in [10, 11)
  CHECK(f.p999_ns == 25001000);  // rank 999: past the 995 binned
  CHECK(f.max_ns == 25001000);
}

TEST_CASE("Output without a histogram is an error naming what is missing") {
  const auto f = parseCyclictestHistogram("Unable to change scheduling policy!\nEither run as root or join realtime group\n");
  CHECK_THAT(f.error, Catch::Contains("no histogram") && Catch::Contains("Unable to change scheduling policy"));
  CHECK(f.count == 0);
}
