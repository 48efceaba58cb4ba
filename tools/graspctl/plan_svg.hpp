// The SVG figure of a plan (`graspctl plan --svg FILE`): three orthographic views in the object
// frame {O} — top (x–y), front (x–z), side (y–z) — of the object outline, the hand's palm and
// finger links, the contacts, their deviated points and the independent contact regions
// (ICR with Q_r = Q_s/2, seed ch. 4) around them, with a legend; sized to be read unzoomed,
// like the seed's Figs. 5.2 and 7.5.
#pragma once

#include <iosfwd>

#include "plan_command.hpp"

namespace graspd::graspctl {

void writePlanSvg(const config::PlanRequest& request, const PlannedGrasp& plan, std::ostream& out);

}  // namespace graspd::graspctl
