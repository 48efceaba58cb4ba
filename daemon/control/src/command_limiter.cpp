// The limits on every motor command; see command_limiter.hpp.
#include "control/command_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "planner_online/invalid_input.hpp"

namespace graspd::control {

CommandLimiter::CommandLimiter(const CommandLimits& limits) : limits_(limits) {
  using online::InvalidInput;
  if (limits.joints < 1 || limits.joints > kMaxJoints)
    throw InvalidInput("limits.joints", "expected 1 … " + std::to_string(kMaxJoints));
  if (!(limits.motor_speed > 0.0)) throw InvalidInput("limits.motor_speed", "expected > 0 rad/s");
  if (!(limits.torque_margin > 0.0 && limits.torque_margin <= 1.0))
    throw InvalidInput("limits.torque_margin", "expected in (0, 1]");
  for (int j = 0; j < limits.joints; ++j) {
    const std::string at = "[" + std::to_string(j) + "]";
    if (!(limits.stiffness[j] > 0.0)) throw InvalidInput("stiffness" + at, "expected > 0 N·m/rad");
    if (!(limits.torque_limit[j] > 0.0)) throw InvalidInput("torque_limits" + at, "expected > 0 N·m");
    if (!(limits.lower[j] < limits.upper[j])) throw InvalidInput("joint_limits" + at, "expected lower < upper");
  }
}

double CommandLimiter::torqueWindow(int j) const noexcept {
  return limits_.torque_margin * limits_.torque_limit[j] / limits_.stiffness[j];
}

LimitReport CommandLimiter::apply(std::span<const double> q, std::span<const double> previous,
                                  std::span<double> desired, double dt) const noexcept {
  LimitReport report;
  double worst_cut = 0.0;
  const double step = limits_.motor_speed * dt;
  for (int j = 0; j < limits_.joints; ++j) {
    double theta = std::clamp(desired[j], limits_.lower[j], limits_.upper[j]);
    const double window = torqueWindow(j);
    const double windowed = std::clamp(theta, q[j] - window, q[j] + window);
    const double cut = std::abs(windowed - theta);
    if (cut > 1e-12) {
      report.torque_clamped = true;
      if (cut > worst_cut) {
        worst_cut = cut;
        report.worst_joint = j;
      }
    }
    const double limited = std::clamp(windowed, previous[j] - step, previous[j] + step);
    report.speed_clamped = report.speed_clamped || limited != windowed;
    desired[j] = limited;
  }
  return report;
}

}  // namespace graspd::control
