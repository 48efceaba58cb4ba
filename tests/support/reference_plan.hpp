// The planner's stored reference plans (tests/planner/reference_plans/, written by graspctl plan
// with g++'s build) read back into the PlannedGrasp a goal can carry. For builds whose planner
// would take too long or plan differently: a clang build plans the seed's task to another
// posture (its floating point differs), and under ThreadSanitizer the plan takes a minute.
//
// Frames and units as config/planned_grasp.hpp: {W}, m, rad (the file's angles are degrees).
#pragma once

#include <memory>
#include <string>

#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"

namespace graspd::testing {

// The reference plan of config/scenarios/<scenario>.yaml, for that request (its hand and object).
std::shared_ptr<const config::PlannedGrasp> readReferencePlan(const std::string& scenario, const config::PlanRequest& request);

}  // namespace graspd::testing
