// Planning that can be stopped (planner/cancel_token.hpp): a cancelled planGrasp returns
// promptly, infeasible and saying it was cancelled, and graspd's worker answers a cancelled
// plan job the same way, under the goal it was computed for, and takes a job at once whatever
// its poll period. The bound the issue sets (100 ms in graspd's Release build) is measured in
// bench/bench_supervisor.cpp; here the sanitized build is held to a bound that still tells a
// stopped search from one that ran on (the seed's plan takes seconds there).
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "config/hand_config.hpp"
#include "config/planned_grasp.hpp"
#include "support/config_paths.hpp"
#include "worker/grasp_worker.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The seed's task request, made slow: more starts and rounds than it needs, and an objective
// that keeps stage 2 running, so that a cancel after 150 ms finds the search in full flight.
std::shared_ptr<graspd::config::PlanRequest> slowRequest() {
  auto r = std::make_shared<graspd::config::PlanRequest>(
      graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml")));
  r->settings.starts = 32;
  r->settings.rounds = 64;
  r->settings.threads = 2;
  r->settings.time_budget = 600.0;
  return r;
}

constexpr double kStopBound = 0.5;  // s, sanitized build; one evaluation there is a few ms

}  // namespace

TEST_CASE("A cancelled planGrasp stops within one evaluation and answers cancelled, not feasible") {
  const auto request = slowRequest();
  const graspd::planner::CancelToken token = graspd::planner::CancelToken::make();
  Clock::time_point cancelled_at{};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    cancelled_at = Clock::now();
    token.cancel();
  });
  const auto started = Clock::now();
  const graspd::config::PlannedGrasp plan = graspd::config::planRequest(*request, token);
  const auto ended = Clock::now();
  canceller.join();
  CHECK(plan.result.cancelled);
  CHECK_FALSE(plan.result.feasible);
  CHECK_THAT(plan.result.failure, Catch::Contains("cancelled"));
  CHECK(std::chrono::duration<double>(ended - cancelled_at).count() < kStopBound);
  CHECK(std::chrono::duration<double>(ended - started).count() > 0.15);  // it did run until the cancel
}

TEST_CASE("A token that is never cancelled changes nothing: the same plan as without one") {
  auto request = std::make_shared<graspd::config::PlanRequest>(
      graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml")));
  request->settings.threads = 2;
  const auto plain = graspd::config::planRequest(*request);
  const auto with_token = graspd::config::planRequest(*request, graspd::planner::CancelToken::make());
  CHECK_FALSE(with_token.result.cancelled);
  CHECK(with_token.result.feasible == plain.result.feasible);
  CHECK(with_token.result.final().posture.isApprox(plain.result.final().posture, 0.0));
}

TEST_CASE("graspd's worker answers a cancelled plan job promptly, under the goal it was for") {
  const graspd::config::HandConfig hand = graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  graspd::rt::ToRtBuffer<graspd::control::ForceSetpoint> to_loop;
  graspd::rt::FromRtBuffer<graspd::control::LoopSnapshot> from_loop;
  graspd::worker::GraspWorker worker(hand.model, std::vector<double>(static_cast<std::size_t>(hand.model.jointCount()), 1.0),
                                     graspd::worker::WorkerSettings{}, to_loop, from_loop);
  worker.start();
  const graspd::planner::CancelToken token = graspd::planner::CancelToken::make();
  REQUIRE(worker.requestPlan(7, "goal-a", slowRequest(), token));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const auto cancelled_at = Clock::now();
  token.cancel();
  graspd::worker::WorkerResult result;
  while (!worker.pollResult(result) && since(cancelled_at) < 30.0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const double took = since(cancelled_at);
  REQUIRE(result.plan);
  CHECK(took < kStopBound);
  CHECK(result.plan->goal_id == 7);
  CHECK(result.plan->goal_name == "goal-a");
  CHECK(result.plan->plan.result.cancelled);
  worker.stop();
}

// A job wakes the worker at once (rt/wakeup_signal.hpp): with a 5 s poll period the worker is
// asleep in its wait when the job comes, and a plan already cancelled is answered in the time
// of the planner's set-up, not at the next look; stop() wakes it as well.
TEST_CASE("A plan job wakes the worker at once, whatever its poll period, and so does stop") {
  const graspd::config::HandConfig hand = graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  graspd::rt::ToRtBuffer<graspd::control::ForceSetpoint> to_loop;
  graspd::rt::FromRtBuffer<graspd::control::LoopSnapshot> from_loop;
  graspd::worker::WorkerSettings settings;
  settings.poll_period = 5.0;
  graspd::worker::GraspWorker worker(hand.model, std::vector<double>(static_cast<std::size_t>(hand.model.jointCount()), 1.0),
                                     settings, to_loop, from_loop);
  worker.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // in its first wait
  const graspd::planner::CancelToken token = graspd::planner::CancelToken::make();
  token.cancel();
  const auto sent = Clock::now();
  REQUIRE(worker.requestPlan(9, "goal-b", slowRequest(), token));
  graspd::worker::WorkerResult result;
  while (!worker.pollResult(result) && since(sent) < 10.0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(result.plan);
  CHECK(result.plan->goal_id == 9);
  CHECK(result.plan->plan.result.cancelled);
  CHECK(since(sent) < 1.0);  // a look at the poll period would come 4.9 s later
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // in its wait again
  const auto stopping = Clock::now();
  worker.stop();
  CHECK(since(stopping) < 1.0);
}
