// A latched loop fault in words; see fault_description.hpp.
#include "control/fault_description.hpp"

#include <cstdio>

namespace graspd::control {

std::string_view toString(FaultField field) noexcept {
  switch (field) {
    case FaultField::None: return "none";
    case FaultField::JointCount: return "joint_count";
    case FaultField::LinkAngle: return "joint_position";
    case FaultField::MotorAngle: return "motor_position";
    case FaultField::JointTorque: return "joint_torque";
    case FaultField::ArmJointAngle: return "joints";
    case FaultField::ArmPosition: return "pose.position";
    case FaultField::ArmOrientation: return "pose.orientation";
    case FaultField::TactileCount: return "sensel";
    case FaultField::TactileRows: return "rows";
    case FaultField::TactileCols: return "cols";
    case FaultField::TactileRegions: return "fingertip_count";
    case FaultField::LinkStatus: return "link";
    case FaultField::HandWrite: return "write";
    case FaultField::MotorCommand: return "motor_command";
    case FaultField::ForceLaw: return "force_law";
    case FaultField::MotorTracking: return "motor_tracking";
    case FaultField::LinkTracking: return "link_tracking";
    case FaultField::Torque: return "torque";
  }
  return "unknown";
}

namespace {

std::string format(const char* pattern, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

std::string format(const char* pattern, double a) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a);
  return text;
}

std::string jointName(int j, const std::vector<std::string>& names) {
  if (j >= 0 && static_cast<std::size_t>(j) < names.size()) return names[static_cast<std::size_t>(j)];
  return "joint " + std::to_string(j);
}

// "hand joint_position[3] (index.flexion_1)"
std::string where(const FaultDetail& d, const std::vector<std::string>& names) {
  std::string s = d.has_device ? std::string(drivers::toString(d.device)) + " " : std::string();
  s += std::string(toString(d.field));
  if (d.index >= 0) s += "[" + std::to_string(d.index) + "]";
  const bool hand_joint = d.field == FaultField::LinkAngle || d.field == FaultField::MotorAngle ||
                          d.field == FaultField::JointTorque || d.field == FaultField::MotorCommand ||
                          d.field == FaultField::MotorTracking || d.field == FaultField::LinkTracking ||
                          d.field == FaultField::Torque;
  if (hand_joint && d.index >= 0) s += " (" + jointName(d.index, names) + ")";
  return s;
}

std::string valueText(const FaultDetail& d) {
  switch (d.field) {
    case FaultField::LinkAngle:
    case FaultField::MotorAngle:
    case FaultField::ArmJointAngle:
      return format("= %.4g rad, beyond %.4g rad (the limit and its tolerance)", d.value, d.bound);
    case FaultField::JointTorque: return format("= %.4g N·m, beyond the sensor's ±%.4g N·m", d.value, d.bound);
    case FaultField::ArmPosition:
      return d.index >= 0 ? format("= %.4g m: not a finite position (reach %.4g m)", d.value, d.bound)
                          : format("%.4g m from the workspace centre, beyond %.4g m", d.value, d.bound);
    case FaultField::ArmOrientation: return format("has norm %.6g, not a unit quaternion (±%.1g)", d.value, d.bound);
    case FaultField::TactileCount: return format("= %.0f counts, beyond the sheet's %.0f", d.value, d.bound);
    case FaultField::TactileRows:
    case FaultField::TactileCols:
    case FaultField::TactileRegions:
    case FaultField::JointCount: return format("= %.0f, expected %.0f", d.value, d.bound);
    case FaultField::MotorCommand: return format("= %g: not a finite number, no command was made from it", d.value);
    case FaultField::ForceLaw: return "a non-finite force, gravity or posture";
    case FaultField::MotorTracking: return format("lags its command by %.3g rad, beyond %.3g rad", d.value, d.bound);
    case FaultField::LinkTracking: return format("lags its free motor by %.3g rad, beyond %.3g rad", d.value, d.bound);
    case FaultField::Torque: return format("asked beyond %.2g of its torque limit", d.bound);
    case FaultField::HandWrite:
      return format("refused %.0f commands in a row (bound %.0f), ", d.value, d.bound) + drivers::toString(d.status);
    case FaultField::LinkStatus: {
      std::string s = drivers::toString(d.status);
      if (d.sample_age_ns < 0) return s + ", no sample yet";
      return s + format(", last good sample %.1f ms ago", static_cast<double>(d.sample_age_ns) * 1e-6);
    }
    case FaultField::None: break;
  }
  return "";
}

}  // namespace

std::string describeFault(LoopFault fault, const FaultDetail& detail, const std::vector<std::string>& joint_names) {
  std::string out(toString(fault));
  if (fault == LoopFault::Overrun) return out + format(": %.0f missed deadlines in the bucket, budget %.0f", detail.value, detail.bound);
  if (detail.field == FaultField::None) return out;
  return out + ": " + where(detail, joint_names) + " " + valueText(detail);
}

}  // namespace graspd::control
