// FlexibleJointLaw: desired fingertip forces → motor positions for a hand of flexible-joint
// fingers (seed §6.3, §7.3.3).
//
// Static balance of a link driven through a joint spring of stiffness K (motor position θ, link
// position q): the spring torque K(θ − q) holds the link against gravity and against the object
// pushing back on the fingertip. With g(q) = ∂V/∂q (the torque needed against gravity) and f the
// force the fingertip applies TO the object,
//     K (θ − q) = g(q) + J_iᵀ f      ⇒      θ = q + K⁻¹ (g(q) + J_iᵀ f).
// The seed writes θ = K⁻¹(g(q) − J_iᵀ f_ext) + q with f_ext the force ON the finger (= −f); this
// is the same law. J_i is in actuated coordinates, so the 1:1 distal coupling is included.
//
// Units: rad, N, N·m, N·m/rad; forces and gravity in the hand frame {H}.
// Real-time safe: everything is allocated in the constructor; compute() does not allocate, does
// not throw, and runs in time proportional to the (fixed) number of joints.
#pragma once

#include <vector>

#include "planner_core/finger_kinematics.hpp"

namespace graspd::planner {

class FlexibleJointLaw {
 public:
  enum class Status { Ok, NonFiniteInput };

  // One kinematics and one stiffness vector (n_a entries, > 0) per finger. Throws InvalidInput.
  FlexibleJointLaw(std::vector<FingerKinematics> fingers, std::vector<Eigen::VectorXd> stiffness);

  int fingerCount() const { return static_cast<int>(fingers_.size()); }
  int jointCount() const { return joints_; }  // Σ n_a

  // q: jointCount() link positions, finger after finger; forces: fingerCount() desired forces on
  // the object; gravity in {H}. Writes jointCount() motor positions to theta and, when given,
  // the joint torques K(θ − q) to torques.
  Status compute(const double* q, const Vector3* forces, const Vector3& gravity, double* theta,
                 double* torques = nullptr) noexcept;

 private:
  std::vector<FingerKinematics> fingers_;
  std::vector<Eigen::VectorXd> stiffness_;
  int joints_ = 0;
  Eigen::Matrix3Xd jacobian_;  // 3 × max n_a scratch
  Eigen::VectorXd gravity_torque_;
};

}  // namespace graspd::planner
