// The two-stage posture optimisation of seed §5.2–5.3 / §7.1 (objectives and constraints in
// posture_problem.hpp), solved with NLopt's SLSQP — the like-for-like of the thesis's fmincon —
// from several deterministic starts:
//
//   for each start (closing_posture.hpp): stage 1 from the naive closing posture;
//   the stage-1 postures that satisfy the RHC and are force closed, best d_Q first, feed
//   stage 2 until one meets all its constraints.
//
// A plan is feasible when the final posture meets the RHC to `rhc_tolerance` (m, rad), is force
// closed (d_Q⁻ < 0) and keeps D′ > 0 (or, for a task, every deviated point keeps the task).
// Otherwise the result names the constraint family that failed and keeps the best posture
// reached for inspection. Units as in posture_problem.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "planner_core/posture_problem.hpp"

namespace graspd::planner {

struct PlannerSettings {
  PostureProblemSettings problem;
  int starts = 48;  // stage 1 costs ~10 ms a start; D′ > 0 is found from few of them
  std::uint64_t seed = 1;
  int stage1_evaluations = 400;
  int stage2_evaluations = 40;        // per phase of stage 2
  int stage2_attempts = 3;            // stage-1 results tried in stage 2
  int margin_search_steps = 150;      // budget of the margin search (see posture_optimizer.cpp)
  double rhc_tolerance = 1e-6;        // m (surface, clearance), rad (ordering)
  std::optional<double> wrist_reach;  // m; default: object bounding radius + hand reach
  bool run_stage2 = true;
};

struct StageResult {
  Eigen::VectorXd v;
  bool rhc_satisfied = false;
  bool force_closed = false;
  double q_distance = 0.0;
  double compatibility = 0.0;
  double d_prime = 0.0;  // D′, or the task margin
  ConstraintReport constraints;
  double seconds = 0.0;
  int evaluations = 0;
  std::string solver_status;
};

struct PlanResult {
  bool feasible = false;
  std::optional<ConstraintFamily> failed;  // set when not feasible
  std::string failure;                     // one line: what failed and by how much
  int start = -1;                          // index of the start the plan came from
  StageResult closing;                     // naive closing posture of that start
  StageResult stage1;                      // the stage-1 posture the plan came from
  StageResult stage1_best;  // what stage 1 alone would answer: the best d_Q over all starts
  std::optional<StageResult> stage2;
  const StageResult& final() const { return stage2 ? *stage2 : stage1; }
  std::vector<ConstraintFamily> active;  // active at the final posture
};

PlanResult planGrasp(const HandModel& hand, const ObjectShape& shape,
                     const PlannerSettings& settings);

}  // namespace graspd::planner
