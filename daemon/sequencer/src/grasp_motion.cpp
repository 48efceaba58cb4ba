// The arm and finger targets of a grasp; see grasp_motion.hpp.
#include "sequencer/grasp_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspd::sequencer {

drivers::WristPose toWristPose(const Eigen::Isometry3d& pose) {
  drivers::WristPose w;
  const Eigen::Quaterniond q(pose.linear());
  w.position = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  w.orientation = {q.w(), q.x(), q.y(), q.z()};
  return w;
}

Eigen::Isometry3d fromWristPose(const drivers::WristPose& w) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(w.orientation[0], w.orientation[1], w.orientation[2], w.orientation[3])
                      .normalized()
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(w.position[0], w.position[1], w.position[2]);
  return pose;
}

Eigen::Isometry3d liftedPose(const Eigen::Isometry3d& wrist, double lift_height) {
  Eigen::Isometry3d out = wrist;
  out.translation().z() += lift_height;
  return out;
}

Eigen::Matrix3d taskRotation(const Eigen::Matrix3d& object_in_world, const Eigen::Vector3d& gravity_first,
                             const Eigen::Vector3d& gravity_state) {
  const Eigen::Matrix3d r_k =
      Eigen::Quaterniond::FromTwoVectors(gravity_state, gravity_first).toRotationMatrix();
  return object_in_world * r_k * object_in_world.transpose();
}

Eigen::Isometry3d rotatedAbout(const Eigen::Isometry3d& wrist, const Eigen::Vector3d& centre,
                               const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation * wrist.linear();
  out.translation() = centre + rotation * (wrist.translation() - centre);
  return out;
}

Eigen::Vector3d gravityArcApex(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to,
                               const Eigen::Vector3d& gravity_world) {
  const Eigen::AngleAxisd turn(to * from.transpose());  // in {W}: to = turn · from
  const Eigen::Vector3d g = from.transpose() * gravity_world;
  if (turn.angle() < 1e-9) return g;
  // In {H}, gravity turns by −t·Δ about the world axis seen in {H}.
  const Eigen::Vector3d axis = from.transpose() * turn.axis();
  const Eigen::Vector3d centre = axis.dot(g) * axis;
  const Eigen::Vector3d middle = Eigen::AngleAxisd(-0.5 * turn.angle(), axis) * g;
  return centre + (middle - centre) / std::cos(0.5 * turn.angle());
}

std::vector<drivers::TrajectoryPoint> turnTrajectory(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                                     const Eigen::Vector3d& centre, double max_step,
                                                     double angular_speed, double speed) {
  const Eigen::AngleAxisd turn(to.linear() * from.linear().transpose());
  const int steps = std::clamp(static_cast<int>(std::ceil(turn.angle() / max_step - 1e-9)), 1, drivers::kMaxTrajectoryPoints);
  std::vector<drivers::TrajectoryPoint> points;
  Eigen::Isometry3d previous = from;
  double time = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Isometry3d pose =
        k == steps ? to : rotatedAbout(from, centre, Eigen::AngleAxisd(turn.angle() * k / steps, turn.axis()).toRotationMatrix());
    const PoseError step = poseError(previous, pose);
    time += std::max(step.angle / angular_speed, step.position / speed);
    points.push_back(drivers::TrajectoryPoint{time, toWristPose(pose)});
    previous = pose;
  }
  return points;
}

Eigen::VectorXd closingTarget(const online::HandModel& hand, const Eigen::VectorXd& open,
                              const Eigen::VectorXd& planned, double overshoot, double min_finger_overshoot) {
  // Overshoot in proportion to each joint's travel, so that a synchronised close reaches every
  // planned angle at the same moment; a finger's own margin scales its own travel alike.
  constexpr double kMaxTravelMultiple = 3.0;
  const double farthest = (planned - open).cwiseAbs().maxCoeff();
  Eigen::VectorXd target = planned;
  if (farthest <= 0.0) return target;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const int first = hand.jointOffset(f), n = hand.fingers[f].actuated_count;
    const double finger_travel = (planned.segment(first, n) - open.segment(first, n)).cwiseAbs().maxCoeff();
    if (finger_travel <= 0.0) continue;
    const double margin = std::max(overshoot * finger_travel / farthest,
                                   std::min(min_finger_overshoot, kMaxTravelMultiple * finger_travel));
    for (int k = 0; k < n; ++k) {
      const int j = first + k;
      const double travel = planned[j] - open[j];
      target[j] = std::clamp(planned[j] + margin * travel / finger_travel, hand.lower[f][k], hand.upper[f][k]);
    }
  }
  return target;
}

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
  return {(a.translation() - b.translation()).norm(), std::abs(turn.angle())};
}

double depthBelowCentre(const planner::ObjectShape& shape, const Eigen::Matrix3d& object_in_world) {
  constexpr int kAround = 64, kAlong = 32;
  double depth = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kAround; ++i)
    for (int k = 0; k <= kAlong; ++k) {
      const Eigen::Vector3d p = shape.surfacePoint((i + 0.5) / kAround, static_cast<double>(k) / kAlong);
      depth = std::max(depth, -(object_in_world * p).z());
    }
  return depth;
}

}  // namespace graspd::sequencer
