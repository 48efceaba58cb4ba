// CommandLimiter: the limits every motor command passes on its way to the hand, whatever the mode
// computed it:
//   1. joint limits:     lower ≤ θ ≤ upper (the hand's firmware would clamp there anyway);
//   2. torque limit:     |K(θ − q)| ≤ margin · τ_max, i.e. θ ∈ [q − m·τ_max/K, q + m·τ_max/K];
//   3. motor speed:      |θ − θ_previous| ≤ speed · dt, so a command never jumps.
// The speed limit comes last: a window that moved (q moved) is followed at the motor speed, not
// jumped to. Units rad, rad/s, N·m, N·m/rad, s; joints in JointLayout order.
// Real-time: apply() is noexcept, allocation-free, O(joints).
#pragma once

#include <span>

#include "control/loop_interface.hpp"

namespace graspd::control {

struct CommandLimits {
  int joints = 0;
  JointArray lower{}, upper{};   // rad
  JointArray stiffness{};        // N·m/rad, > 0
  JointArray torque_limit{};     // N·m, > 0
  double motor_speed = 1.0;      // rad/s, > 0
  double torque_margin = 1.0;    // (0, 1]
};

struct LimitReport {
  bool torque_clamped = false;  // the torque window cut the desired command
  bool speed_clamped = false;
  int worst_joint = -1;         // the joint cut most by the torque window
};

class CommandLimiter {
 public:
  // Throws online::InvalidInput naming the field for a non-positive stiffness, limit or speed.
  explicit CommandLimiter(const CommandLimits& limits);

  // desired: in, the mode's commands; out, the limited ones (joints entries each span).
  [[nodiscard]] LimitReport apply(std::span<const double> q, std::span<const double> previous,
                                  std::span<double> desired, double dt) const noexcept;
  // The torque window's half-width of joint j, rad.
  double torqueWindow(int j) const noexcept;
  const CommandLimits& limits() const noexcept { return limits_; }

 private:
  CommandLimits limits_;
};

}  // namespace graspd::control
