// PA10 frames (see the header).
#include "wire/arm_protocol.hpp"

#include <cmath>

#include "wire/byte_order.hpp"

namespace graspd::wire::arm {
namespace {

void putPose(std::uint8_t* p, const Pose& pose) {
  for (int i = 0; i < 3; ++i) putLe<double>(p + 8 * i, pose.position[static_cast<std::size_t>(i)]);
  for (int i = 0; i < 4; ++i) putLe<double>(p + 24 + 8 * i, pose.orientation[static_cast<std::size_t>(i)]);
}

// False when any number is not finite.
bool getPose(const std::uint8_t* p, Pose& pose) noexcept {
  bool finite = true;
  for (int i = 0; i < 3; ++i) {
    pose.position[static_cast<std::size_t>(i)] = getLe<double>(p + 8 * i);
    finite = finite && std::isfinite(pose.position[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i < 4; ++i) {
    pose.orientation[static_cast<std::size_t>(i)] = getLe<double>(p + 24 + 8 * i);
    finite = finite && std::isfinite(pose.orientation[static_cast<std::size_t>(i)]);
  }
  return finite;
}

bool fail(DecodeCounters& counters, DecodeError error) noexcept {
  counters.count(error);
  return false;
}

}  // namespace

const char* toString(ArmMode mode) noexcept {
  switch (mode) {
    case ArmMode::Idle: return "idle";
    case ArmMode::Moving: return "moving";
    case ArmMode::Holding: return "holding";
    case ArmMode::Stopped: return "stopped";
    case ArmMode::Fault: return "fault";
  }
  return "unknown";
}

std::vector<std::uint8_t> encodePoseCommand(std::uint32_t sequence, const PoseCommand& command) {
  std::array<std::uint8_t, kPosePayload> payload{};
  putPose(payload.data(), command.pose);
  putLe<double>(payload.data() + 56, command.max_speed);
  putLe<double>(payload.data() + 64, command.max_angular_speed);
  return encodeFrame(kMagic, kTypePoseCommand, sequence, payload);
}

std::vector<std::uint8_t> encodeTrajectory(std::uint32_t sequence, const Trajectory& trajectory) {
  std::vector<std::uint8_t> payload(8 + static_cast<std::size_t>(trajectory.count) * kWaypointBytes);
  putLe<std::uint32_t>(payload.data(), static_cast<std::uint32_t>(trajectory.count));
  for (int w = 0; w < trajectory.count; ++w) {
    std::uint8_t* p = payload.data() + 8 + static_cast<std::size_t>(w) * kWaypointBytes;
    putLe<double>(p, trajectory.waypoints[static_cast<std::size_t>(w)].time_from_start);
    putPose(p + 8, trajectory.waypoints[static_cast<std::size_t>(w)].pose);
  }
  return encodeFrame(kMagic, kTypeTrajectory, sequence, payload);
}

std::vector<std::uint8_t> encodeStop(std::uint32_t sequence) { return encodeFrame(kMagic, kTypeStop, sequence, {}); }
std::vector<std::uint8_t> encodeHold(std::uint32_t sequence) { return encodeFrame(kMagic, kTypeHold, sequence, {}); }

std::vector<std::uint8_t> encodeArmState(std::uint32_t sequence, const ArmState& state) {
  std::array<std::uint8_t, kStatePayload> payload{};
  std::uint8_t* p = payload.data();
  putLe<std::uint64_t>(p, state.arm_time_ns);
  p[8] = static_cast<std::uint8_t>(state.mode);
  p[9] = state.fault_code;
  putLe<std::uint32_t>(p + 12, state.command_sequence);
  putPose(p + 16, state.pose);
  for (int j = 0; j < kArmJoints; ++j) putLe<double>(p + 72 + 8 * j, state.joints[static_cast<std::size_t>(j)]);
  return encodeFrame(kMagic, kTypeArmState, sequence, payload);
}

bool decodeArmState(const FrameView& frame, ArmState& out, DecodeCounters& counters) noexcept {
  if (frame.type != kTypeArmState) return fail(counters, DecodeError::UnknownType);
  const auto& p = frame.payload;
  if (p.size() != kStatePayload || p[8] > static_cast<std::uint8_t>(ArmMode::Fault))
    return fail(counters, DecodeError::BadPayload);
  ArmState s;
  s.arm_time_ns = getLe<std::uint64_t>(p.data());
  s.mode = static_cast<ArmMode>(p[8]);
  s.fault_code = p[9];
  s.command_sequence = getLe<std::uint32_t>(p.data() + 12);
  s.sequence = frame.sequence;
  bool finite = getPose(p.data() + 16, s.pose);
  for (int j = 0; j < kArmJoints; ++j) {
    s.joints[static_cast<std::size_t>(j)] = getLe<double>(p.data() + 72 + 8 * j);
    finite = finite && std::isfinite(s.joints[static_cast<std::size_t>(j)]);
  }
  if (!finite) return fail(counters, DecodeError::BadPayload);
  out = s;
  return true;
}

bool decodeCommand(const FrameView& frame, Command& out, DecodeCounters& counters) noexcept {
  const auto& p = frame.payload;
  out.type = frame.type;
  out.sequence = frame.sequence;
  switch (frame.type) {
    case kTypePoseCommand: {
      if (p.size() != kPosePayload || !getPose(p.data(), out.pose.pose)) return fail(counters, DecodeError::BadPayload);
      out.pose.max_speed = getLe<double>(p.data() + 56);
      out.pose.max_angular_speed = getLe<double>(p.data() + 64);
      if (!(out.pose.max_speed > 0.0) || !(out.pose.max_angular_speed > 0.0) ||
          !std::isfinite(out.pose.max_speed) || !std::isfinite(out.pose.max_angular_speed))
        return fail(counters, DecodeError::BadPayload);
      return true;
    }
    case kTypeTrajectory: {
      if (p.size() < 8) return fail(counters, DecodeError::BadPayload);
      const std::uint32_t count = getLe<std::uint32_t>(p.data());
      if (count < 1 || count > kMaxWaypoints || p.size() != 8 + count * kWaypointBytes)
        return fail(counters, DecodeError::BadPayload);
      out.trajectory.count = static_cast<int>(count);
      for (std::uint32_t w = 0; w < count; ++w) {
        const std::uint8_t* q = p.data() + 8 + w * kWaypointBytes;
        auto& waypoint = out.trajectory.waypoints[w];
        waypoint.time_from_start = getLe<double>(q);
        if (!std::isfinite(waypoint.time_from_start) || !getPose(q + 8, waypoint.pose))
          return fail(counters, DecodeError::BadPayload);
      }
      return true;
    }
    case kTypeStop:
    case kTypeHold:
      if (!p.empty()) return fail(counters, DecodeError::BadPayload);
      return true;
    default:
      return fail(counters, DecodeError::UnknownType);
  }
}

}  // namespace graspd::wire::arm
