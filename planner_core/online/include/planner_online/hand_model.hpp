// HandModel: what graspd needs to know of a multifingered hand — its fingers as kinematic chains
// (finger_kinematics.hpp) with their joint layout (joint_layout.hpp), their joint limits, the
// abduction-ordering rule of seed eq. 5.4, and the solid parts of the hand that must stay out of
// the object (eq. 5.5): each link a capsule, the palm one or more plates (the planner's
// solid_clearance.hpp measures them).
//
// Frames and units: everything is in the hand frame {H} (the wrist), metres and radians. A link
// capsule is the segment from–to fixed in the frame after DH row `row` of its finger, swollen
// by `radius` (the link's half-thickness); a palm plate is a convex planar polygon in {H}
// swollen by `half_thickness`. The fingertip pad is the one part of the hand allowed to touch:
// the capsule of the distal link stops short of it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner_online/finger_kinematics.hpp"
#include "planner_online/joint_layout.hpp"

namespace graspd::online {

struct LinkCapsule {
  int row = 0;                     // DH row whose frame carries the segment
  Vector3 from = Vector3::Zero();  // segment ends in that frame, m
  Vector3 to = Vector3::Zero();
  double radius = 0.0;  // m, ≥ 0
};

struct PalmPlate {
  std::vector<Vector3> corners;  // {H}, m: ≥ 3, coplanar, in order around a convex polygon
  double half_thickness = 0.0;   // m, ≥ 0
};

struct HandModel {
  std::vector<std::string> finger_names;
  std::vector<FingerModel> fingers;
  std::vector<Eigen::VectorXd> lower, upper;            // per finger, per actuated joint, rad
  std::vector<std::vector<LinkCapsule>> link_capsules;  // per finger
  std::vector<PalmPlate> palm_plates;
  // Eq. 5.4: q_abd(order[j]) ≤ q_abd(order[j+1]); empty when the hand has no such rule.
  int abduction_joint = -1;
  std::vector<int> abduction_order;

  int fingerCount() const { return static_cast<int>(fingers.size()); }
  // Actuated joints of all fingers; finger f's first joint is jointOffset(f).
  int jointCount() const;
  int jointOffset(int finger) const;
  // The same layout as a JointLayout (throws InvalidInput for more than 8 fingers or a finger
  // without a motor).
  JointLayout jointLayout() const;
  // Index of a finger by name, −1 if there is none.
  int fingerIndex(const std::string& name) const;
};

// Checks the model's consistency (sizes, limits ordered, rows in range, radii ≥ 0, plates
// planar and convex, order indices valid and distinct) and throws InvalidInput naming the
// field otherwise.
void validateHandModel(const HandModel& hand);

}  // namespace graspd::online
