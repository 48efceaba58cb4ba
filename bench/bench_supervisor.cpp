// graspd's supervisor while clients misbehave (issue: "a supervisor that answers within a
// bound, whatever it is sent"), graspd in-process against an in-process MockWorld (the
// integration tests' rig, tests/daemon/graspd_rig.hpp), the seed's goal running:
//
//   BM_SupervisorStepIdle          the supervisor's step times for GRASPD_BENCH_SPAN_S (5 s) of a
//                                  running goal with nothing else sent: the baseline
//   BM_SupervisorStepHostile       the same span while goals arrive as fast as the intake takes
//                                  them (each refused: a goal runs), after a goal of 100 000 task
//                                  angles handed to the intake as a document: step p50 / p99 /
//                                  p99.9 / max, then an abort's latency from the command to the
//                                  status showing ABORT
//   BM_PlanCancel                  the seed's planner stopped 150 ms into a search: the time from
//                                  cancel() to planRequest's return (target < 100 ms)
// Run: build-bench/bench/bench_supervisor (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "config/planned_grasp.hpp"
#include "daemon/graspd_rig.hpp"

namespace {

using namespace graspd;
using Clock = std::chrono::steady_clock;

double spanSeconds() {
  const char* s = std::getenv("GRASPD_BENCH_SPAN_S");
  return s != nullptr ? std::atof(s) : 5.0;
}

service::GoalRequest seedGoal(const std::string& id) {
  auto goal = service::goalFromFile(std::string(GRASPD_SOURCE_DIR) + "/config/scenarios/seed_cylinder_task.yaml");
  goal.id = id;
  goal.skip_task = true;
  goal.hold_time = 600.0;
  goal.center_of_mass_uncertainty = 0.02;
  return goal;
}

// A plan request of 100 000 task states (a rotation through as many angles), as a document.
service::GoalRequest hugeTask() {
  service::GoalRequest g = seedGoal("huge");
  std::ostringstream angles;
  angles << "[0";
  for (int k = 1; k < 100'000; ++k) angles << ", " << (k % 90);
  angles << "]";
  const std::string key = "rotation_deg:";
  const std::size_t at = g.document.find(key);
  if (at != std::string::npos) g.document.replace(at, g.document.find('\n', at) - at, key + " " + angles.str());
  return g;
}

// graspd with the seed's goal running (REACHING or later).
struct RunningGoal {
  testing::GraspdRig rig;
  RunningGoal() {
    if (!rig.daemon->submitGoal(seedGoal("running"))) throw std::runtime_error("the goal was not taken");
    if (!rig.waitStatus([](const auto& s) { return s.state == sequencer::GraspState::Reaching; }, 300.0))
      throw std::runtime_error("the goal did not reach REACHING");
  }
};

void reportSteps(benchmark::State& state, const rt::TimingStats& s) {
  state.counters["step_p50_us"] = static_cast<double>(s.p50_ns) * 1e-3;
  state.counters["step_p99_us"] = static_cast<double>(s.p99_ns) * 1e-3;
  state.counters["step_p999_us"] = static_cast<double>(s.p999_ns) * 1e-3;
  state.counters["step_max_us"] = static_cast<double>(s.max_ns) * 1e-3;
  state.counters["steps"] = static_cast<double>(s.count);
}

void BM_SupervisorStepIdle(benchmark::State& state) {
  RunningGoal g;
  g.rig.events.keep(false);
  for (auto _ : state) {
    rt::TimingMark mark;
    g.rig.daemon->supervisorStepTimes().mark(mark);
    std::this_thread::sleep_for(std::chrono::duration<double>(spanSeconds()));
    reportSteps(state, g.rig.daemon->supervisorStepTimes().statsSince(mark));
  }
}

void BM_SupervisorStepHostile(benchmark::State& state) {
  RunningGoal g;
  const service::GoalRequest huge = hugeTask();
  const service::GoalRequest burst = seedGoal("burst");
  g.rig.events.keep(false);  // the refusals go to a listener that keeps nothing, as the DDS adapter's queue
  for (auto _ : state) {
    rt::TimingMark mark;
    g.rig.daemon->supervisorStepTimes().mark(mark);
    int taken = 0, full = 0;
    taken += g.rig.daemon->submitGoal(huge) ? 1 : 0;
    const auto until = Clock::now() + std::chrono::duration<double>(spanSeconds());
    for (int k = 0; Clock::now() < until; ++k) {
      service::GoalRequest r = burst;
      r.id = "burst-" + std::to_string(k);
      while (!g.rig.daemon->submitGoal(r) && Clock::now() < until) {
        ++full;
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
      ++taken;
    }
    std::this_thread::sleep_until(until);
    reportSteps(state, g.rig.daemon->supervisorStepTimes().statsSince(mark));
    const auto sent = Clock::now();
    if (!g.rig.daemon->command(service::CommandKind::Abort)) state.SkipWithError("the command inbox is full");
    const bool acted = g.rig.waitStatus([](const auto& s) { return s.state == sequencer::GraspState::Abort ||
                                                                   s.state == sequencer::GraspState::Idle; }, 5.0);
    state.counters["abort_ms"] = acted ? std::chrono::duration<double, std::milli>(Clock::now() - sent).count() : -1.0;
    state.counters["goals_taken"] = taken;
    state.counters["intake_full_retries"] = full;
  }
}

void BM_PlanCancel(benchmark::State& state) {
  auto request = config::readPlanRequest(std::string(GRASPD_SOURCE_DIR) + "/config/scenarios/seed_cylinder_task.yaml");
  request.settings.starts = 32;
  request.settings.rounds = 64;
  request.settings.threads = 2;
  for (auto _ : state) {
    const planner::CancelToken token = planner::CancelToken::make();
    Clock::time_point cancelled{};
    std::thread canceller([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(150));
      cancelled = Clock::now();
      token.cancel();
    });
    const config::PlannedGrasp plan = config::planRequest(request, token);
    const auto returned = Clock::now();
    canceller.join();
    state.SetIterationTime(std::chrono::duration<double>(returned - cancelled).count());
    if (!plan.result.cancelled) state.SkipWithError("the plan finished before the cancel");
  }
}

}  // namespace

BENCHMARK(BM_SupervisorStepIdle)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SupervisorStepHostile)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCancel)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
