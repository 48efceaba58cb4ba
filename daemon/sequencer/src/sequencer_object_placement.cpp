// submit()'s first step for a goal whose object pose comes from elsewhere than the goal: its
// request and plan moved to where graspd last put the object down, or to where a perception
// node saw it (object_pose_source.hpp). Both refuse by the goal's IDL field,
// options.pose_source, with what they found instead.
#include <cstdio>

#include "config/object_relocation.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"

namespace graspd::sequencer {

namespace {

constexpr const char* kField = "options.pose_source";

std::string describe(const config::ObjectDimensions& d) {
  return std::string(config::shapeName(d)) + " " + config::dimensionsJson(d).dump();
}

// The goal's request (and a plan supplied for its declared pose) at `pose` instead.
GoalRefusal relocate(GraspGoal& goal, const Eigen::Isometry3d& pose) {
  try {
    auto request = std::make_shared<config::PlanRequest>(config::relocatedRequest(*goal.request, pose, kField));
    if (goal.plan)
      goal.plan = std::make_shared<config::PlannedGrasp>(config::relocatedPlan(*goal.plan, goal.request->object.pose, pose, kField));
    goal.request = std::move(request);
  } catch (const online::InvalidInput& e) {
    return {e.field(), e.what()};
  }
  return {};
}

}  // namespace

GoalRefusal GraspSequencer::placeAtLastPutDown(GraspGoal& goal) const {
  if (!last_put_down_)
    return {kField, std::string(kField) + ": graspd knows no put-down of an object since it started, or a later grasp touched it: give the pose in the goal"};
  const RestingObject& rest = *last_put_down_;
  const config::ObjectRequest& declared = goal.request->object;
  if (!sameObject(declared.dimensions, rest.dimensions))
    return {kField, std::string(kField) + ": the last object put down (goal \"" + rest.goal_id + "\", a " +
                        describe(rest.dimensions) + ") is not this goal's " + describe(declared.dimensions)};
  return relocate(goal, rest.pose);
}

GoalRefusal GraspSequencer::placeAtObserved(GraspGoal& goal, std::string& note) const {
  if (!goal.observed) return {kField, std::string(kField) + ": the goal asks for graspd/object_pose but carries no sample of it"};
  const ObservedObject& seen = *goal.observed;
  const config::ObjectRequest& declared = goal.request->object;
  if (!sameObject(declared.dimensions, seen.dimensions, kObservedDimensionTolerance))
    return {kField, std::string(kField) + ": \"" + seen.source + "\" sees a " + describe(seen.dimensions) +
                        ", not this goal's " + describe(declared.dimensions) + " (within 1 mm)"};
  const PoseError off = poseError(seen.pose, declared.pose);
  if (GoalRefusal refused = relocate(goal, seen.pose); !refused.empty()) return refused;
  char text[240];
  std::snprintf(text, sizeof text,
                "object pose from graspd/object_pose (\"%.64s\", %.0f ms old): (%.4f, %.4f, %.4f) m, %.1f mm and %.1f° from the goal's",
                seen.source.c_str(), seen.age * 1e3, seen.pose.translation().x(), seen.pose.translation().y(),
                seen.pose.translation().z(), off.position * 1e3, off.angle * online::kDegreesPerRadian);
  note = text;
  return {};
}

}  // namespace graspd::sequencer
