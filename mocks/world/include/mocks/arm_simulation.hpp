// ArmSimulation: the simulated PA10 — the wrist moves toward a commanded pose along a straight
// line and a shortest rotation, no faster than the command's linear and angular speed limits;
// a trajectory is followed waypoint by waypoint at its times (each segment speed-limited);
// stop halts at once (the mock has no deceleration model), hold keeps the current pose.
// The mock has no PA10 kinematics: joint angles it reports are zero.
//
// Frames and units: the wrist (flange) pose in {W}; m, rad, s.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "wire/arm_protocol.hpp"

namespace graspd::mocks {

class ArmSimulation {
 public:
  explicit ArmSimulation(const Eigen::Isometry3d& initial) : pose_(initial), target_(initial) {}

  void apply(const wire::arm::Command& command);
  void step(double dt);
  // The arm drops to Stopped (a disconnect, or fault injection); fault sets Fault with a code.
  void stopNow() { mode_ = wire::arm::ArmMode::Stopped; target_ = pose_; trajectory_.clear(); }
  void setFault(std::uint8_t code) { mode_ = wire::arm::ArmMode::Fault; fault_code_ = code; target_ = pose_; trajectory_.clear(); }
  // The arm-side reset after a fault: stopped, ready for commands.
  void clearFault() {
    if (mode_ == wire::arm::ArmMode::Fault) mode_ = wire::arm::ArmMode::Stopped;
    fault_code_ = 0;
  }

  const Eigen::Isometry3d& pose() const { return pose_; }
  wire::arm::ArmMode mode() const { return mode_; }
  std::uint8_t faultCode() const { return fault_code_; }
  std::uint32_t lastCommandSequence() const { return last_command_sequence_; }
  wire::arm::ArmState state(std::uint64_t time_ns) const;

 private:
  void moveToward(const Eigen::Isometry3d& target, double linear_speed, double angular_speed, double dt);

  Eigen::Isometry3d pose_;
  Eigen::Isometry3d target_;
  double max_speed_ = 0.1;
  double max_angular_speed_ = 0.5;
  std::vector<wire::arm::Waypoint> trajectory_;
  double trajectory_time_ = 0.0;
  wire::arm::ArmMode mode_ = wire::arm::ArmMode::Idle;
  std::uint8_t fault_code_ = 0;
  std::uint32_t last_command_sequence_ = 0;
};

Eigen::Isometry3d toIsometry(const wire::arm::Pose& pose);
wire::arm::Pose toWirePose(const Eigen::Isometry3d& pose);

}  // namespace graspd::mocks
