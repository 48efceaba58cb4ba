// Offline planner benchmarks (issue 3 targets): the full two-stage plan of the seed's cylinder
// task (< 2 s) and of the plain seed cylinder, stage 1 alone for reference, and 10 000 Monte
// Carlo robustness samples (< 2 s). The requests are config/scenarios/*.yaml, read through
// graspctl's parser so the benchmark plans exactly what `graspctl plan` plans.
#include <benchmark/benchmark.h>

#include "plan_request.hpp"
#include "planner_core/grasp_robustness.hpp"

using namespace graspd::planner;
using graspd::graspctl::PlanRequest;
using graspd::graspctl::readPlanRequest;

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
  RobustnessResult mc;
  for (auto _ : state) {
    mc = graspRobustness(posture, *r.object.model, result.final().v, r.settings.problem.wrench,
                         r.settings.problem.q, settings);
    benchmark::DoNotOptimize(mc.force_closed);
  }
  state.counters["force_closed"] = mc.force_closed;
  state.counters["samples"] = mc.samples;
}

}  // namespace

BENCHMARK(BM_PlanSeedCylinderTask)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PlanSeedCylinderTaskStage1Only)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PlanSeedCylinder)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PlanSeedCylinderStage1Only)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_MonteCarlo10000)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
