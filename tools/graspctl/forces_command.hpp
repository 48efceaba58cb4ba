// `graspctl forces`: one JSON robust-force problem in, one JSON answer out.
// The document format is specified in docs/graspctl-forces.md.
#pragma once

#include <iosfwd>

#include "json_fields.hpp"
#include "planner_core/robust_force_problem.hpp"

namespace graspd::graspctl {

// Parses a problem document (throws planner::InvalidInput naming the field).
planner::RobustForceProblem parseForcesRequest(const Json& document);

// Reads a document from `in`, writes the answer to `out`, or one line to `err`.
// Returns 0 when solved (feasible or not: infeasibility is an answer), 1 on bad input.
int runForces(std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
