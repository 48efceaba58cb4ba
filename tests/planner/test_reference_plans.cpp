// The plans of config/scenarios/ do not change when the code is reorganised: each scenario is
// planned and its plan JSON compared with the file stored in reference_plans/ when the plan
// was last meant to change — every number exactly (the planner is deterministic and thread-
// count independent, posture_optimizer.hpp). Only what cannot repeat is left out: wall-clock
// times and the hand file's path as the caller spelled it.
#include <catch2/catch.hpp>

#include <string>

#include "config/document_file.hpp"
#include "config/plan_request.hpp"
#include "plan_command.hpp"
#include "support/config_paths.hpp"

using graspd::config::Json;

namespace {

// Drops the keys whose values are wall-clock times or spellings of a path, at every depth.
Json withoutVolatileKeys(Json j) {
  if (j.is_object()) {
    for (const char* key : {"seconds", "stage_times_s", "hand"}) j.erase(key);
    for (auto& [key, value] : j.items()) value = withoutVolatileKeys(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = withoutVolatileKeys(value);
  }
  return j;
}

void requireSamePlan(const std::string& scenario) {
  const auto request = graspd::config::readPlanRequest(
      graspd::testing::configPath("scenarios/" + scenario + ".yaml"));
  const Json plan = graspd::graspctl::planJson(request, graspd::graspctl::planRequest(request));
  const Json stored = graspd::config::readDocumentFile(
      std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/" + scenario + ".plan.json");
  const Json now = withoutVolatileKeys(plan), then = withoutVolatileKeys(stored);
  REQUIRE(now.size() == then.size());
  for (auto it = then.begin(); it != then.end(); ++it) {
    INFO(scenario << ": " << it.key());
    REQUIRE(now.contains(it.key()));
    CHECK(now[it.key()].dump() == it.value().dump());  // exact: the same doubles, printed
  }
}

}  // namespace

TEST_CASE("the seed cylinder scenario plans exactly as stored") {
  requireSamePlan("seed_cylinder");
}

TEST_CASE("the seed cylinder task scenario plans exactly as stored") {
  requireSamePlan("seed_cylinder_task");
}

TEST_CASE("the seed cylinder lift scenario plans exactly as stored") {
  requireSamePlan("seed_cylinder_lift");
}
