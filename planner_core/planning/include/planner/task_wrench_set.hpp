// The task wrench set of seed §7.1.1–7.1.2 in the planner's wrench space: the wrenches the hand
// must apply to balance every external disturbance of the task (its states and the centre-of-
// mass uncertainty, external_wrench_set.hpp), expressed in primitive-wrench units so that
// "co(W) ⊇ TWS" means "a grasp force of Σ f_n = F_G holds every disturbance" (seed: F_t ≤ F_G).
//
//   t = −(f_ext ; τ_ext / ρ) / F_G        (N, N·m about the centre of mass in; dimensionless out)
//
// Q for the task-specific Q-distance is co(TWS ∪ p·r·S₆), S₆ the regular simplex of
// q_set.hpp and r the largest ‖t‖: the disturbances of a real task seldom span all six
// directions (the seed's rotated cylinder has none along z), and without the small simplex the
// origin would not be interior to Q, so ‖·‖_Q would not be a norm. p (default 0.1) is stated in
// every plan.
#pragma once

#include "planner/online_types.hpp"
#include "planner/q_set.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

struct TaskWrenchSet {
  Matrix6X wrenches;                // TWS, primitive-wrench units
  QSet q = QSet::regularSimplex();  // the task's Q
  double grasp_force = 0.0;
  double padding = 0.0;
};

// `external` (6 × L, N and N·m about the centre of mass): the disturbances acting on the
// object. Throws InvalidInput naming "task.grasp_force", "task.q_padding" or "task" (no
// disturbances, or all zero).
TaskWrenchSet taskWrenchSet(const Matrix6X& external, double torque_scale, double grasp_force,
                            double padding = 0.1);

}  // namespace graspd::planner
