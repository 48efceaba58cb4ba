// Two checks every stage of the posture optimisation applies to an iterate (internal to
// planner, posture/):
//
//   polishOntoSurface  SLSQP's iterates meet the surface equalities only to its tolerance; a
//                      few minimum-norm Gauss–Newton steps  x ← x − Jᵀ(JJᵀ)⁻¹ r  put the
//                      fingertips on the surface to round-off (settings: SurfacePolish).
//   meetsConstraints   the RHC (fingertips on the surface, abduction order, no penetration)
//                      and, when asked, force closure d_Q ≤ −m_fc, each within the slack.
//
// Units as in posture_problem.hpp.
#pragma once

#include <Eigen/Core>

#include "planner/posture_problem.hpp"
#include "planner/posture_solver_settings.hpp"

namespace graspd::planner {

// Variables on a bound take no part (the clamp would undo their share). A step longer than
// settings.max_step is not a polish: x is left where it was for the report to judge.
void polishOntoSurface(PostureProblem& problem, Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper, const SurfacePolish& settings);

bool meetsConstraints(PostureProblem& problem, const Eigen::VectorXd& x, bool force_closure,
                      double slack);

}  // namespace graspd::planner
