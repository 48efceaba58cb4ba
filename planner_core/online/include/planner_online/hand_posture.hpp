// HandPosture: the posture decision vector of the offline planner (seed §5.2, §7.1.1) and the
// kinematics it drives — every fingertip, link sample point and palm point of the hand in the
// object frame, with their exact Jacobians with respect to the whole vector.
//
//   v = ( q_1 … q_nq ,  t_x t_y t_z ,  r_x r_y r_z )
//
// q: the actuated joints of all fingers (finger f from hand.jointOffset(f)), rad; t: the wrist
// (hand frame {H}) position in the object frame {O}, m; r: the rotation vector (axis · angle,
// rad) of {H} in {O}, R = exp([r]×). A point x_H of the hand sits at x_O = R x_H + t, and
//   ∂x_O/∂q = R ∂x_H/∂q,   ∂x_O/∂t = I,   ∂x_O/∂r = −R [x_H]× J_r(r),
// with J_r the right Jacobian of SO(3) (R(r + δ) ≈ R(r) exp([J_r δ]×)).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "planner_online/hand_model.hpp"

namespace graspd::online {

using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;  // 3 × |v|

// exp([r]×) and the right Jacobian of SO(3) at r.
Matrix3 rotationFromVector(const Vector3& r);
Matrix3 rightJacobianSO3(const Vector3& r);
// The rotation vector of R (angle in [0, π]).
Vector3 rotationVectorFrom(const Matrix3& rotation);

class HandPosture {
 public:
  explicit HandPosture(HandModel hand);

  const HandModel& hand() const { return hand_; }
  int jointCount() const { return joint_count_; }
  int variableCount() const { return joint_count_ + 6; }
  int wristIndex() const { return joint_count_; }  // first of t; r follows at +3

  // Evaluates the chains at v (size variableCount()); everything below reads this state.
  void update(const Eigen::VectorXd& v);
  const Eigen::VectorXd& variables() const { return v_; }
  const Matrix3& rotation() const { return rotation_; }
  const Vector3& translation() const { return translation_; }

  Vector3 tip(int finger) const;
  PointJacobian tipJacobian(int finger) const;
  // The finger's own 3 × n_a contact Jacobian, expressed in {O} (for force transmission).
  Eigen::Matrix3Xd fingerJacobianInObject(int finger) const;
  // A point fixed in the frame after DH row `row` of finger f (`local` in that frame), in {O}.
  Vector3 linkPoint(int finger, int row, const Vector3& local) const;
  PointJacobian linkPointJacobian(int finger, int row, const Vector3& local) const;
  // The same for the point of that link which is at `in_object` ({O}) now: a contact on a
  // rolling fingertip is no fixed point of its link, but the force acts on the one under it.
  PointJacobian linkPointJacobianAt(int finger, int row, const Vector3& in_object) const;
  // A point fixed in the hand frame {H} (the palm), in {O}; and back from {O} to {H}.
  Vector3 handPoint(const Vector3& in_hand) const;
  Vector3 toHand(const Vector3& in_object) const;
  PointJacobian handPointJacobian(const Vector3& in_hand) const;
  // Frame origins of finger f's chain in {O} (base first), for drawings.
  std::vector<Vector3> chainPoints(int finger) const;

 private:
  PointJacobian attachedJacobian(int finger, int row, const Vector3& in_hand) const;
  void addWristColumns(const Vector3& in_hand, PointJacobian& j) const;

  HandModel hand_;
  int joint_count_ = 0;
  std::vector<FingerKinematics> chains_;
  Eigen::VectorXd v_;
  Matrix3 rotation_ = Matrix3::Identity();
  Matrix3 right_jacobian_ = Matrix3::Identity();
  Vector3 translation_ = Vector3::Zero();
};

}  // namespace graspd::online
