// PlanSearch: planGrasp's search (internal to planner, posture/), built from named steps —
//
//   run():         rounds until a plan is found, the rounds are spent or the time budget is;
//   stage1Round:   stage 1 from every start of a round, in parallel, sorted best first;
//   candidates:    the force-closed stage-1 postures within the hand constraints, largest D′
//                  first, at most stage2_attempts;
//   stage2Round:   stage 2 on them in batches, the first success in candidate order wins;
//   accept:        a success meets everything and, when asked, holds the task within the
//                  torque limits (held_forces.hpp; an LP per state, so checked last);
//   pickStage1:    with stage 2 off, the best robust stage-1 posture;
//   finish:        the verdict — the plan, or what the search really reached and why it fails.
//
// Threads as posture_optimizer.hpp says: one StageRunner per worker of the job pool, results
// reduced in start order.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "planner/job_pool.hpp"
#include "planner/posture_optimizer.hpp"
#include "stage_runner.hpp"

namespace graspd::planner {

class PlanSearch {
 public:
  PlanSearch(const HandModel& hand, const ObjectShape& shape, const PlannerSettings& settings);
  PlanResult run();

 private:
  using Clock = std::chrono::steady_clock;
  // One start: its naive closing posture and where stage 1 took it.
  struct Attempt {
    int start = 0;
    StageResult closing, stage1;
  };

  bool budgetSpent() const;
  std::vector<Attempt> stage1Round(int round);
  void noteBestStage1(const Attempt& a);
  std::vector<Attempt> candidates(const std::vector<Attempt>& attempts) const;
  bool stage2Round(const std::vector<Attempt>& attempts, int round);
  bool pickStage1(const std::vector<Attempt>& attempts);
  bool accept(StageResult& s);
  void adopt(const Attempt& a, const StageResult& s2);
  PlanResult finish();
  void describeFailure(bool task);
  void markActive();

  const HandModel& hand_;
  const ObjectShape& shape_;
  const PlannerSettings& settings_;
  JobPool pool_;
  std::vector<StageRunner> runners_;  // one per worker
  Clock::time_point start_time_;
  double stage1_seconds_ = 0.0, stage2_seconds_ = 0.0;
  std::optional<Attempt> best_stage1_;
  std::optional<StageResult> best_stage2_;
  Attempt best_stage2_attempt_;
  PlanResult result_;
};

}  // namespace graspd::planner
