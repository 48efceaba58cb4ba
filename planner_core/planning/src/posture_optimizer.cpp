// planGrasp: validates the settings and runs the plan search (posture/plan_search.hpp); the
// names of the optimiser's enums. See posture_optimizer.hpp.
#include "planner/posture_optimizer.hpp"

#include "posture/plan_search.hpp"

namespace graspd::planner {

namespace {

void validatePlannerSettings(const PlannerSettings& s) {
  if (s.starts < 1) throw InvalidInput("starts", "must be ≥ 1");
  if (s.rounds < 1) throw InvalidInput("rounds", "must be ≥ 1");
  if (s.stage2_attempts < 1) throw InvalidInput("stage2_attempts", "must be ≥ 1");
  if (s.threads < 0) throw InvalidInput("threads", "must be ≥ 0 (0: one per core)");
  if (!(s.time_budget > 0.0)) throw InvalidInput("time_budget", "must be > 0 (s)");
}

}  // namespace

std::string_view toString(Stage2Objective objective) {
  switch (objective) {
    case Stage2Objective::Compatibility:
      return "compatibility";
    case Stage2Objective::Margin:
      return "margin";
  }
  return "unknown";
}

std::string_view toString(SolverStatus status) {
  switch (status) {
    case SolverStatus::NotRun:
      return "not_run";
    case SolverStatus::Success:
      return "success";
    case SolverStatus::StopValueReached:
      return "stopval_reached";
    case SolverStatus::FtolReached:
      return "ftol_reached";
    case SolverStatus::XtolReached:
      return "xtol_reached";
    case SolverStatus::MaxEvaluationsReached:
      return "maxeval_reached";
    case SolverStatus::MaxTimeReached:
      return "maxtime_reached";
    case SolverStatus::RoundoffLimited:
      return "roundoff_limited";
    case SolverStatus::ForcedStop:
      return "forced_stop";
    case SolverStatus::OutOfMemory:
      return "out_of_memory";
    case SolverStatus::InvalidArguments:
      return "invalid_args";
    case SolverStatus::Failure:
      return "failure";
    case SolverStatus::TargetReached:
      return "target_reached";
    case SolverStatus::MarginSearchExhausted:
      return "margin_search_exhausted";
  }
  return "unknown";
}

PlanResult planGrasp(const HandModel& hand, const ObjectShape& shape,
                     const PlannerSettings& settings) {
  validatePlannerSettings(settings);
  PlanSearch search(hand, shape, settings);
  return search.run();
}

}  // namespace graspd::planner
