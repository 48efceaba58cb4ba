// StageRunner: the two stages of the posture optimisation on one PostureProblem (internal to
// planner; plan_search.cpp runs one per worker of its job pool).
//
//   stage1(v0):  SLSQP on min d_Q subject to the RHC, from the closing posture v0.
//   stage2(v1):  from a force-closed stage-1 posture: while the margin terms (D′ or the task
//                margin, per contact and deviated point) are short of target_factor × their
//                bound, raise the smallest (SLSQP on the epigraph, then the margin search in
//                the surface's tangent space where the margin jumps), then maximise the
//                compatibility index with every constraint (or, with Stage2Objective::Margin,
//                keep raising the smallest margin term).
//
// Every SLSQP run returns its best iterate that meets the run's constraints (slsqp_stage.hpp),
// and every result is polished onto the surface (surface_polish.hpp). Units as in
// posture_problem.hpp.
#pragma once

#include <chrono>
#include <cstdint>

#include "planner/posture_optimizer.hpp"
#include "slsqp_stage.hpp"

namespace graspd::planner {

class StageRunner {
 public:
  StageRunner(const HandModel& hand, const ObjectShape& shape, const PlannerSettings& settings);

  PostureProblem& problem() { return problem_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  // Every constraint family's value at v, and the verdicts the planner ranks by.
  StageResult evaluate(const Eigen::VectorXd& v);
  StageResult stage1(const Eigen::VectorXd& start);
  // `search_seed` seeds the margin search: the same seed, the same result.
  StageResult stage2(const Eigen::VectorXd& start, std::uint64_t search_seed);

 private:
  using Clock = std::chrono::steady_clock;
  SolverStatus slsqp(Eigen::VectorXd& v, SlsqpObjective goal, bool force_closure, bool margin_bound,
                     int max_evaluations, double stop_score, int& evaluations);
  // Stage 2's first phase; returns false when it ends short of the bound m_D.
  bool raiseToTarget(Eigen::VectorXd& x, std::uint64_t search_seed, SolverStatus& status,
                     int& evaluations);
  StageResult finish(Eigen::VectorXd& x, SolverStatus status, int evaluations,
                     Clock::time_point t0);
  void polish(Eigen::VectorXd& x);

  const PlannerSettings& settings_;
  PostureProblem problem_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace graspd::planner
