// The limits on every motor command; see command_limiter.hpp.
#include "control/command_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "planner_online/invalid_input.hpp"

namespace graspd::control {

std::string_view toString(LimiterInput input) noexcept {
  switch (input) {
    case LimiterInput::None: return "none";
    case LimiterInput::MeasuredPosition: return "measured_position";
    case LimiterInput::PreviousCommand: return "previous_command";
    case LimiterInput::DesiredCommand: return "desired_command";
    case LimiterInput::Period: return "period";
  }
  return "unknown";
}

CommandLimiter::CommandLimiter(const CommandLimits& limits) : limits_(limits) {
  using online::InvalidInput;
  if (limits.joints < 1 || limits.joints > kMaxJoints)
    throw InvalidInput("limits.joints", "expected 1 … " + std::to_string(kMaxJoints));
  if (!(limits.motor_speed > 0.0) || !std::isfinite(limits.motor_speed))
    throw InvalidInput("limits.motor_speed", "expected a finite speed > 0 rad/s");
  if (!(limits.torque_margin > 0.0 && limits.torque_margin <= 1.0))
    throw InvalidInput("limits.torque_margin", "expected in (0, 1]");
  for (int j = 0; j < limits.joints; ++j) {
    const std::string at = "[" + std::to_string(j) + "]";
    if (!(limits.stiffness[j] > 0.0) || !std::isfinite(limits.stiffness[j]))
      throw InvalidInput("stiffness" + at, "expected a finite stiffness > 0 N·m/rad");
    if (!(limits.torque_limit[j] > 0.0) || !std::isfinite(limits.torque_limit[j]))
      throw InvalidInput("torque_limits" + at, "expected a finite limit > 0 N·m");
    if (!(limits.lower[j] < limits.upper[j]) || !std::isfinite(limits.lower[j]) || !std::isfinite(limits.upper[j]))
      throw InvalidInput("joint_limits" + at, "expected finite limits, lower < upper");
  }
}

double CommandLimiter::torqueWindow(int j) const noexcept {
  return limits_.torque_margin * limits_.torque_limit[j] / limits_.stiffness[j];
}

double CommandLimiter::clampToLimits(int j, double theta) const noexcept {
  if (std::isnan(theta)) return limits_.lower[j];
  return std::clamp(theta, limits_.lower[j], limits_.upper[j]);
}

bool CommandLimiter::findInvalid(std::span<const double> q, std::span<const double> previous,
                                 std::span<const double> desired, double dt, LimitReport& report) const noexcept {
  auto mark = [&](LimiterInput input, int j, double value) {
    report.invalid_input = true;
    report.invalid = input;
    report.invalid_joint = j;
    report.invalid_value = value;
    return true;
  };
  if (!std::isfinite(dt) || dt < 0.0) return mark(LimiterInput::Period, -1, dt);
  for (int j = 0; j < limits_.joints; ++j) {
    if (!std::isfinite(q[j])) return mark(LimiterInput::MeasuredPosition, j, q[j]);
    if (!std::isfinite(previous[j])) return mark(LimiterInput::PreviousCommand, j, previous[j]);
    if (!std::isfinite(desired[j])) return mark(LimiterInput::DesiredCommand, j, desired[j]);
  }
  return false;
}

LimitReport CommandLimiter::apply(std::span<const double> q, std::span<const double> previous,
                                  std::span<double> desired, double dt) const noexcept {
  LimitReport report;
  if (findInvalid(q, previous, desired, dt, report)) {
    // No command from a value that is not a number: the previous one stays, inside the limits.
    for (int j = 0; j < limits_.joints; ++j) desired[j] = clampToLimits(j, previous[j]);
    return report;
  }
  double worst_cut = 0.0;
  const double step = limits_.motor_speed * dt;
  for (int j = 0; j < limits_.joints; ++j) {
    const double window = torqueWindow(j);
    const double windowed = std::clamp(desired[j], q[j] - window, q[j] + window);
    const double cut = std::abs(windowed - desired[j]);
    if (cut > 1e-12) {
      report.torque_clamped = true;
      if (cut > worst_cut) {
        worst_cut = cut;
        report.worst_joint = j;
      }
    }
    const double stepped = std::clamp(windowed, previous[j] - step, previous[j] + step);
    report.speed_clamped = report.speed_clamped || stepped != windowed;
    const double limited = clampToLimits(j, stepped);
    report.limit_clamped = report.limit_clamped || limited != stepped;
    desired[j] = limited;
  }
  return report;
}

}  // namespace graspd::control
