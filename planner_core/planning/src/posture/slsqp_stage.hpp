// One SLSQP run of the posture optimisation (internal to planner, posture/): what it minimises,
// which constraints it keeps, and the NLopt callbacks that evaluate them on a PostureProblem.
//
//   QDistance       stage 1:  min d_Q(v)                 s.t. the RHC
//   Compatibility   stage 2:  min w₁ c₀/c + w₂ |d_Q₀|/D′  s.t. the RHC, d_Q ≤ −m_fc, terms ≥ m_D
//   MarginEpigraph  stage 2:  max t  s.t. t ≤ every margin term, the RHC, d_Q ≤ −m_fc
//                             (an extra variable t after v)
//
// Stage 2's objectives are scaled by SlsqpSettings::stage2_objective_scale. A run returns its
// best iterate that meets the run's constraints, not its last: D′ and the task margin jump
// where the hull's facets change, so SLSQP's last iterate is not always its best feasible one.
// The inequality callback is where an iterate's every constraint value is known, so it also
// offers the iterate to the best-iterate record.
#pragma once

#include <Eigen/Core>

#include "planner/posture_optimizer.hpp"

namespace graspd::planner {

enum class SlsqpObjective { QDistance, Compatibility, MarginEpigraph };

struct SlsqpStage {
  SlsqpObjective goal = SlsqpObjective::QDistance;
  bool force_closure = false;  // d_Q ≤ −m_fc applies
  bool margin_bound = false;   // every margin term ≥ m_D applies
  int max_evaluations = 0;
  double stop_score = 0.0;  // a feasible iterate scoring this ends the run (HUGE_VAL: never)
  const CancelToken* cancel = nullptr;  // looked at in every objective evaluation
};

// Runs `stage` from v; v becomes the run's best feasible iterate (or its last iterate when it
// saw none). Adds the objective evaluations to `evaluations`. Returns NLopt's status, or
// TargetReached when stop_score was reached.
SolverStatus runSlsqp(PostureProblem& problem, const PostureSolverSettings& settings,
                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const SlsqpStage& stage, Eigen::VectorXd& v, int& evaluations);

}  // namespace graspd::planner
