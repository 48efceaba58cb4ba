// The seed's cylinder task (config/scenarios/seed_cylinder_task.yaml) as the goal of the world
// tests, planned by graspd or carrying its stored reference plan. A world test whose subject is
// not planning carries the plan: the same posture the planner makes in g++'s builds (the
// reference-plan test proves it), without the 4 s a plan takes under the sanitizers in a test
// that runs alone. Under ThreadSanitizer every goal carries it (the plan would take a minute,
// and clang's planner reaches another posture).
//
// Frames and units as service/goal_request.hpp.
#pragma once

#include <string>

#include "config/plan_request.hpp"
#include "service/goal_intake.hpp"
#include "support/config_paths.hpp"
#include "support/reference_plan.hpp"

namespace graspd::testing {

enum class SeedPlan { Planned, Stored };

// The seed's task with δc = 0.02 m (what the thumb's distal joint holds turned: README), its id.
inline service::GoalRequest seedGoal(const std::string& id, SeedPlan plan) {
  const std::string path = configPath("scenarios/seed_cylinder_task.yaml");
  auto goal = service::goalFromFile(path);
  goal.id = id;
  goal.center_of_mass_uncertainty = 0.02;
#if GRASPD_THREAD_SANITIZED
  plan = SeedPlan::Stored;
#endif
  if (plan == SeedPlan::Stored) goal.plan = readReferencePlan("seed_cylinder_task", config::readPlanRequest(path));
  return goal;
}

}  // namespace graspd::testing
