// `graspctl forces`: one JSON robust-force problem in, one JSON answer out.
// The document format is specified in docs/graspctl-forces.md.
#pragma once

#include <iosfwd>

#include "config/json_fields.hpp"
#include "planner_online/robust_force_problem.hpp"

namespace graspd::graspctl {

using config::Json;

enum class ForcesOutput { Json, Table };

// Reads a document from `in`, writes the answer to `out` (JSON, or with Table a human summary:
// per contact and joint the largest |τ| over the wrench set), or one line to `err`.
// Returns 0 when solved (feasible or not: infeasibility is an answer), 1 on bad input.
int runForces(std::istream& in, std::ostream& out, std::ostream& err,
              ForcesOutput format = ForcesOutput::Json);

}  // namespace graspd::graspctl
