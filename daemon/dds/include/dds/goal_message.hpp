// GoalMessage: a graspd::GraspGoal (graspd.idl) to and from the plan-request document of
// `graspctl plan` (docs/graspctl-plan.md), the one format graspd's goal intake validates.
//
//   DDS → graspd: requestDocument() writes what the goal says in request keys, with graspd's hand
//     and workspace (a goal cannot move the limits); parsePlanRequest then validates it as it
//     validates every request. Here only what JSON cannot carry is checked: enum values outside
//     their range, the number of dimensions, non-finite numbers — each named by its IDL field.
//   graspctl → DDS: graspGoal() reads a request document into a goal. Keys a GraspGoal has no
//     field for are refused by name unless they hold graspd's own default (so the seed's request
//     files go through unchanged); `workspace` and `uncertainty.friction_reduction` are left
//     behind with a note (graspd's limits apply; k is for the robustness study only).
//
// Units as graspd.idl: SI, rad (the request's *_deg keys are degrees, converted here).
// Throws online::InvalidInput naming the field; never anything else.
#pragma once

#include <string>
#include <vector>

#include "config/daemon_config.hpp"
#include "config/json_fields.hpp"
#include "graspd.h"
#include "service/goal_intake.hpp"

namespace graspd::dds {

// The request document of a DDS goal, for graspd's hand file (absolute) and limits.
config::Json requestDocument(const graspd::GraspGoal& goal, const std::string& hand_path,
                             const config::LimitsConfig& limits);

// The goal as graspd's intake takes it (document, id, options; a supplied plan is converted and
// checked by plan_message.hpp's plannedGrasp).
service::GoalRequest goalRequest(const graspd::GraspGoal& goal, const config::DaemonConfig& config);

struct GoalFromRequest {
  graspd::GraspGoal goal;
  std::vector<std::string> notes;  // keys left behind, and why
};
// The goal for a request document (YAML or JSON, as read by config::readDocumentFile).
GoalFromRequest graspGoal(const config::Json& request, const std::string& goal_id);

}  // namespace graspd::dds
