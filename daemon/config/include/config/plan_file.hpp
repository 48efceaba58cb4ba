// The plan file `graspctl plan` writes (docs/graspctl-plan.md, its JSON), read back into the
// PlannedGrasp a goal can carry: a plan made once, offline, executed by `graspctl goal --plan`
// without planning again, and the stored reference plans the tests execute.
//
// Read: the joint angles (degrees, per finger and joint name, the file's edge), the wrist pose,
// each finger's contact, normal and deviated points, and the figures of merit. Checked against
// the request it is executed for: feasible; made for the same object (shape, dimensions within
// 1e-9 m, pose within 1e-9 m and 1e-9 rad); the request's hand (its fingers and joints by name,
// in order); a unit quaternion (|‖q‖ − 1| ≤ 1e-6); finite numbers; at most 64 deviated points a
// contact. Whether the posture is reachable and its contacts lie on the fingertips is the goal
// intake's check, as for every supplied plan (dds/plan_message.hpp).
//
// Frames and units: {W}, m, rad inside (the file's angles are degrees). Throws
// online::InvalidInput naming the file's field.
#pragma once

#include "config/json_fields.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"

namespace graspd::config {

PlannedGrasp plannedGraspFromFile(const Json& plan, const PlanRequest& request);

}  // namespace graspd::config
