// The robust force problem as a JSON document (the format of `graspctl forces`, specified in
// docs/graspctl-forces.md): read with full validation, and written back so that a problem the
// daemon solved — or failed to — can be replayed offline with `graspctl forces`.
//
// Frames and units as in the document: positions in the problem's frame (graspd writes {H}), m;
// normals into the object; Jacobians m per rad; torque limits N·m; wrenches N, N·m about the
// centre of mass.
#pragma once

#include "config/json_fields.hpp"
#include "planner_online/robust_force_problem.hpp"

namespace graspd::config {

// Parses and validates a problem document (throws online::InvalidInput naming the field).
online::RobustForceProblem parseForceProblem(const Json& document);

// The document of `problem`; parseForceProblem(forceProblemJson(p)) gives p back.
Json forceProblemJson(const online::RobustForceProblem& problem);

}  // namespace graspd::config
