// ArmDriver: the arm carrying the hand (the PA10). Commands: move the wrist to a pose with speed
// limits, follow a trajectory of timed poses, stop (decelerate and rest), hold (servo where it
// is). State in: the wrist pose, joint angles, the arm's mode.
//
// Frames and units: the wrist (flange) pose in the arm's base frame {W}, metres, unit quaternion
// (w, x, y, z); joint angles rad; times CLOCK_MONOTONIC ns of this host.
// Per-cycle calls: noexcept, allocation-free, no socket. read() from the control loop; the
// commands from one other thread (the sequencer): they are queued for the I/O thread.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/cycle_status.hpp"
#include "drivers/driver.hpp"

namespace graspd::drivers {

inline constexpr int kMaxArmJoints = 7;
inline constexpr int kMaxTrajectoryPoints = 32;

struct WristPose {
  std::array<double, 3> position{};                        // m, {W}
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};   // w, x, y, z (unit)
};

struct TrajectoryPoint {
  double time_from_start = 0.0;  // s, increasing
  WristPose pose;
};

enum class ArmMode : std::uint8_t { Idle, Moving, Holding, Stopped, Fault };

constexpr const char* toString(ArmMode mode) noexcept {
  switch (mode) {
    case ArmMode::Idle: return "idle";
    case ArmMode::Moving: return "moving";
    case ArmMode::Holding: return "holding";
    case ArmMode::Stopped: return "stopped";
    case ArmMode::Fault: return "fault";
  }
  return "unknown";
}

struct ArmSample {
  WristPose pose;
  std::array<double, kMaxArmJoints> joints{};  // rad
  ArmMode mode = ArmMode::Idle;
  std::uint8_t fault_code = 0;
  std::uint32_t command_sequence = 0;  // the arm's acknowledgement of commands (see protocols)
  std::uint32_t sequence = 0;
  std::int64_t receive_time_ns = 0;
};

class ArmDriver : public Driver {
 public:
  DeviceKind kind() const noexcept final { return DeviceKind::Arm; }
  [[nodiscard]] virtual CycleStatus read(ArmSample& out) noexcept = 0;
  // max_speed m/s, max_angular_speed rad/s, both > 0.
  [[nodiscard]] virtual CycleStatus commandPose(const WristPose& pose, double max_speed,
                                                double max_angular_speed) noexcept = 0;
  // 1 … kMaxTrajectoryPoints points.
  [[nodiscard]] virtual CycleStatus commandTrajectory(std::span<const TrajectoryPoint> points) noexcept = 0;
  [[nodiscard]] virtual CycleStatus stop() noexcept = 0;
  [[nodiscard]] virtual CycleStatus hold() noexcept = 0;
};

}  // namespace graspd::drivers
