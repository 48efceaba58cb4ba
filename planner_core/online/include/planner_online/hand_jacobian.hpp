// The hand Jacobian J (seed §2.2, eqs. 2.7–2.11, 2.13–2.17).
//
//   Z_i = [ d_i1 … d_inq ; l_i1 … l_inq ]   (6 × n_q)
//     revolute joint j on contact i's chain:  d = ẑ_j × (p_i − ζ_j) = S(p_i − ζ_j)ᵀ ẑ_j,  l = ẑ_j
//     prismatic joint j:                      d = ẑ_j,  l = 0
//     joint j not on the chain:               d = l = 0
//   J̃_i = R̄_iᵀ Z_i,   J̃ = [J̃_1; …; J̃_nc]  (complete, 6n_c × n_q),   J = H J̃   (l × n_q)
//
// Frames and units: joint axes ẑ_j (unit) and origins ζ_j in {N} (m); J maps joint rates
// (rad/s, m/s) to contact-frame twist components (m/s, rad/s).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planner_online/contact.hpp"

namespace graspd::online {

enum class JointType { Revolute, Prismatic };

struct JointAxis {
  JointType type = JointType::Revolute;
  Vector3 axis = Vector3::UnitZ();   // ẑ_j, unit, {N}
  Vector3 origin = Vector3::Zero();  // ζ_j, {N}, m
};

// The joints of a hand and which of them move each contact (its finger's chain).
struct HandJoints {
  std::vector<JointAxis> joints;
  std::vector<std::vector<int>> chain_of_contact;  // contact i → indices into `joints`
};

// Z_i for contact i.
Eigen::MatrixXd contactTwistMap(const Contact& contact, const HandJoints& hand, int contact_index);
// J̃, 6n_c × n_q.
Eigen::MatrixXd completeHandJacobian(const std::vector<Contact>& contacts, const HandJoints& hand);
// J = H J̃, l × n_q.
Eigen::MatrixXd handJacobian(const std::vector<Contact>& contacts, const HandJoints& hand,
                             ContactModel model);

}  // namespace graspd::online
