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
// Units: rad, N, N·m, N·m/rad; forces and gravity in the hand frame {H}. Joint vectors (q, θ,
// torques) follow the hand's JointLayout: finger after finger, n_a joints each.
// Real-time safe: everything is allocated in the constructor (which validates and throws
// InvalidInput naming the field); compute() is noexcept, does not allocate, and runs in time
// proportional to the (fixed) number of joints.
#pragma once

#include <span>
#include <vector>

#include "planner_online/cycle_status.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "planner_online/joint_layout.hpp"

namespace graspd::online {

class FlexibleJointLaw {
 public:
  // One kinematics and one stiffness vector (n_a entries, finite and > 0) per finger.
  FlexibleJointLaw(std::vector<FingerKinematics> fingers, std::vector<Eigen::VectorXd> stiffness);

  const JointLayout& layout() const noexcept { return layout_; }
  int fingerCount() const noexcept { return layout_.fingerCount(); }
  int jointCount() const noexcept { return layout_.jointCount(); }  // Σ n_a

  // q: jointCount() link positions; forces: fingerCount() desired forces on the object, {H};
  // gravity in {H}. Writes jointCount() motor positions to theta and, unless `torques` is
  // empty, the joint torques K(θ − q) to torques (jointCount() entries). WrongSize or
  // NonFiniteInput write nothing.
  [[nodiscard]] CycleStatus compute(std::span<const double> q, std::span<const Vector3> forces,
                                    const Vector3& gravity, std::span<double> theta,
                                    std::span<double> torques = {}) noexcept;

 private:
  std::vector<FingerKinematics> fingers_;
  std::vector<Eigen::VectorXd> stiffness_;
  JointLayout layout_;
  Eigen::Matrix3Xd jacobian_;  // 3 × max n_a scratch
  Eigen::VectorXd gravity_torque_;
};

}  // namespace graspd::online
