// Grasp quality measures of seed §3.3 and §5.3 (the wrench-hull measures ε and volume live in
// wrench_hull.hpp, the Q-distance in q_distance.hpp).
//
// Frames and units: {N}, SI. Wrenches given here are in N and N·m about the reference point c.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner_online/contact.hpp"

namespace graspd::planner {

// σ_min of G (pass a torque-scaled G so its rows are commensurate): distance to a singular grasp.
double smallestSingularValue(const Eigen::MatrixXd& g);

// Manipulability ellipsoid of the hand–object Jacobian H = (Gᵀ)⁺ J, which maps joint rates to
// object twists. `measure` = √det(HHᵀ) = σ_1⋯σ_r over its r non-zero singular values;
// `volume` = V_r · measure, V_r the volume of the unit r-ball (the seed's constant k).
struct ManipulabilityEllipsoid {
  int rank = 0;
  double measure = 0.0;
  double volume = 0.0;
};
ManipulabilityEllipsoid manipulabilityEllipsoid(const Eigen::MatrixXd& g, const Eigen::MatrixXd& j);

// ‖CM − C‖ (m), C the centroid (mean) of the contact points.
double centroidToCenterOfMass(const std::vector<Contact>& contacts, const Vector3& center_of_mass);

// The least Σ f_n (N) of contact forces inside the linearised cones that balance the
// external wrench `external` (N, N·m, about the centre of `w`) acting on the object:
//   min Σ_j a_j f_n,j  s.t.  Σ_j a_j w_j = −(f_ext; τ_ext/ρ),  a ≥ 0.
// nullopt when no such forces exist (the grasp cannot resist that wrench).
std::optional<double> minimumNormalForceSum(const PrimitiveWrenches& w, const Vector6& external);

// Force-transmission ratio r_k = [u_kᵀ (J Jᵀ) u_k]^(−1/2) of a finger whose contact point has
// the 3 × n_i Jacobian J, along the unit direction u_k (seed §5.3).
double forceTransmissionRatio(const Eigen::MatrixXd& finger_jacobian, const Vector3& direction);

// Compatibility index c = Σ_i w_i Σ_k r_ik², with u_ik the unit directions (typically the
// friction-cone edges) of finger i. `weights` empty means all 1.
struct CompatibilityIndex {
  double total = 0.0;              // c
  std::vector<double> per_finger;  // c_i (unweighted)
};
CompatibilityIndex compatibilityIndex(const std::vector<Eigen::MatrixXd>& finger_jacobians,
                                      const std::vector<Matrix3X>& directions,
                                      const std::vector<double>& weights = {});

}  // namespace graspd::planner
