// cyclictest as the wake-up floor; see cyclictest_floor.hpp.
#include "cyclictest_floor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>
#include <vector>

namespace graspd::bench {

namespace {

// The value after "# <name>:" on a line of its own, or -1.
long long hashField(const std::string& output, const std::string& name) {
  const std::string key = "# " + name + ":";
  const std::size_t at = output.find(key);
  if (at == std::string::npos) return -1;
  return std::atoll(output.c_str() + at + key.size());
}

// The upper edge of the first bin where the cumulative count reaches ⌈fraction·total⌉, as
// rt::TimingHistogram counts it, never above the maximum.
std::int64_t percentileNs(const std::vector<std::uint64_t>& bins, std::uint64_t total, double fraction, std::int64_t max_ns) {
  const std::uint64_t wanted = std::max<std::uint64_t>(static_cast<std::uint64_t>(std::ceil(fraction * static_cast<double>(total))), 1);
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    seen += bins[b];
    if (seen >= wanted) return std::min<std::int64_t>(static_cast<std::int64_t>(b + 1) * 1000, max_ns);
  }
  return max_ns;  // in the overflow
}

}  // namespace

CyclictestFloor parseCyclictestHistogram(const std::string& output) {
  CyclictestFloor result;
  std::vector<std::uint64_t> bins;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] < '0' || line[0] > '9') continue;
    std::istringstream row(line);
    std::size_t bin = 0;
    std::uint64_t count = 0;
    if (!(row >> bin >> count)) continue;
    if (bin >= bins.size()) bins.resize(bin + 1, 0);
    bins[bin] += count;
  }
  const long long max_us = hashField(output, "Max Latencies");
  const long long overflows = hashField(output, "Histogram Overflows");
  if (bins.empty() || max_us < 0 || overflows < 0) {
    result.error = "cyclictest printed no histogram (rows, \"# Max Latencies:\", \"# Histogram Overflows:\"):\n" + output;
    return result;
  }
  result.overflows = static_cast<std::uint64_t>(overflows);
  for (const std::uint64_t c : bins) result.count += c;
  result.count += result.overflows;
  // cyclictest's maximum is in whole µs, truncated like its bins: the upper edge is one more.
  result.max_ns = (max_us + 1) * 1000;
  result.p50_ns = percentileNs(bins, result.count, 0.50, result.max_ns);
  result.p99_ns = percentileNs(bins, result.count, 0.99, result.max_ns);
  result.p999_ns = percentileNs(bins, result.count, 0.999, result.max_ns);
  return result;
}

CyclictestFloor runCyclictest(const CyclictestSettings& s) {
  std::ostringstream command;
  command << s.executable << " --quiet --mlockall --laptop --threads=1 --policy=fifo --priority=" << s.priority
          << " --interval=" << s.period_us << " --histogram=" << s.histogram_us << " --duration=" << static_cast<long long>(s.seconds + 0.5)
          << " 2>&1";
  FILE* pipe = popen(command.str().c_str(), "r");
  CyclictestFloor result;
  if (pipe == nullptr) {
    result.error = "could not start: " + command.str();
    return result;
  }
  std::string output;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  if (status != 0) {
    result.error = "`" + command.str() + "` exited with status " + std::to_string(status) +
                  " (is rt-tests installed, and SCHED_FIFO allowed?):\n" + output;
    return result;
  }
  return parseCyclictestHistogram(output);
}

}  // namespace graspd::bench
