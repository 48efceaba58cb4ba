// The arm and finger targets of a grasp, worked out from the plan (seed §6.1 steps 1–7):
//   lift        the grasp pose raised `lift_height` along world z;
//   task state  the lifted pose turned about the object's centre by the rotation R_k that takes
//               the object from the first state to state k: R_k maps gravity of state k in {O}
//               onto gravity of the first state (the smallest such rotation), so in state k the
//               object sees exactly the task's gravity g_k;
//   closing     each joint's planned angle carried on in the closing direction (open → planned)
//               by `overshoot` times its travel over the largest travel, and each finger by at
//               least min_finger_overshoot along its own travel (at most 3 times that travel),
//               clamped to the joint limits. Closed synchronised at the planned posture
//               (LoopCommand::arrive_together), every joint passes its planned angle at the same
//               moment and goes on at its rate; a finger that meets nothing arrives at the
//               target, which is how a missed contact is told.
// Frames: poses in the world {W} (the arm's base), the object's frame {O}; m, rad.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "drivers/arm_driver.hpp"
#include "planner/object_shape.hpp"
#include "planner_online/hand_model.hpp"

namespace graspd::sequencer {

drivers::WristPose toWristPose(const Eigen::Isometry3d& pose);
Eigen::Isometry3d fromWristPose(const drivers::WristPose& pose);

Eigen::Isometry3d liftedPose(const Eigen::Isometry3d& wrist, double lift_height);

// World rotation about the object centre for task state k: R_WO · R_k · R_WOᵀ.
Eigen::Matrix3d taskRotation(const Eigen::Matrix3d& object_in_world, const Eigen::Vector3d& gravity_first,
                             const Eigen::Vector3d& gravity_state);
Eigen::Isometry3d rotatedAbout(const Eigen::Isometry3d& wrist, const Eigen::Vector3d& centre,
                               const Eigen::Matrix3d& rotation);

// The gravity the hand sees on the way between two wrist orientations. The arm turns by the
// rotation taking `from` to `to` about its fixed axis, so gravity in {H} sweeps an arc of a
// circle (a great circle when the axis is level). Every point of an arc of angle Δ < π lies in
// the triangle of its two ends and the apex c + (m − c)/cos(Δ/2) (c the circle's centre, m the
// arc's midpoint): forces that hold the weight at both ends and at the apex hold it all the way,
// as the force problem is linear in the wrench. Returns the apex, {H} of `from`, m/s².
Eigen::Vector3d gravityArcApex(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to,
                               const Eigen::Vector3d& gravity_world);

// The wrist's way from `from` to `to` when the rotation between them turns a held object about
// its centre `centre` ({W}): poses on the arc, at most `max_step` rad apart (and at most
// drivers::kMaxTrajectoryPoints of them), timed so that neither `angular_speed` (rad/s) nor
// `speed` (m/s) is exceeded. The last point is `to`. Moving to a single pose instead would take
// the object along the chord: r(1 − cos Δ/2) off its centre, 56 mm for a 90° turn at r = 0.19 m.
std::vector<drivers::TrajectoryPoint> turnTrajectory(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                                     const Eigen::Vector3d& centre, double max_step,
                                                     double angular_speed, double speed);

// How far the object's lowest surface point lies below its centre when {O} has the world
// orientation `object_in_world` (m, ≥ 0 for a centre inside the object): the largest −z of R·p
// over a 64 × 32 grid of the surface map (the seed's cylinder on its side: within 3e-5 m of its
// radius; tilted, within 1 mm, the rim falling between samples). Setting an object down turned
// puts its lowest point, not its centre, where it rested.
double depthBelowCentre(const planner::ObjectShape& shape, const Eigen::Matrix3d& object_in_world);

// The closing target (above). A finger pre-shaped close to its contact (the DLR/HIT II's index at
// its flexion limit: 2.9° of travel beside 30°) got 1.2° of a 12° overshoot, under 2 mm at its
// tip, and missed an object 2 mm off; its own margin lets it reach on. Capped at 3 times its
// travel: at its synchronised rate that is 3 times the closing time, inside timeouts_s.closing.
Eigen::VectorXd closingTarget(const online::HandModel& hand, const Eigen::VectorXd& open,
                              const Eigen::VectorXd& planned, double overshoot, double min_finger_overshoot = 0.0);

// Distance between two poses: position (m) and angle (rad).
struct PoseError {
  double position = 0.0;
  double angle = 0.0;
};
PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace graspd::sequencer
