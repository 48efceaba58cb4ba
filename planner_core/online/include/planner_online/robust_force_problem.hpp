// The online robust grasp-force problem (seed §6.2, §7.2.2): its input and its answer.
//
// Frames and units: everything in the global frame {N}, SI. Contact forces are the forces the
// fingers apply TO the object (N); external wrenches act on the object (N, N·m) about the
// centre of mass c; joint torques are τ_i = J_iᵀ f_i (N·m) with J_i the 3 × n_i Jacobian of the
// contact point of finger i (m/s per rad/s).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "planner_online/wrench_types.hpp"

namespace graspd::online {

struct FingerContact {
  Vector3 position = Vector3::Zero();  // {N}, m
  Vector3 normal = Vector3::UnitZ();   // {N}, unit, into the object
  Eigen::Matrix3Xd jacobian;           // 3 × n_i
  Eigen::VectorXd torque_limits;       // n_i, N·m, > 0: |τ_ik| ≤ limit
};

struct RobustForceProblem {
  std::vector<FingerContact> contacts;
  Vector3 center_of_mass = Vector3::Zero();  // {N}, m
  Matrix6X wrenches;      // 6 × L external wrenches about the CoM: one λ must serve all
  double friction = 0.3;  // μ
  int cone_edges = 8;
  double contact_uncertainty = 0.0;  // δp_max, m
  double curvature_radius =
      0.0;  // r, m: local radius of the object at the contacts (> 0 when δp_max > 0)
};

// Throws InvalidInput naming the field (contacts[i].jacobian, wrenches, friction, …).
void validateRobustForceProblem(const RobustForceProblem& problem);

// G = [G_1 … G_nc], G_i = [I; S(p_i − c)]: global-frame contact forces (3 per contact) → the
// wrench on the object about the centre of mass (seed eq. 7.11 with the torque sign of
// docs/conventions.md).
Eigen::MatrixXd forceGraspMatrix(const RobustForceProblem& problem);

// One constraint of the LP: which contact, which kind, which face or joint, and the wrench of
// the set that is worst for it (the one that binds it).
struct ForceConstraint {
  enum class Kind { Friction, TorqueUpper, TorqueLower };
  Kind kind = Kind::Friction;
  int contact = 0;
  int index = 0;   // friction face j, or joint k
  int wrench = 0;  // index into RobustForceProblem::wrenches
};
std::string describe(const ForceConstraint& c);
std::string_view toString(ForceConstraint::Kind kind) noexcept;  // friction, torque_upper, …

struct WrenchForces {
  Matrix3X forces;                              // 3 × n_c, force on the object per contact
  std::vector<Eigen::VectorXd> torques;         // per contact, n_i joint torques
  Eigen::VectorXd force_margins;                // ‖δf_c,i,max‖ per contact (7.15), N
  std::vector<Eigen::VectorXd> torque_margins;  // |δτ_ik,max| per contact and joint (7.17), N·m
  double sum_normal_force = 0.0;                // Σ_i f_n,i, N
};

struct RobustForceResult {
  enum class Status { Feasible, Infeasible, FrictionTooLow, CannotBalance, SolverFailure };
  Status status = Status::SolverFailure;
  bool feasible() const { return status == Status::Feasible; }
  double theta_max = 0.0;            // 2 asin(δp / 2r), rad
  double reduced_friction = 0.0;     // μ′ = tan(atan μ − θ_max)
  Eigen::VectorXd internal_force;    // λ, coordinates in the basis E of N(G)
  Matrix3X internal_contact_forces;  // E λ per contact, N: the squeeze, balanced by itself
  double sum_normal_force = 0.0;     // largest Σ f_n over the wrench set, N
  // 3n_c × L: column l stacks the forces on the object (N, {N}) of contact 0, 1, … that balance
  // wrench l, f_l = −G⁺ w_l + E λ. wrenchForces() (force_optimizer.hpp) expands one column with
  // its joint torques and margins.
  Eigen::MatrixXd contact_forces;
  Eigen::VectorXd force_margin_coefficients;  // κ_i per contact (7.15): ‖δf_c,i,max‖ = κ_i Σ f_n
  std::vector<ForceConstraint> active;       // constraints tight at the optimum
  std::vector<ForceConstraint> conflicting;  // when infeasible: a set that cannot hold together
  std::string reason;                        // when not feasible: why, in words
  int lp_iterations = 0;
};
std::string_view toString(RobustForceResult::Status status) noexcept;  // feasible, …

}  // namespace graspd::online
