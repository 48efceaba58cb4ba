// The verdicts of the plan search (internal to planner, posture/): how stage results rank, when
// a posture meets everything, and which constraint family a failed posture breaks, in words.
#pragma once

#include <string>
#include <utility>

#include "planner/posture_optimizer.hpp"

namespace graspd::planner {

// Ranks stage-1 results: hand constraints first, then force closure, then the smaller d_Q.
bool better(const StageResult& a, const StageResult& b);
// Ranks what a failed search reached: hand constraints, force closure, then the larger margin.
bool closerToFeasible(const StageResult& a, const StageResult& b);
// Hand constraints, force closure and D′ > 0 (or the task) all hold.
bool meetsEverything(const StageResult& s);
// The family that fails at `s` and a line that says by how much; `tolerance` is the RHC's
// (m, rad), `joint_limit_tolerance` the joints' (rad).
std::pair<ConstraintFamily, std::string> failureAt(const StageResult& s, double tolerance,
                                                   double joint_limit_tolerance, bool task);

}  // namespace graspd::planner
