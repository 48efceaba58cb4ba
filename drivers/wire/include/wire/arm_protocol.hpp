// The PA10 control-unit protocol (docs/protocols.md, "PA10"): stream frames
// (wire/stream_frame.hpp) with magic "PA10" over TCP; graspd is the client.
//
//   type 1   PoseCommand  graspd → arm  position[3] f64 (m), orientation w,x,y,z f64,
//                                       max_speed f64 (m/s), max_angular_speed f64 (rad/s)
//   type 2   Trajectory   graspd → arm  u32 count (1–32), u32 reserved, then count waypoints of
//                                       time_from_start f64 (s), position[3] f64, w,x,y,z f64
//   type 3   Stop         graspd → arm  (empty) decelerate to rest and stay there
//   type 4   Hold         graspd → arm  (empty) servo the current pose
//   type 16  ArmState     arm → graspd  u64 arm_time_ns, u8 mode, u8 fault_code, u16 reserved,
//                                       u32 command_sequence, position[3] f64,
//                                       w,x,y,z f64, joints[7] f64 (rad)
//
// Frames: the wrist (flange) pose in the arm's base frame {W}, metres, unit quaternion.
// command_sequence is the sequence number of the last command frame the arm accepted.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "wire/stream_frame.hpp"

namespace graspd::wire::arm {

inline constexpr std::uint32_t kMagic = magicOf("PA10");
inline constexpr std::uint8_t kTypePoseCommand = 1;
inline constexpr std::uint8_t kTypeTrajectory = 2;
inline constexpr std::uint8_t kTypeStop = 3;
inline constexpr std::uint8_t kTypeHold = 4;
inline constexpr std::uint8_t kTypeArmState = 16;
inline constexpr int kMaxWaypoints = 32;
inline constexpr std::size_t kPosePayload = 72;
inline constexpr std::size_t kWaypointBytes = 64;
inline constexpr std::size_t kStatePayload = 128;
inline constexpr std::size_t kMaxPayload = 8 + kMaxWaypoints * kWaypointBytes;
inline constexpr int kArmJoints = 7;

enum class ArmMode : std::uint8_t { Idle = 0, Moving = 1, Holding = 2, Stopped = 3, Fault = 4 };
const char* toString(ArmMode mode) noexcept;

struct Pose {
  std::array<double, 3> position{};                   // m, in {W}
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
};

struct PoseCommand {
  Pose pose;
  double max_speed = 0.1;          // m/s
  double max_angular_speed = 0.5;  // rad/s
};

struct Waypoint {
  double time_from_start = 0.0;  // s
  Pose pose;
};

struct Trajectory {
  int count = 0;
  std::array<Waypoint, kMaxWaypoints> waypoints{};
};

struct ArmState {
  std::uint64_t arm_time_ns = 0;
  ArmMode mode = ArmMode::Idle;
  std::uint8_t fault_code = 0;
  std::uint32_t command_sequence = 0;
  std::uint32_t sequence = 0;  // of the state frame
  Pose pose;
  std::array<double, kArmJoints> joints{};
};

// A decoded command (the arm side: mock_world and a site's server).
struct Command {
  std::uint8_t type = 0;
  std::uint32_t sequence = 0;
  PoseCommand pose;
  Trajectory trajectory;
};

std::vector<std::uint8_t> encodePoseCommand(std::uint32_t sequence, const PoseCommand& command);
std::vector<std::uint8_t> encodeTrajectory(std::uint32_t sequence, const Trajectory& trajectory);
std::vector<std::uint8_t> encodeStop(std::uint32_t sequence);
std::vector<std::uint8_t> encodeHold(std::uint32_t sequence);
std::vector<std::uint8_t> encodeArmState(std::uint32_t sequence, const ArmState& state);

// False (and a counted error) for a wrong type, a wrong length, a count out of range, or a
// non-finite number.
bool decodeArmState(const FrameView& frame, ArmState& out, DecodeCounters& counters) noexcept;
bool decodeCommand(const FrameView& frame, Command& out, DecodeCounters& counters) noexcept;

}  // namespace graspd::wire::arm
