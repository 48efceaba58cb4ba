// HandModel: what the offline planner needs to know of a multifingered hand — its fingers as
// kinematic chains (finger_kinematics.hpp), their joint limits, the abduction-ordering rule of
// seed eq. 5.4, and the sample points on the links and the palm that must stay out of the
// object (eq. 5.5, fingertips excluded).
//
// Frames and units: everything is in the hand frame {H} (the wrist), metres and radians. A link
// sample point is attached to the frame after DH row `row` of its finger; `clearance` is the
// link's half-thickness there: the point must keep at least that distance from the surface.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner_core/finger_kinematics.hpp"

namespace graspd::planner {

struct LinkSamplePoint {
  int row = 0;                      // DH row whose frame carries the point
  Vector3 local = Vector3::Zero();  // in that frame, m
  double clearance = 0.0;           // m, ≥ 0
};

struct PalmSamplePoint {
  Vector3 position = Vector3::Zero();  // {H}, m
  double clearance = 0.0;              // m, ≥ 0
};

struct HandModel {
  std::vector<std::string> finger_names;
  std::vector<FingerModel> fingers;
  std::vector<Eigen::VectorXd> lower, upper;              // per finger, per actuated joint, rad
  std::vector<std::vector<LinkSamplePoint>> link_points;  // per finger
  std::vector<PalmSamplePoint> palm_points;
  // Eq. 5.4: q_abd(order[j]) ≤ q_abd(order[j+1]); empty when the hand has no such rule.
  int abduction_joint = -1;
  std::vector<int> abduction_order;

  int fingerCount() const { return static_cast<int>(fingers.size()); }
  // Actuated joints of all fingers; finger f's first joint is jointOffset(f).
  int jointCount() const;
  int jointOffset(int finger) const;
  // Index of a finger by name, −1 if there is none.
  int fingerIndex(const std::string& name) const;
};

// Checks the model's consistency (sizes, limits ordered, rows in range, clearances ≥ 0, order
// indices valid and distinct) and throws InvalidInput naming the field otherwise.
void validateHandModel(const HandModel& hand);

}  // namespace graspd::planner
