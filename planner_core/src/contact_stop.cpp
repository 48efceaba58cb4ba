// Per-finger contact stop.
#include "planner_core/contact_stop.hpp"

#include <algorithm>

namespace graspd::planner {

ContactStopDetector::ContactStopDetector(Config config) noexcept : config_(config) {
  config_.fingers = std::clamp(config_.fingers, 0, kMaxFingers);
  config_.joints_per_finger = std::clamp(config_.joints_per_finger, 0, kMaxJointsPerFinger);
}

void ContactStopDetector::reset() noexcept {
  events_.fill(Event{});
}

bool ContactStopDetector::allStopped() const noexcept {
  for (int f = 0; f < config_.fingers; ++f) {
    if (!stopped(f)) return false;
  }
  return true;
}

std::uint32_t ContactStopDetector::update(std::uint64_t cycle, double time_s,
                                          const bool* tactile_contact,
                                          const double* torque_residual,
                                          double* motor_command) noexcept {
  std::uint32_t newly = 0;
  const int n = config_.joints_per_finger;
  for (int f = 0; f < config_.fingers; ++f) {
    double* command = motor_command + f * n;
    if (!stopped(f)) {
      Cause cause = Cause::None;
      if (tactile_contact[f]) {
        cause = Cause::Tactile;
      } else if (torque_residual && config_.torque_rise > 0.0 &&
                 torque_residual[f] > config_.torque_rise) {
        cause = Cause::TorqueRise;
      }
      if (cause == Cause::None) continue;
      events_[f] = {cause, cycle, time_s};
      std::copy(command, command + n, frozen_[f].begin());
      newly |= 1u << f;
    }
    std::copy(frozen_[f].begin(), frozen_[f].begin() + n, command);
  }
  return newly;
}

}  // namespace graspd::planner
