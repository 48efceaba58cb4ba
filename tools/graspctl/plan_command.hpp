// `graspctl plan`: a plan request in (config/plan_request.hpp), the two-stage posture optimisation,
// the plan out as JSON (docs/graspctl-plan.md), optionally as a table like the seed's Fig. 7.6
// and as an SVG drawing.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "config/json_fields.hpp"
#include "config/plan_request.hpp"
#include "planner/posture_optimizer.hpp"

namespace graspd::graspctl {

// What a plan looks like in the world: the posture with its contacts and wrist pose.
struct PlannedGrasp {
  planner::PlanResult result;
  Eigen::Isometry3d wrist_in_world = Eigen::Isometry3d::Identity();
  planner::Matrix3X contacts;               // world, m
  planner::Matrix3X normals;                // world, into the object
  std::vector<planner::Matrix3X> deviated;  // per finger, world
  double seconds = 0.0;
};

// The request named on the command line: a file, or "-" for JSON or YAML on stdin (paths in
// it resolved against the working directory). Throws InvalidInput as config::readPlanRequest.
config::PlanRequest readRequestArgument(const std::string& path);

PlannedGrasp planRequest(const config::PlanRequest& request);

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
