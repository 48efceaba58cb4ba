// Independent check of a robust-force answer on the EXACT circular cone: per wrench, the
// equilibrium residual ‖Σ G_i f_i + w‖, the cone ‖f_t‖ ≤ μ′ (f_n − ‖δf_max‖), and the torque
// limits |τ_ik| + |δτ_ik,max| ≤ τ_max,ik, with μ′ recomputed from the problem and the margins
// from the forces (nothing read from the result but its forces) through an independent
// pseudo-inverse; and that every per-wrench force set comes from one internal force — the
// property that defines the robust LP: f_l + G⁺w_l = E λ is the same for every l. An answer
// without forces for every wrench fails (infinite equilibrium residual). Cheap enough
// for graspd to run on every answer before it is applied. Units: N, N·m.
#pragma once

#include "planner_online/robust_force_problem.hpp"

namespace graspd::online {

struct ForceVerification {
  double worst_equilibrium_residual = 0.0;   // N (torque rows included as N·m)
  double worst_cone_violation = 0.0;         // N: max(0, ‖f_t‖ − μ′(f_n − margin))
  double worst_torque_violation = 0.0;       // N·m: max(0, |τ| + margin − limit)
  double worst_internal_force_spread = 0.0;  // N: max_l ‖(f_l + G⁺w_l) − (f_0 + G⁺w_0)‖
  double reduced_friction = 0.0;             // μ′ as recomputed from the problem
  bool passed(double tolerance = 1e-7) const {
    return worst_equilibrium_residual <= tolerance && worst_cone_violation <= tolerance &&
           worst_torque_violation <= tolerance && worst_internal_force_spread <= tolerance;
  }
};

ForceVerification verifyForces(const RobustForceProblem& problem, const RobustForceResult& result);

// κ_i of eq. 7.15 per contact (‖δf_c,i,max‖ = κ_i Σ_k f_n,k), from a singular value
// decomposition of G and of each 3 × 3 block (the optimiser uses a complete orthogonal
// decomposition of Gᵀ and the blocks' eigenvalues), so a wrong margin in either shows up.
Eigen::VectorXd marginCoefficients(const RobustForceProblem& problem);

}  // namespace graspd::online
