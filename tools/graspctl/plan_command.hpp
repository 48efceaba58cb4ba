// `graspctl plan`: a plan request in (config/plan_request.hpp), the two-stage posture optimisation,
// the plan out as JSON (docs/graspctl-plan.md), optionally as a table like the seed's Fig. 7.6
// and as an SVG drawing.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "config/json_fields.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "planner/posture_optimizer.hpp"

namespace graspd::graspctl {

using config::PlannedGrasp;
using config::planRequest;

// The request named on the command line: a file, or "-" for JSON or YAML on stdin (paths in
// it resolved against the working directory). Throws InvalidInput as config::readPlanRequest.
config::PlanRequest readRequestArgument(const std::string& path);

config::Json planJson(const config::PlanRequest& request, const PlannedGrasp& plan);
// Joint angles in degrees per finger and the plan's measures, one line per finger.
void writePlanTable(const config::PlanRequest& request, const PlannedGrasp& plan,
                    std::ostream& out);

struct PlanOutputOptions {
  bool table = false;
  std::optional<std::string> svg_path;
};

// Returns 0 for a feasible plan, 3 when no feasible posture was found (the JSON says which
// constraint failed), 1 on a bad request or an I/O error (one line on `err`).
int runPlan(const std::string& request_path, std::ostream& out, std::ostream& err,
            const PlanOutputOptions& options);

}  // namespace graspd::graspctl
