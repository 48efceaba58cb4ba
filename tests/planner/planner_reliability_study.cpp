// The planner's reliability study (docs/robustness.md): plans a batch of random objects with
// default settings for each hand model and reports the feasible rate per hand and shape, the
// verdict of every failure, and the plan times; then the seed cylinder over a range of
// optimiser seeds. Not a test (the property test in test_posture_optimizer.cpp asserts on a
// smaller batch of the same generator); run it by hand:
//   planner_reliability_study [OBJECTS_PER_SHAPE] [SEEDS] [THREADS] [OPTIMIZER_JSON]
// OPTIMIZER_JSON, e.g. '{"starts": 24}', is merged into every request's `optimizer` section.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "config/document_file.hpp"
#include "config/plan_request.hpp"
#include "support/config_paths.hpp"
#include "support/random_plan_requests.hpp"

using namespace graspd;

namespace {

struct Tally {
  int planned = 0, feasible = 0;
  std::vector<double> seconds;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Plans `r`, counts it in `t`, and says on stderr why when it is infeasible.
void planInto(Tally& t, config::PlanRequest r, int threads, const std::string& label) {
  if (threads > 0) r.settings.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const planner::PlanResult result = planner::planGrasp(r.hand.model, *r.object.model, r.settings);
  t.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  ++t.planned;
  t.feasible += result.feasible;
  if (!result.feasible) std::fprintf(stderr, "%s: %s\n", label.c_str(), result.failure.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const int per_shape = argc > 1 ? std::atoi(argv[1]) : 10;
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 20;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const config::Json optimizer = argc > 4 ? config::Json::parse(argv[4]) : config::Json::object();
  std::printf("| hand | shape | feasible | median plan s |\n|---|---|---|---|\n");
  for (const char* hand : {"dlr_hit2.yaml", "generic_three_finger.yaml"}) {
    std::mt19937 rng(2026);
    const std::string hand_path = testing::configPath(std::string("hands/") + hand);
    Tally all;
    for (const std::string& shape : testing::plannedShapes()) {
      Tally t;
      for (int k = 0; k < per_shape; ++k) {
        config::Json doc = testing::randomPlanRequest(rng, hand_path, shape);
        if (!optimizer.empty()) doc["optimizer"] = optimizer;
        planInto(t, config::parsePlanRequest(doc, "/"), threads,
                 std::string(hand) + " " + testing::describeRequest(doc));
      }
      std::printf("| %s | %s | %d/%d | %.3f |\n", hand, shape.c_str(), t.feasible, t.planned,
                  median(t.seconds));
      all.planned += t.planned;
      all.feasible += t.feasible;
      all.seconds.insert(all.seconds.end(), t.seconds.begin(), t.seconds.end());
    }
    std::printf("| %s | all | %d/%d | %.3f |\n", hand, all.feasible, all.planned,
                median(all.seconds));
  }
  for (const char* scenario : {"seed_cylinder.yaml", "seed_cylinder_task.yaml"}) {
    Tally t;
    for (int seed = 1; seed <= seeds; ++seed) {
      config::Json doc =
          config::readDocumentFile(testing::configPath(std::string("scenarios/") + scenario));
      for (auto it = optimizer.begin(); it != optimizer.end(); ++it)
        doc["optimizer"][it.key()] = it.value();
      doc["optimizer"]["seed"] = seed;
      planInto(t, config::parsePlanRequest(doc, testing::configPath("scenarios")), threads,
               std::string(scenario) + " seed " + std::to_string(seed));
    }
    std::printf("\n%s over seeds 1..%d: %d/%d feasible, median %.3f s\n", scenario, seeds,
                t.feasible, t.planned, median(t.seconds));
  }
  return 0;
}
