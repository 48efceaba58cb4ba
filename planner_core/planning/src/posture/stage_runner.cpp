// The stages of the posture optimisation; see stage_runner.hpp.
#include "stage_runner.hpp"

#include <cmath>

#include "margin_search.hpp"
#include "planner/closing_posture.hpp"
#include "surface_polish.hpp"

namespace graspd::planner {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

PostureProblemSettings withTorqueScale(PostureProblemSettings s, const ObjectShape& shape) {
  if (!s.wrench.torque_scale) s.wrench.torque_scale = shape.boundingRadius();
  return s;
}

}  // namespace

StageRunner::StageRunner(const HandModel& hand, const ObjectShape& shape,
                         const PlannerSettings& settings)
    : settings_(settings),
      problem_(HandPosture(hand), shape, withTorqueScale(settings.problem, shape)) {
  const double reach =
      settings.wrist_reach ? *settings.wrist_reach : shape.boundingRadius() + handReach(hand);
  problem_.bounds(reach, lower_, upper_);
}

void StageRunner::polish(Eigen::VectorXd& x) {
  polishOntoSurface(problem_, x, lower_, upper_, settings_.solver.polish);
}

SolverStatus StageRunner::slsqp(Eigen::VectorXd& v, SlsqpObjective goal, bool force_closure,
                                bool margin_bound, int max_evaluations, double stop_score,
                                int& evaluations) {
  const SlsqpStage stage{goal, force_closure, margin_bound, max_evaluations, stop_score, &settings_.cancel};
  return runSlsqp(problem_, settings_.solver, lower_, upper_, stage, v, evaluations);
}

StageResult StageRunner::evaluate(const Eigen::VectorXd& v) {
  const IterateAcceptance& accept = settings_.solver.acceptance;
  StageResult s;
  s.posture = v;
  s.constraints = problem_.report(v, lower_, upper_, accept.report_tolerance);
  const double tol = settings_.rhc_tolerance;
  s.meets_hand_constraints = s.constraints.surface <= tol && s.constraints.abduction <= tol &&
                             s.constraints.penetration <= tol &&
                             s.constraints.joint_limits <= accept.joint_limit_tolerance;
  s.q_distance = s.constraints.q_distance;
  s.force_closed = s.q_distance < 0.0;
  s.compatibility = problem_.compatibility(v, nullptr);
  s.d_prime = s.constraints.d_prime;
  return s;
}

StageResult StageRunner::stage1(const Eigen::VectorXd& start) {
  const auto t0 = Clock::now();
  int evaluations = 0;
  Eigen::VectorXd x = start.cwiseMax(lower_).cwiseMin(upper_);
  const SolverStatus status = slsqp(x, SlsqpObjective::QDistance, false, false,
                                    settings_.stage1_evaluations, HUGE_VAL, evaluations);
  return finish(x, status, evaluations, t0);
}

bool StageRunner::raiseToTarget(Eigen::VectorXd& x, std::uint64_t search_seed, SolverStatus& status,
                                int& evaluations) {
  const double bound = problem_.settings().d_prime_margin;
  const double target = settings_.solver.margin_search.target_factor * bound;
  if (problem_.deviatedMargin(x, nullptr) >= target) return true;
  status = slsqp(x, SlsqpObjective::MarginEpigraph, true, false, settings_.stage2_evaluations,
                 target, evaluations);
  if (settings_.cancel.cancelled()) return false;
  polish(x);
  if (problem_.deviatedMargin(x, nullptr) < target) {
    const MarginSearch search{problem_, lower_, upper_, settings_.solver, settings_.cancel};
    status = search.raise(x, target, settings_.margin_search_steps, search_seed, evaluations);
  }
  // Short of the bound: maximising c under a bound it cannot meet would only wander.
  return problem_.deviatedMargin(x, nullptr) >= bound;
}

StageResult StageRunner::stage2(const Eigen::VectorXd& start, std::uint64_t search_seed) {
  const auto t0 = Clock::now();
  int evaluations = 0;
  Eigen::VectorXd x = start.cwiseMax(lower_).cwiseMin(upper_);
  SolverStatus status = SolverStatus::NotRun;
  if (!raiseToTarget(x, search_seed, status, evaluations) || settings_.cancel.cancelled())
    return finish(x, status, evaluations, t0);
  if (settings_.objective == Stage2Objective::Margin) {
    // Maximise the smallest margin term itself: the epigraph run, with no score to stop at.
    status = slsqp(x, SlsqpObjective::MarginEpigraph, true, false, settings_.stage2_evaluations,
                   HUGE_VAL, evaluations);
  } else {
    status = slsqp(x, SlsqpObjective::Compatibility, true, true, settings_.stage2_evaluations,
                   HUGE_VAL, evaluations);
  }
  return finish(x, status, evaluations, t0);
}

StageResult StageRunner::finish(Eigen::VectorXd& x, SolverStatus status, int evaluations,
                                Clock::time_point t0) {
  if (settings_.cancel.cancelled()) {  // nobody reads it: no polish, no evaluation
    StageResult s;
    s.posture = x;
    s.solver_status = SolverStatus::ForcedStop;
    s.evaluations = evaluations;
    return s;
  }
  polish(x);
  StageResult s = evaluate(x);
  s.solver_status = status;
  s.evaluations = evaluations;
  s.seconds = secondsSince(t0);
  return s;
}

}  // namespace graspd::planner
