// ArmSimulation: speed-limited wrist motion (see the header).
#include "mocks/arm_simulation.hpp"

#include <algorithm>

namespace graspd::mocks {

Eigen::Isometry3d toIsometry(const wire::arm::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]);
  t.linear() = Eigen::Quaterniond(pose.orientation[0], pose.orientation[1], pose.orientation[2], pose.orientation[3])
                   .normalized().toRotationMatrix();
  return t;
}

wire::arm::Pose toWirePose(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return {{pose.translation().x(), pose.translation().y(), pose.translation().z()}, {q.w(), q.x(), q.y(), q.z()}};
}

void ArmSimulation::apply(const wire::arm::Command& command) {
  if (mode_ == wire::arm::ArmMode::Fault) return;  // a faulted arm ignores motion commands
  last_command_sequence_ = command.sequence;
  switch (command.type) {
    case wire::arm::kTypePoseCommand:
      target_ = toIsometry(command.pose.pose);
      max_speed_ = command.pose.max_speed;
      max_angular_speed_ = command.pose.max_angular_speed;
      trajectory_.clear();
      mode_ = wire::arm::ArmMode::Moving;
      break;
    case wire::arm::kTypeTrajectory:
      trajectory_.assign(command.trajectory.waypoints.begin(), command.trajectory.waypoints.begin() + command.trajectory.count);
      trajectory_time_ = 0.0;
      mode_ = wire::arm::ArmMode::Moving;
      break;
    case wire::arm::kTypeStop: stopNow(); break;
    case wire::arm::kTypeHold:
      target_ = pose_;
      trajectory_.clear();
      mode_ = wire::arm::ArmMode::Holding;
      break;
    default: break;
  }
}

void ArmSimulation::moveToward(const Eigen::Isometry3d& target, double linear_speed, double angular_speed, double dt) {
  const Eigen::Vector3d delta = target.translation() - pose_.translation();
  const double step = linear_speed * dt;
  pose_.translation() += delta.norm() <= step ? delta : Eigen::Vector3d(delta.normalized() * step);
  // Unit quaternions on the same hemisphere, and the result renormalised: rounding must not
  // build up over the 10⁴ steps a second of a long turn.
  const Eigen::Quaterniond from = Eigen::Quaterniond(pose_.linear()).normalized();
  Eigen::Quaterniond to = Eigen::Quaterniond(target.linear()).normalized();
  if (from.dot(to) < 0.0) to.coeffs() = -to.coeffs();
  const double angle = from.angularDistance(to);
  const double turn = angular_speed * dt;
  pose_.linear() = (angle <= turn ? to : from.slerp(turn / angle, to)).normalized().toRotationMatrix();
}

void ArmSimulation::step(double dt) {
  if (mode_ != wire::arm::ArmMode::Moving) return;
  if (!trajectory_.empty()) {
    trajectory_time_ += dt;
    while (trajectory_.size() > 1 && trajectory_time_ >= trajectory_.front().time_from_start) trajectory_.erase(trajectory_.begin());
    const auto& next = trajectory_.front();
    const Eigen::Isometry3d target = toIsometry(next.pose);
    const double left = std::max(next.time_from_start - trajectory_time_, dt);
    const double distance = (target.translation() - pose_.translation()).norm();
    const double angle = Eigen::Quaterniond(pose_.linear()).angularDistance(Eigen::Quaterniond(target.linear()));
    moveToward(target, std::min(distance / left, max_speed_), std::min(angle / left, max_angular_speed_), dt);
    if (trajectory_.size() == 1 && trajectory_time_ >= next.time_from_start && (target.translation() - pose_.translation()).norm() < 1e-6) {
      trajectory_.clear();
      mode_ = wire::arm::ArmMode::Holding;
    }
    return;
  }
  moveToward(target_, max_speed_, max_angular_speed_, dt);
  if ((target_.translation() - pose_.translation()).norm() < 1e-9 &&
      Eigen::Quaterniond(pose_.linear()).angularDistance(Eigen::Quaterniond(target_.linear())) < 1e-9)
    mode_ = wire::arm::ArmMode::Holding;
}

wire::arm::ArmState ArmSimulation::state(std::uint64_t time_ns) const {
  wire::arm::ArmState s;
  s.arm_time_ns = time_ns;
  s.mode = mode_;
  s.fault_code = fault_code_;
  s.command_sequence = last_command_sequence_;
  s.pose = toWirePose(pose_);
  return s;
}

}  // namespace graspd::mocks
