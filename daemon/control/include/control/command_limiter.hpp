// CommandLimiter: the limits every motor command passes on its way to the hand, whatever the mode
// computed it, in this order:
//   1. torque limit:     |K(θ − q)| ≤ margin · τ_max, i.e. θ ∈ [q − m·τ_max/K, q + m·τ_max/K];
//   2. motor speed:      |θ − θ_previous| ≤ speed · dt, so a command never jumps;
//   3. joint limits:     lower ≤ θ ≤ upper — last, so nothing before it (a window around a
//                        measured q outside the limits, a previous command) can carry a command
//                        out of the hand's model (design.md, "Samples are checked before use").
// The speed limit follows the window: a window that moved (q moved) is followed at the motor
// speed, not jumped to. A NaN or infinity in any input is never turned into a command: apply()
// reports it (invalid_input, the joint and which input) and leaves the previous command, itself
// clamped into the limits, in its place.
// Units rad, rad/s, N·m, N·m/rad, s; joints in JointLayout order.
// Real-time: apply() is noexcept, allocation-free, O(joints).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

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

// Which input of apply() held a value that is not a finite number.
enum class LimiterInput : std::uint8_t { None, MeasuredPosition, PreviousCommand, DesiredCommand, Period };
std::string_view toString(LimiterInput input) noexcept;

struct LimitReport {
  bool torque_clamped = false;  // the torque window cut the desired command
  bool speed_clamped = false;
  bool limit_clamped = false;   // the joint limits cut the command (the last stage)
  int worst_joint = -1;         // the joint cut most by the torque window
  bool invalid_input = false;   // a NaN or infinity in an input: no command was computed
  LimiterInput invalid = LimiterInput::None;
  int invalid_joint = -1;
  double invalid_value = 0.0;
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
  // θ clamped into joint j's limits (a NaN becomes the lower limit: never a command).
  double clampToLimits(int j, double theta) const noexcept;
  const CommandLimits& limits() const noexcept { return limits_; }

 private:
  // The first non-finite entry of the inputs, reported; false when all are finite.
  bool findInvalid(std::span<const double> q, std::span<const double> previous, std::span<const double> desired,
                   double dt, LimitReport& report) const noexcept;

  CommandLimits limits_;
};

}  // namespace graspd::control
