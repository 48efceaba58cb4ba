// GoalIntake: a goal as an adapter hands it to graspd (the plan-request document of
// `graspctl plan`, docs/graspctl-plan.md, plus options) turned into the sequencer's GraspGoal —
// validated by the planner's one request validation (config::parsePlanRequest) before anything
// moves, and completed from the configuration: the object's mass from the goal, the request's
// task or, without either, from the config's object library (same shape and dimensions). The config's
// limits bound it (limits.object_mass, object_radius, friction), and a weight no fingertip force within
// limits.fingertip_force — or within the task's F_G — can carry is refused before planning.
// Supervisor thread; throws online::InvalidInput naming the field.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "config/daemon_config.hpp"
#include "config/planned_grasp.hpp"
#include "sequencer/grasp_sequencer.hpp"

namespace graspd::service {

struct GoalRequest {
  std::string id;        // empty: graspd names it goal-N
  std::string document;  // the plan request, YAML or JSON text
  std::string source;    // names the document in messages (a file name, "dds")
  std::string base_dir;  // resolves the request's relative paths (its hand file)
  bool skip_task = false;
  std::optional<double> mass;                        // kg; a request with a task must agree
  std::optional<double> hold_time;                   // s
  // δc of the held grasp's force problem, m (default: the task's center_of_mass_uncertainty,
  // which also shapes the plan's task wrench set).
  std::optional<double> center_of_mass_uncertainty;
  std::shared_ptr<const config::PlannedGrasp> plan;  // supplied with the goal: no planning
  // Where the object is: the request's pose, where graspd last put it down, or where a
  // perception node saw it (`observed`, the adapter's newest fresh graspd/object_pose sample);
  // the sequencer moves the request and the plan there when it takes the goal.
  sequencer::ObjectPoseSource pose_source = sequencer::ObjectPoseSource::Goal;
  std::optional<sequencer::ObservedObject> observed;
};

sequencer::GraspGoal parseGoal(const GoalRequest& request, const config::DaemonConfig& config);

// A goal read from a file (the request file; its folder resolves its paths).
GoalRequest goalFromFile(const std::string& path);

}  // namespace graspd::service
