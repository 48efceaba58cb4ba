// The machine's own wake-up floor: Debian's cyclictest (rt-tests) run as a child process with the
// settings of graspd's control loop, its latency histogram read back into the loop's own terms.
//
// cyclictest's latency is what rt::PeriodicLoop records as wake-up latency: the time from a
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) deadline to the thread running again. Its
// histogram (-h) has 1 µs bins, bin b holding [b, b + 1) µs; percentiles here are upper bin edges,
// as rt/timing_histogram.hpp reports them, so "p99 = 60 µs" means the same on both sides. A
// percentile that falls past the histogram's last bin (an overflow) is reported as the maximum.
// Not real-time code: it forks, reads a pipe and allocates.
#pragma once

#include <cstdint>
#include <string>

namespace graspd::bench {

struct CyclictestSettings {
  double seconds = 30.0;          // s: as long as the loop it is compared with
  int period_us = 1000;           // µs: graspd's loop runs at 1 kHz
  int priority = 80;              // SCHED_FIFO, as rt::RealtimeSettings gives the loop
  int histogram_us = 20000;       // µs: bins kept; later wake-ups count as overflows
  std::string executable = "cyclictest";
};

struct CyclictestFloor {
  std::uint64_t count = 0;        // wake-ups measured
  std::uint64_t overflows = 0;    // past histogram_us
  std::int64_t p50_ns = 0, p99_ns = 0, p999_ns = 0, max_ns = 0;
  std::string error;              // empty when it ran; else what went wrong and its output
};

// Runs cyclictest once, one thread, memory locked, without /dev/cpu_dma_latency (--laptop:
// graspd does not hold it either, and it would lower the floor for cyclictest alone).
CyclictestFloor runCyclictest(const CyclictestSettings& settings);

// Reads cyclictest's -q -h output (rows "bin count", then "# Max Latencies:", "# Histogram
// Overflows:"); error names what is missing.
CyclictestFloor parseCyclictestHistogram(const std::string& output);

}  // namespace graspd::bench
