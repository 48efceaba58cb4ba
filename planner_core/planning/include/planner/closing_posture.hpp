// Where the posture optimiser starts (seed §5.2 starts "from a random grasp configuration"):
// wrist poses that put the hand's grasp centre on the object, drawn deterministically from a
// seed, and the naive closing posture — every finger closes from its open limits until its
// fingertip first touches the surface, as a hand without a planner would grasp. The closing
// posture is also the baseline the robustness study compares the plans with.
//
// Frames and units: wrist poses are {H} in {O} (rotation, translation in m); joints rad.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::planner {

// The hand's grasp centre: the mean fingertip position at mid-range joints, {H}.
Vector3 graspCentre(const HandModel& hand);
// The approach axis: from the palm (mean of the finger bases) towards the grasp centre, unit, {H}.
Vector3 approachAxis(const HandModel& hand);
// Largest distance of a fingertip from the wrist over the joint ranges' corners, m.
double handReach(const HandModel& hand);

// `count` wrist poses: approach direction uniform on the sphere, roll uniform, from the seed;
// the grasp centre sits on the object's centre. (Starts aimed across the object's long axis,
// the wrap grasp of Fig. 7.5, were tried and reached D′ > 0 less often than uniform ones.)
std::vector<Eigen::Isometry3d> startWristPoses(const HandModel& hand, int count,
                                               std::uint64_t seed);

// v (HandPosture layout) for the wrist pose with each finger closed from its open posture
// (abduction mid-range, flexions at their lower limits) towards its upper limits until the
// fingertip first reaches the surface; a finger that never touches ends fully closed.
Eigen::VectorXd closingPosture(HandPosture& posture, const ObjectShape& shape,
                               const Eigen::Isometry3d& wrist);

}  // namespace graspd::planner
