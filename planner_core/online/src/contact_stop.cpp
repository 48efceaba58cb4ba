// Per-finger contact stop; see contact_stop.hpp.
#include "planner_online/contact_stop.hpp"

#include <algorithm>
#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

ContactStopDetector::ContactStopDetector(Config config) : config_(config) {
  if (config_.layout.fingerCount() == 0) throw InvalidInput("layout", "needs at least one finger");
  if (!std::isfinite(config_.torque_residual_threshold) ||
      !(config_.torque_residual_threshold >= 0.0))
    throw InvalidInput("torque_residual_threshold", "must be finite and ≥ 0 (N·m; 0 disables it)");
  if (!(config_.kept_deflection >= 0.0 && config_.kept_deflection <= 1.0))
    throw InvalidInput("kept_deflection", "must be in [0, 1] (the share of the spring's deflection kept)");
}

void ContactStopDetector::reset() noexcept {
  events_.fill(Event{});
  newly_stopped_ = 0;
}

bool ContactStopDetector::allStopped() const noexcept {
  for (int f = 0; f < config_.layout.fingerCount(); ++f) {
    if (!stopped(f)) return false;
  }
  return true;
}

CycleStatus ContactStopDetector::update(std::uint64_t cycle, double time_s,
                                        std::span<const bool> tactile_contact,
                                        std::span<const double> torque_residual,
                                        std::span<double> motor_command,
                                        std::span<const double> link_position) noexcept {
  const JointLayout& layout = config_.layout;
  const auto fingers = static_cast<std::size_t>(layout.fingerCount());
  if (tactile_contact.size() != fingers ||
      (!torque_residual.empty() && torque_residual.size() != fingers) ||
      motor_command.size() != static_cast<std::size_t>(layout.jointCount()) ||
      (!link_position.empty() && link_position.size() != motor_command.size()))
    return CycleStatus::WrongSize;
  const double threshold = config_.torque_residual_threshold;
  newly_stopped_ = 0;
  for (int f = 0; f < layout.fingerCount(); ++f) {
    const auto command = layout.fingerSlice(motor_command, f);
    auto& frozen = frozen_[static_cast<std::size_t>(f)];
    if (!stopped(f)) {
      Cause cause = Cause::None;
      if (tactile_contact[static_cast<std::size_t>(f)]) {
        cause = Cause::Tactile;
      } else if (!torque_residual.empty() && threshold > 0.0 &&
                 torque_residual[static_cast<std::size_t>(f)] > threshold) {
        cause = Cause::TorqueResidual;
      }
      if (cause == Cause::None) continue;
      events_[static_cast<std::size_t>(f)] = {cause, cycle, time_s};
      std::copy(command.begin(), command.end(), frozen.begin());
      if (!link_position.empty()) {
        const auto q = layout.fingerSlice(link_position, f);
        const double r = config_.kept_deflection;
        for (std::size_t k = 0; k < command.size(); ++k) frozen[k] = q[k] + r * (command[k] - q[k]);
      }
      newly_stopped_ |= 1u << f;
    }
    std::copy(frozen.begin(), frozen.begin() + static_cast<std::ptrdiff_t>(command.size()),
              command.begin());
  }
  return CycleStatus::Ok;
}

std::string_view toString(ContactStopDetector::Cause cause) noexcept {
  switch (cause) {
    case ContactStopDetector::Cause::None:
      return "none";
    case ContactStopDetector::Cause::Tactile:
      return "tactile";
    case ContactStopDetector::Cause::TorqueResidual:
      return "torque_residual";
  }
  return "unknown";
}

}  // namespace graspd::online
