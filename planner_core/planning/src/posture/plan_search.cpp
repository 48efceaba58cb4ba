// The plan search; see plan_search.hpp.
#include "plan_search.hpp"

#include <algorithm>
#include <sstream>

#include "plan_verdict.hpp"
#include "planner/closing_posture.hpp"
#include "planner/held_forces.hpp"

namespace graspd::planner {

namespace {

double secondsBetween(std::chrono::steady_clock::time_point a,
                      std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Independent streams of one seed (SplitMix64's finaliser): round r's starts and each stage-2
// attempt's evolution strategy draw from their own stream.
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

PlanSearch::PlanSearch(const HandModel& hand, const ObjectShape& shape,
                       const PlannerSettings& settings)
    : hand_(hand), shape_(shape), settings_(settings), pool_(settings.threads) {
  runners_.reserve(pool_.threads());
  for (int w = 0; w < pool_.threads(); ++w) {
    runners_.emplace_back(hand, shape, settings);
    runners_.back().problem().useJobPool(&pool_);
  }
}

PlanResult PlanSearch::run() {
  start_time_ = Clock::now();
  for (int round = 0; round < settings_.rounds; ++round) {
    if (round > 0 && settings_.cancel.cancelled()) break;
    if (round > 0 && budgetSpent()) {
      result_.time_budget_spent = true;
      break;
    }
    ++result_.rounds;
    std::vector<Attempt> attempts = stage1Round(round);
    if (round == 0) {
      result_.start = attempts.front().start;
      result_.closing = attempts.front().closing;
      result_.stage1 = result_.stage1_best = attempts.front().stage1;
    }
    noteBestStage1(attempts.front());
    if (settings_.run_stage2 ? stage2Round(attempts, round) : pickStage1(attempts)) break;
  }
  return finish();
}

bool PlanSearch::budgetSpent() const {
  return secondsBetween(start_time_, Clock::now()) >= settings_.time_budget;
}

// Stage 1 from every start of the round, in parallel; sorted best first (stable: start order
// breaks ties).
std::vector<PlanSearch::Attempt> PlanSearch::stage1Round(int round) {
  const auto t0 = Clock::now();
  const std::uint64_t seed =
      round == 0 ? settings_.rng_seed : streamSeed(settings_.rng_seed, round);
  const auto poses = startWristPoses(hand_, settings_.starts, seed);
  std::vector<Attempt> attempts(settings_.starts);
  pool_.run(settings_.starts, [&](int k, int worker) {
    attempts[k].start = k;
    if (settings_.cancel.cancelled()) return;  // a cancelled search evaluates nothing more
    StageRunner& runner = runners_[worker];
    const Eigen::VectorXd v0 = closingPosture(runner.problem().posture(), shape_, poses[k])
                                   .cwiseMax(runner.lower())
                                   .cwiseMin(runner.upper());
    attempts[k] = {k, runner.evaluate(v0), runner.stage1(v0)};
  });
  std::stable_sort(attempts.begin(), attempts.end(),
                   [](const Attempt& a, const Attempt& b) { return better(a.stage1, b.stage1); });
  stage1_seconds_ += secondsBetween(t0, Clock::now());
  return attempts;
}

void PlanSearch::noteBestStage1(const Attempt& a) {
  if (!best_stage1_ || better(a.stage1, best_stage1_->stage1)) best_stage1_ = a;
}

// The force-closed stage-1 postures within the RHC, largest D′ first (stage 1's optimum is
// often degenerate — many postures share the best d_Q — so D′ says which to try first).
std::vector<PlanSearch::Attempt> PlanSearch::candidates(
    const std::vector<Attempt>& attempts) const {
  std::vector<Attempt> out;
  for (const Attempt& a : attempts)
    if (a.stage1.meets_hand_constraints && a.stage1.force_closed) out.push_back(a);
  std::stable_sort(out.begin(), out.end(), [](const Attempt& a, const Attempt& b) {
    return a.stage1.d_prime > b.stage1.d_prime;
  });
  if (static_cast<int>(out.size()) > settings_.stage2_attempts)
    out.resize(settings_.stage2_attempts);
  return out;
}

// Stage 2 on the round's candidates: the first alone (its finite differences fan out over
// the pool), then batches of one candidate per worker. The first success in candidate order
// is the plan, whatever the batches were.
bool PlanSearch::stage2Round(const std::vector<Attempt>& attempts, int round) {
  const std::vector<Attempt> pending = candidates(attempts);
  const auto t0 = Clock::now();
  std::vector<StageResult> done(pending.size());
  auto attempt = [&](int k, int worker) {
    if (settings_.cancel.cancelled()) return;
    const std::uint64_t seed = streamSeed(settings_.rng_seed, (std::uint64_t(round) << 32) + k);
    done[k] = runners_[worker].stage2(pending[k].stage1.posture, seed);
  };
  bool found = false;
  int next = 0;
  while (next < static_cast<int>(pending.size()) && !found && !settings_.cancel.cancelled()) {
    if (next > 0 && budgetSpent()) {
      result_.time_budget_spent = true;
      break;
    }
    const int batch = next == 0 ? 1 : std::min<int>(pool_.threads(), pending.size() - next);
    if (next == 0) {
      attempt(0, 0);
    } else {
      pool_.run(batch, [&](int k, int worker) { attempt(next + k, worker); });
    }
    for (int k = next; k < next + batch && !found; ++k) {
      ++result_.stage2_attempts;
      if (accept(done[k])) {
        found = true;
        adopt(pending[k], done[k]);
      } else if (!best_stage2_ || closerToFeasible(done[k], *best_stage2_)) {
        best_stage2_ = done[k];
        best_stage2_attempt_ = pending[k];
      }
    }
    next += batch;
  }
  stage2_seconds_ += secondsBetween(t0, Clock::now());
  return found;
}

// Stage 2 off: the best force-closed stage-1 posture that is also robust, if any.
bool PlanSearch::pickStage1(const std::vector<Attempt>& attempts) {
  for (const Attempt& a : attempts) {
    StageResult s = a.stage1;
    if (accept(s)) {
      result_.start = a.start;
      result_.closing = a.closing;
      result_.stage1 = s;
      result_.feasible = true;
      return true;
    }
    if (s.held) best_stage1_ = Attempt{a.start, a.closing, s};  // robust, but not held: say why
  }
  return false;
}

// On the calling thread, between the pool's batches: the first runner's posture is free then.
bool PlanSearch::accept(StageResult& s) {
  if (!meetsEverything(s)) return false;
  const std::optional<HeldForces>& held = settings_.problem.held_forces;
  if (!held) return true;
  HandPosture& posture = runners_.front().problem().posture();
  posture.update(s.posture);
  const WrenchSpaceOptions& wrench = settings_.problem.wrench;
  s.held = heldForcesAt(posture, shape_, wrench.center, wrench.friction, wrench.cone_edges, *held,
                        runners_.front().problem().contactRadius());
  return s.held->held;
}

void PlanSearch::adopt(const Attempt& a, const StageResult& s2) {
  result_.start = a.start;
  result_.closing = a.closing;
  result_.stage1 = a.stage1;
  result_.stage2 = s2;
  result_.feasible = true;
}

PlanResult PlanSearch::finish() {
  const bool task = settings_.problem.task.has_value();
  // A cancelled search answers nothing: whatever it reached was cut short, and nothing more is
  // evaluated to say how far it got.
  if (settings_.cancel.cancelled()) {
    result_.feasible = false;
    result_.robust = false;
    result_.cancelled = true;
    result_.failure = "cancelled: the search was stopped before it finished";
    return std::move(result_);
  }
  if (!result_.feasible) {
    if (best_stage2_) {
      // Stage 2 ran and failed: its best attempt is what the search really reached.
      result_.start = best_stage2_attempt_.start;
      result_.closing = best_stage2_attempt_.closing;
      result_.stage1 = best_stage2_attempt_.stage1;
      result_.stage2 = best_stage2_;
    } else if (best_stage1_) {
      result_.start = best_stage1_->start;
      result_.closing = best_stage1_->closing;
      result_.stage1 = best_stage1_->stage1;
    }
    describeFailure(task);
  }
  result_.robust = result_.final().d_prime > 0.0;
  result_.stage1.seconds = stage1_seconds_;
  if (result_.stage2) result_.stage2->seconds = stage2_seconds_;
  markActive();
  return std::move(result_);
}

void PlanSearch::describeFailure(bool task) {
  const StageResult& at = result_.final();
  const auto [family, detail] = failureAt(at, settings_.rhc_tolerance,
                                          settings_.solver.acceptance.joint_limit_tolerance, task);
  result_.failed = family;
  std::ostringstream text;
  if (!result_.stage1.meets_hand_constraints) {
    text << "no start reached a posture within the hand constraints: " << detail;
  } else if (!result_.stage1.force_closed) {
    text << "no posture within the hand constraints is force closed (best d_Q = "
         << result_.stage1.q_distance << ")";
  } else if (!settings_.run_stage2) {
    text << "stage 2 is off and no force-closed stage-1 posture is robust: " << detail;
  } else if (family == ConstraintFamily::JointTorques) {
    text << "no robust posture holds the task within the joint torque limits: the best of "
         << result_.stage2_attempts << " stage-2 attempts in " << result_.rounds
         << (result_.rounds == 1 ? " round" : " rounds") << " ends where " << detail;
  } else {
    text << "no posture " << (task ? "keeps the task for every deviated contact" : "keeps D' > 0")
         << ": the best of " << result_.stage2_attempts << " stage-2 attempts in " << result_.rounds
         << (result_.rounds == 1 ? " round" : " rounds") << " ends where " << detail;
  }
  if (result_.time_budget_spent)
    text << " (the time budget of " << settings_.time_budget << " s is spent)";
  result_.failure = text.str();
}

void PlanSearch::markActive() {
  result_.active = result_.final().constraints.active;
  result_.active.insert(result_.active.begin(), ConstraintFamily::FingertipOnSurface);
  if (result_.feasible && result_.stage2) {
    // At its bound: within 1 % of it (SLSQP stops within its tolerances of an active bound).
    const auto& s = settings_.problem;
    if (result_.stage2->q_distance > -s.force_closure_margin * 1.01)
      result_.active.push_back(ConstraintFamily::ForceClosure);
    if (result_.stage2->d_prime < s.d_prime_margin * 1.01)
      result_.active.push_back(ConstraintFamily::DeviatedContacts);
  }
}

}  // namespace graspd::planner
