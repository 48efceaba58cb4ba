// The request document of `graspctl plan` and `graspctl robustness` (YAML or JSON; every key is
// documented in docs/graspctl-plan.md): which hand, which object where, friction, cones, the
// uncertainty, an optional task, the weights and the optimiser's settings.
//
// Units as everywhere in graspd: m, kg, N, rad inside; keys ending in _deg are degrees. The
// object pose is in the world frame (the arm's base), quaternions are w-x-y-z.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "config/hand_config.hpp"
#include "config/json_fields.hpp"
#include "planner_core/object_shape.hpp"
#include "planner_core/posture_optimizer.hpp"
#include "planner_core/task_wrench_set.hpp"

namespace graspd::graspctl {

struct ObjectRequest {
  std::string shape;                                       // sphere, cylinder, box, ellipsoid
  config::Json dimensions;                                 // as given (m)
  std::shared_ptr<planner::ObjectShape> model;             // in its own frame {O}
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // {O} in the world
};

struct TaskRequest {
  double mass = 0.0;                        // kg
  std::vector<planner::Vector3> gravity;    // per task state, in {O}, m/s²
  double center_of_mass_uncertainty = 0.0;  // m, half-width of the box
  planner::TaskWrenchSet set;               // in the plan's wrench space
};

struct PlanRequest {
  std::string hand_path;
  config::HandConfig hand;
  ObjectRequest object;
  std::optional<TaskRequest> task;
  planner::PlannerSettings settings;  // problem.wrench, q, task, weights, deviation filled in
  double joint_error = 0.0;           // rad
  std::string deviation_source;       // "given" or "joint_error"
  planner::Vector3 workspace_center = planner::Vector3::Zero();  // world, m
  double workspace_radius = 1.0;                                 // m
  double friction_reduction = 1.0;                               // k of the robustness study
};

// `base_dir`: where relative paths (the hand file) are resolved. Throws planner::InvalidInput
// naming the field: unknown keys, an unknown hand, bad dimensions, μ ≤ 0, an object out of the
// arm's reach, a task without disturbances, …
PlanRequest parsePlanRequest(const config::Json& document, const std::string& base_dir);

// Reads a request file (YAML by extension, else JSON; "-" reads JSON or YAML from stdin).
PlanRequest readPlanRequest(const std::string& path);

}  // namespace graspd::graspctl
