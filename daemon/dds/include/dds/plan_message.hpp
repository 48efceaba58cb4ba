// PlanMessage: the planner's answer (config::PlannedGrasp) as a graspd::GraspPlan, and a
// GraspPlan supplied with a goal back into the PlannedGrasp graspd executes.
//
// Frames and units as graspd.idl: {W} for the wrist pose and contacts, rad, m, s. Joint angles in
// the hand model's order. margin is D′, or for a task the smallest task margin (the planner's
// StageResult::d_prime either way).
//
// A supplied plan is checked before graspd moves anything: it says feasible, it has one angle per
// joint inside the joint limits and one contact per finger in the hand's order, every number is
// finite and the orientation a unit quaternion. Throws online::InvalidInput naming the field
// ("options.plan.joint_angles[3]", …). Nothing else — the approach, the workspace and the
// contacts the fingers really find — is taken on trust either: the sequencer checks them as it
// does for its own plans.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "config/planned_grasp.hpp"
#include "graspd.h"
#include "planner_online/hand_model.hpp"
#include "worker/grasp_worker.hpp"

namespace graspd::dds {

graspd::GraspPlan planMessage(const std::string& goal_id, const worker::PlanAnswer& answer,
                              const online::HandModel& hand);

// The supplied plan for the goal's object at object_in_world; fingertips more than 2 mm from the
// plan's contacts at its joint angles and wrist pose are refused.
std::shared_ptr<const config::PlannedGrasp> plannedGrasp(const graspd::GraspPlan& plan, const online::HandModel& hand,
                                                         const Eigen::Isometry3d& object_in_world);

// The plan as graspctl draws and tabulates it (no checks; nullopt when it has no posture, as
// for a planner that failed).
std::optional<config::PlannedGrasp> plannedGraspForDisplay(const graspd::GraspPlan& plan, const online::HandModel& hand,
                                                           const Eigen::Isometry3d& object_in_world);

// A pose of the message (field names it in errors; the quaternion must be unit to 1e-6).
Eigen::Isometry3d isometry(const graspd::Pose3& pose, const std::string& field);

}  // namespace graspd::dds
