// MessageBounds: the bound of every string and sequence graspd reads over DDS (graspd.idl's
// GraspGoal and GraspCommand; docs/dds.md, "Bounds"), checked by the adapter on each sample it
// takes before anything else looks at it, so an over-long or malformed message costs a few
// comparisons and is refused by its IDL field. The IDL keeps its unbounded types (clients
// already built against it still match); these bounds are the contract.
//
//   goal_id                                  ≤ 128 bytes of printable UTF-8, not empty
//   object_spec.dimensions                   ≤ 3 (the IDL's own bound)
//   task.gravity_states, task.rotation_angles ≤ 64 task states
//   options.plan.goal_id, .failure           ≤ 128, ≤ 1024 bytes
//   options.plan.joint_angles                ≤ 64
//   options.plan.contacts                    ≤ 8, each finger name ≤ 32 bytes, deviated ≤ 64
//   GraspCommand.goal_id                     ≤ 128 bytes of printable UTF-8 (empty: the goal that runs)
//
// Beside the sizes, what no sane goal holds: a non-unit object quaternion (|‖q‖ − 1| > 1e-6)
// and an object mass outside (0, limits.object_mass].
// Adapter thread; throws online::InvalidInput naming the IDL field, nothing else.
#pragma once

#include <cstddef>
#include <string>

#include "config/daemon_config.hpp"
#include "graspd.h"

namespace graspd::dds {

struct MessageBounds {
  static constexpr std::size_t kIdBytes = 128;
  static constexpr std::size_t kTaskStates = 64;
  static constexpr std::size_t kPlanJoints = 64;
  static constexpr std::size_t kPlanContacts = 8;
  static constexpr std::size_t kFingerNameBytes = 32;
  static constexpr std::size_t kDeviatedPoints = 64;
  static constexpr std::size_t kFailureBytes = 1024;
  static constexpr double kUnitTolerance = 1e-6;
};

// An id as the bounds say (field names it); `allow_empty` for a command's goal_id.
void checkId(const std::string& id, const std::string& field, bool allow_empty);

void checkGoalBounds(const graspd::GraspGoal& goal, const config::LimitsConfig& limits);
void checkCommandBounds(const graspd::GraspCommand& command);

// A field of the plan-request document graspd builds from a goal, by the goal's IDL name
// ("task.mass" → "object_spec.mass", "task.rotation_deg[2]" → "task.rotation_angles[2]"), so that a
// refusal names what the sender wrote.
std::string idlField(const std::string& request_field);
// A refusal's message ("task.mass: expected …") with its leading field under the IDL's name.
std::string idlMessage(const std::string& request_field, const std::string& message);

// A reason or cause graspd writes (GraspRefusal.reason, GraspResult.cause) within
// kFailureBytes: as it is when it fits, else cut, escaped and its length said
// (logging::printable), escapes and the length included in the bound. Never throws.
std::string boundedFailure(const std::string& text);

}  // namespace graspd::dds
