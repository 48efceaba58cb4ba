// Plausibility of driver samples; see sample_check.hpp.
#include "control/sample_check.hpp"

#include <cmath>
#include <string>

#include "planner_online/invalid_input.hpp"

namespace graspd::control {

namespace {

FaultDetail failed(drivers::DeviceKind device, FaultField field, int index, double value, double bound) noexcept {
  FaultDetail d;
  d.has_device = true;
  d.device = device;
  d.field = field;
  d.index = index;
  d.value = value;
  d.bound = bound;
  return d;
}

// A value outside [lower − tolerance, upper + tolerance] or not finite.
bool outside(double v, double lower, double upper, double tolerance) noexcept {
  return !(v >= lower - tolerance && v <= upper + tolerance);
}

}  // namespace

SampleCheck::SampleCheck(const SampleBounds& b) : bounds_(b) {
  using online::InvalidInput;
  if (b.joints < 1 || b.joints > kMaxJoints) throw InvalidInput("plausibility.joints", "expected 1 … " + std::to_string(kMaxJoints));
  if (!(b.angle_tolerance >= 0.0) || !std::isfinite(b.angle_tolerance))
    throw InvalidInput("plausibility.joint_tolerance_deg", "expected a finite angle ≥ 0");
  if (!(b.torque_range > 0.0) || !std::isfinite(b.torque_range))
    throw InvalidInput("plausibility.torque_range", "expected a finite torque > 0 N·m");
  if (b.arm_joints < 1 || b.arm_joints > drivers::kMaxArmJoints)
    throw InvalidInput("plausibility.arm_joint_limits_deg", "expected 1 … 7 joints");
  for (int j = 0; j < b.arm_joints; ++j)
    if (!(b.arm_lower[j] < b.arm_upper[j]) || !std::isfinite(b.arm_lower[j]) || !std::isfinite(b.arm_upper[j]))
      throw InvalidInput("plausibility.arm_joint_limits_deg[" + std::to_string(j) + "]", "expected finite limits, lower < upper");
  if (!(b.workspace_reach > 0.0) || !std::isfinite(b.workspace_reach))
    throw InvalidInput("plausibility.workspace_margin", "expected a finite reach > 0 m");
  if (!(b.quaternion_tolerance > 0.0 && b.quaternion_tolerance < 0.5))
    throw InvalidInput("plausibility.quaternion_tolerance", "expected in (0, 0.5)");
  if (b.tactile_max_count < 1 || b.tactile_max_count > 255)
    throw InvalidInput("plausibility.tactile_max_count", "expected 1 … 255 raw counts");
}

FaultDetail SampleCheck::checkHand(const drivers::HandSample& s) const noexcept {
  using drivers::DeviceKind;
  const SampleBounds& b = bounds_;
  if (s.joint_count != b.joints) return failed(DeviceKind::Hand, FaultField::JointCount, -1, s.joint_count, b.joints);
  for (int j = 0; j < b.joints; ++j) {
    const double q = s.joint_position[j], theta = s.motor_position[j], tau = s.joint_torque[j];
    if (outside(q, b.lower[j], b.upper[j], b.angle_tolerance))
      return failed(DeviceKind::Hand, FaultField::LinkAngle, j, q, q < b.lower[j] ? b.lower[j] - b.angle_tolerance : b.upper[j] + b.angle_tolerance);
    if (outside(theta, b.lower[j], b.upper[j], b.angle_tolerance))
      return failed(DeviceKind::Hand, FaultField::MotorAngle, j, theta,
                    theta < b.lower[j] ? b.lower[j] - b.angle_tolerance : b.upper[j] + b.angle_tolerance);
    if (!(std::abs(tau) <= b.torque_range)) return failed(DeviceKind::Hand, FaultField::JointTorque, j, tau, b.torque_range);
  }
  return {};
}

FaultDetail SampleCheck::checkArm(const drivers::ArmSample& s) const noexcept {
  using drivers::DeviceKind;
  const SampleBounds& b = bounds_;
  for (int j = 0; j < b.arm_joints; ++j)
    if (outside(s.joints[j], b.arm_lower[j], b.arm_upper[j], 0.0))
      return failed(DeviceKind::Arm, FaultField::ArmJointAngle, j, s.joints[j], s.joints[j] < b.arm_lower[j] ? b.arm_lower[j] : b.arm_upper[j]);
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(s.pose.position[i])) return failed(DeviceKind::Arm, FaultField::ArmPosition, i, s.pose.position[i], b.workspace_reach);
  // hypot: no overflow for a pose at 1e300 m, which must be reported as such, not as infinity.
  const double distance = std::hypot(s.pose.position[0] - b.workspace_center[0], s.pose.position[1] - b.workspace_center[1],
                                     s.pose.position[2] - b.workspace_center[2]);
  if (distance > b.workspace_reach) return failed(DeviceKind::Arm, FaultField::ArmPosition, -1, distance, b.workspace_reach);
  double n2 = 0.0;
  for (const double c : s.pose.orientation) n2 += c * c;
  const double norm = std::sqrt(n2);
  if (!(std::abs(norm - 1.0) <= b.quaternion_tolerance))
    return failed(DeviceKind::Arm, FaultField::ArmOrientation, -1, norm, b.quaternion_tolerance);
  return {};
}

FaultDetail SampleCheck::checkTactile(const drivers::TactileSample& s) const noexcept {
  using drivers::DeviceKind;
  const SampleBounds& b = bounds_;
  if (b.tactile_rows > 0 && s.rows != b.tactile_rows) return failed(DeviceKind::Tactile, FaultField::TactileRows, -1, s.rows, b.tactile_rows);
  if (b.tactile_cols > 0 && s.cols != b.tactile_cols) return failed(DeviceKind::Tactile, FaultField::TactileCols, -1, s.cols, b.tactile_cols);
  if (b.fingers > 0 && s.fingertip_count < b.fingers)
    return failed(DeviceKind::Tactile, FaultField::TactileRegions, -1, s.fingertip_count, b.fingers);
  const int tips = s.fingertip_count < drivers::kMaxFingertips ? s.fingertip_count : drivers::kMaxFingertips;
  for (int f = 0; f < tips; ++f)
    for (int k = 0; k < 16; ++k) {
      const int count = s.fingertips[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)];
      if (count > b.tactile_max_count) return failed(DeviceKind::Tactile, FaultField::TactileCount, 16 * f + k, count, b.tactile_max_count);
    }
  return {};
}

}  // namespace graspd::control
