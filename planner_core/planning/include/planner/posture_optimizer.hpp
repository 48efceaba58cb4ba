// The two-stage posture optimisation of seed §5.2–5.3 / §7.1 (objectives and constraints in
// posture_problem.hpp, the stages in src/posture/stage_runner.hpp, the search in
// src/posture/plan_search.hpp, its numerical constants in posture_solver_settings.hpp), solved
// with NLopt's SLSQP — the
// like-for-like of the thesis's fmincon — from many deterministic starts, and searched until a
// plan is found or the search is spent:
//
//   a round:  `starts` wrist poses (closing_posture.hpp); stage 1 from each closing posture;
//             the stage-1 postures that meet the RHC and are force closed, largest D′ first,
//             go to stage 2, at most `stage2_attempts` of them, until one meets everything;
//   rounds:   when no candidate of a round succeeds, a new round draws fresh starts (another
//             stream of the same rng_seed), up to `rounds` rounds within `time_budget`.
//
// A plan is feasible when the final posture meets the RHC to `rhc_tolerance` (m, rad), is force
// closed (d_Q⁻ < 0) and robust: D′ > 0 (or, for a task, every deviated point keeps the task),
// and, when PostureProblemSettings::held_forces asks, holds the task within the torque limits —
// also when stage 2 is switched off, in which case the most robust force-closed stage-1 posture
// is the answer and `robust` says whether it is. A failed plan returns the best posture it
// really reached (stage 2's best attempt, else stage 1's best) and names the constraint family
// that fails there.
//
// Threads: starts and stage-2 attempts run on a JobPool of `threads` workers (0: one per core),
// the finite differences of D′ too when one attempt runs alone. Results are reduced in start
// order, so the plan is bit for bit the same whatever the thread count. Only `time_budget` can
// make two runs differ: it is checked between batches, and a search it cuts short says so.
// Units as in posture_problem.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "planner/cancel_token.hpp"
#include "planner/online_types.hpp"
#include "planner/posture_problem.hpp"
#include "planner/posture_solver_settings.hpp"

namespace graspd::planner {

// What stage 2 maximises once the deviated contacts are kept: the seed's force-transmission
// compatibility index c (§5.3, §7.1.2), or the smallest margin term itself (D′ or the task
// margin: the posture that keeps its quality best under contact deviation).
enum class Stage2Objective { Compatibility, Margin };
std::string_view toString(Stage2Objective objective);

// How a stage ended: NLopt's result for an SLSQP run, or the margin search's outcome.
enum class SolverStatus {
  NotRun,   // the closing posture: evaluated, not optimised
  Success,  // NLopt's generic success
  StopValueReached,
  FtolReached,            // relative objective change below f_tolerance_rel
  XtolReached,            // relative step below x_tolerance_rel
  MaxEvaluationsReached,  // the stage's evaluation budget is spent
  MaxTimeReached,
  RoundoffLimited,
  ForcedStop,
  OutOfMemory,
  InvalidArguments,
  Failure,                // any other NLopt failure
  TargetReached,          // stage 2's first phase reached its margin target
  MarginSearchExhausted,  // the margin search spent its steps short of the target
};
std::string_view toString(SolverStatus status);  // "ftol_reached", "target_reached", …

struct PlannerSettings {
  PostureProblemSettings problem;
  // 16 starts a round: stage 1 costs 10–50 ms a start; more rounds of fewer starts find a
  // plan as often as one large round, and stop sooner when the first round succeeds.
  int starts = 16;
  std::uint64_t rng_seed = 1;     // random-number seed: the same seed, the same result
  int stage1_evaluations = 200;   // stage 1 converges in 40–80; the cap stops wandering starts
  int stage2_evaluations = 40;    // per phase of stage 2
  int stage2_attempts = 8;        // stage-1 results tried in stage 2, per round
  int rounds = 16;                // rounds of fresh starts before the plan is infeasible
  double time_budget = 60.0;      // s: no round or stage-2 batch starts after this
  int margin_search_steps = 150;  // trials of the margin search (src/posture/margin_search.hpp)
  double rhc_tolerance = 1e-6;    // m (surface, clearance), rad (ordering)
  std::optional<double> wrist_reach;  // m; default: object bounding radius + hand reach
  bool run_stage2 = true;
  Stage2Objective objective = Stage2Objective::Compatibility;
  int threads = 0;               // workers of the job pool; 0: one per core
  PostureSolverSettings solver;  // tolerances and constants no request sets
  CancelToken cancel;            // set: the search stops within one evaluation (cancel_token.hpp)
};

struct StageResult {
  Eigen::VectorXd posture;  // v of posture_problem.hpp: joints (rad), wrist t (m), r (rad)
  // The hand constraints of the seed's RHC — fingertips on the surface, abduction order, no
  // penetration, joint limits — all hold to rhc_tolerance.
  bool meets_hand_constraints = false;
  bool force_closed = false;
  double q_distance = 0.0;
  double compatibility = 0.0;
  double d_prime = 0.0;  // D′, or the task margin
  ConstraintReport constraints;
  double seconds = 0.0;
  int evaluations = 0;
  SolverStatus solver_status = SolverStatus::NotRun;
  // Whether the task is held within the torque limits (PostureProblemSettings::held_forces):
  // set on the postures that met everything else, when the request asks for it.
  std::optional<HeldForcesVerdict> held;
};

struct PlanResult {
  bool feasible = false;  // RHC, force closure, robustness (D′ > 0 or the task) and, if asked, the torques
  bool robust = false;    // the final posture keeps D′ > 0 (or the task for every deviation)
  std::optional<ConstraintFamily> failed;  // set when not feasible
  std::string failure;                     // one line: what failed and by how much
  int start = -1;                          // index of the start the plan came from
  StageResult closing;                     // naive closing posture of that start
  StageResult stage1;                      // the stage-1 posture the plan came from
  StageResult stage1_best;  // what stage 1 alone would answer: the best d_Q over all starts
  std::optional<StageResult> stage2;  // a failed plan: stage 2's best attempt
  int rounds = 0;                     // rounds of starts run
  int stage2_attempts = 0;            // stage-2 attempts run, over all rounds
  bool time_budget_spent = false;     // the search stopped on time_budget, not on its counts
  bool cancelled = false;             // settings.cancel stopped it: not feasible, whatever it reached
  const StageResult& final() const { return stage2 ? *stage2 : stage1; }
  std::vector<ConstraintFamily> active;  // active at the final posture
};

PlanResult planGrasp(const HandModel& hand, const ObjectShape& shape,
                     const PlannerSettings& settings);

}  // namespace graspd::planner
