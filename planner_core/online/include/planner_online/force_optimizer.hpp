// ForceOptimizer: robust internal forces for a grasp (seed §6.2 / §7.2.2).
//
//   f_l = −G⁺ w_l + E λ              for every external wrench w_l of the set, ONE λ;
//   G   = [G_1 … G_nc],  G_i = [I; S(p_i − c)]   (torque (p_i − c) × f_i; the seed's S(cm − p_i)
//                                                   has the opposite sign)
//   μ′  = tan(atan μ − θ_max),  θ_max = 2 asin(δp_max / 2r)   (μ′ = 0, friction_too_low, once
//         θ_max ≥ atan μ; θ_max = π once δp_max ≥ 2r)
//   m_il = ‖δf_c,i,max‖ = κ_i Σ_k f_n,kl,  κ_i = ‖(G⁺)_{i, torque}‖₂ δp_max √(1+μ²)   (7.15)
//   |δτ_ik,max| = √(1+μ²) δp_max f_n,il + ‖J_i,k‖ m_il                              (7.17)
//   minimise Σ_i f_n,i  subject to, for every l, i, j, k:
//     friction face j with μ′ on f_il − n_i m_il  ≥ 0       (normal force raised by the margin)
//     |J_i,kᵀ f_il| ≤ τ_max,ik − |δτ_ik,max|               (torque limit cut by the margin)
//
// Why this is small: every constraint is linear in f_l, and its coefficient on λ does not depend
// on l (f_l depends on l only through the constant −G⁺w_l). So "for every l" is exactly "for the
// worst l", row by row: the robust LP has the size of a single-wrench LP (n_c(n_g + 2 n_i) rows,
// dim N(G) free variables) with right-hand sides max_l. It is solved in its dual standard form by
// DenseSimplex, warm-started from the previous call's basis; infeasibility comes with the dual
// ray, a Farkas certificate naming the conflicting constraints and their worst wrenches.
//
// Runs in the worker thread, not the control loop: it allocates when problem sizes change.
#pragma once

#include <memory>

#include "planner_online/dense_simplex.hpp"
#include "planner_online/robust_force_problem.hpp"

namespace graspd::online {

// θ_max = 2 asin(δp_max / 2r), rad: how far the normal can turn between the nominal and the
// real contact (π once δp_max ≥ 2r: the contact may lie anywhere on the curve).
double normalTiltBound(double contact_uncertainty, double curvature_radius);
// μ′ of the seed (frictionUnderNormalTilt at θ_max): 0 when the uncertainty eats the whole
// friction cone.
double reducedFriction(double mu, double contact_uncertainty, double curvature_radius);

// The reduced robust LP in inequality form, min cᵀλ s.t. A λ ≥ b (λ free), exactly as
// ForceOptimizer solves it; exposed so that benchmarks and tests can hand the identical LP to
// another solver. Empty (no rows) unless the wrench set can be balanced and μ′ > 0.
struct RobustForceLp {
  Eigen::MatrixXd a;
  Eigen::VectorXd b, c;
  std::vector<ForceConstraint> rows;  // what each row is, with its worst wrench
};
RobustForceLp formulateRobustForceLp(const RobustForceProblem& problem);

// The forces that balance wrench l of a feasible result, with their joint torques τ_ik = J_ikᵀ f_i
// (N·m) and margins (7.15, 7.17). Computed on demand from result.contact_forces, so that solve()
// writes one matrix for the whole set instead of L structures of vectors (that write-out took
// half the solve). 0 ≤ l < result.contact_forces.cols().
WrenchForces wrenchForces(const RobustForceProblem& problem, const RobustForceResult& result,
                          int l);

class ForceOptimizer {
 public:
  ForceOptimizer();
  // Validates (throws InvalidInput) and solves. Warm-starts when the LP has the previous size.
  RobustForceResult solve(const RobustForceProblem& problem);

 private:
  std::unique_ptr<DenseSimplex> lp_;
  Eigen::VectorXi previous_basis_;
};

}  // namespace graspd::online
