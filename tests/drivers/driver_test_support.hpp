// What the driver tests share: a running mock world with private endpoints, drivers loaded from
// the built plugins, and waiting for a status with a deadline.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"
#include "loader/plugin_loader.hpp"
#include "mocks/mock_world.hpp"
#include "rt/monotonic_clock.hpp"
#include "support/mock_world_config.hpp"

namespace graspd::testing {

inline loader::DriverHandle loadDriver(const std::string& plugin, const std::string& kind) {
  return loader::DriverPlugin::load(plugin, loader::defaultPluginDirectories()).create(kind);
}

// Polls condition every millisecond until it holds or timeout_ms passes; returns the ms waited
// (or −1 on time-out).
inline double waitFor(const std::function<bool()>& condition, int timeout_ms) {
  const std::int64_t start = rt::monotonicNowNs();
  while (rt::monotonicNowNs() - start < static_cast<std::int64_t>(timeout_ms) * 1'000'000) {
    if (condition()) return static_cast<double>(rt::monotonicNowNs() - start) * 1e-6;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return -1.0;
}

// A counter by name, among the decode errors by kind or the other counters; ~0 when absent.
inline std::uint64_t counter(const drivers::DriverDiagnostics& d, const std::string& name) {
  for (const auto* list : {&d.decode_errors, &d.counters})
    for (const auto& [key, value] : *list)
      if (key == name) return value;
  return ~0ULL;
}

}  // namespace graspd::testing
