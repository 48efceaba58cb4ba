// Offline planner benchmarks: the full two-stage plan of the seed's cylinder task (target
// < 700 ms on two threads) and of the plain seed cylinder (< 400 ms), each on one and on two
// worker threads side by side (the argument is optimizer.threads); stage 1 alone for
// reference (it must find a robust stage-1 posture, so it may run several rounds); and 10 000
// Monte Carlo robustness samples (< 2 s). The requests are config/scenarios/*.yaml, read
// through graspctl's parser so the benchmark plans exactly what `graspctl plan` plans.
// Report medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include "config/plan_request.hpp"
#include "planner/grasp_robustness.hpp"

using namespace graspd::planner;
using graspd::config::PlanRequest;
using graspd::config::readPlanRequest;

namespace {

const PlanRequest& request(const char* name) {
  static const PlanRequest plain =
      readPlanRequest(GRASPD_SOURCE_DIR "/config/scenarios/seed_cylinder.yaml");
  static const PlanRequest task =
      readPlanRequest(GRASPD_SOURCE_DIR "/config/scenarios/seed_cylinder_task.yaml");
  return std::string(name) == "task" ? task : plain;
}

void plan(benchmark::State& state, const char* name, bool stage2) {
  const PlanRequest& r = request(name);
  PlannerSettings settings = r.settings;
  settings.run_stage2 = stage2;
  settings.threads = static_cast<int>(state.range(0));
  bool feasible = false;
  for (auto _ : state) {
    const PlanResult result = planGrasp(r.hand.model, *r.object.model, settings);
    feasible = result.feasible;
    benchmark::DoNotOptimize(feasible);
  }
  state.counters["feasible"] = feasible ? 1 : 0;
}

void BM_PlanSeedCylinderTask(benchmark::State& s) {
  plan(s, "task", true);
}
void BM_PlanSeedCylinderTaskStage1Only(benchmark::State& s) {
  plan(s, "task", false);
}
void BM_PlanSeedCylinder(benchmark::State& s) {
  plan(s, "plain", true);
}
void BM_PlanSeedCylinderStage1Only(benchmark::State& s) {
  plan(s, "plain", false);
}

void BM_MonteCarlo10000(benchmark::State& state) {
  const PlanRequest& r = request("plain");
  static const PlanResult result = planGrasp(r.hand.model, *r.object.model, r.settings);
  HandPosture posture(r.hand.model);
  RobustnessSettings settings;  // 10 000 samples, ±1.5°
  settings.friction_reduction = r.friction_reduction;
  settings.threads = static_cast<int>(state.range(0));
  RobustnessResult mc;
  for (auto _ : state) {
    mc = graspRobustness(posture, *r.object.model, result.final().posture,
                         r.settings.problem.wrench, r.settings.problem.q, settings);
    benchmark::DoNotOptimize(mc.force_closed);
  }
  state.counters["force_closed"] = mc.force_closed;
  state.counters["samples"] = mc.samples;
}

}  // namespace

// One and two worker threads side by side (the argument), three plans per measurement.
void threadCounts(benchmark::internal::Benchmark* b, std::initializer_list<int> threads) {
  b->ArgName("threads")->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
  for (const int t : threads) b->Arg(t);
}

BENCHMARK(BM_PlanSeedCylinderTask)->Apply([](auto* b) { threadCounts(b, {1, 2}); });
BENCHMARK(BM_PlanSeedCylinderTaskStage1Only)->Apply([](auto* b) { threadCounts(b, {2}); });
BENCHMARK(BM_PlanSeedCylinder)->Apply([](auto* b) { threadCounts(b, {1, 2}); });
BENCHMARK(BM_PlanSeedCylinderStage1Only)->Apply([](auto* b) { threadCounts(b, {2}); });
BENCHMARK(BM_MonteCarlo10000)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

BENCHMARK_MAIN();
