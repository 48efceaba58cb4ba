// The table an object rests on, as the planner sees it: a horizontal plane of the world at
// `workspace.table_height` (a plan request's key; graspd's `limits.workspace.table_height` for
// goals that do not say), turned into the object frame {O} where the posture problem lives:
//     z_W(x) = e_zᵀ(R_WO x + p_WO) = n·x + p_z,   n = R_WOᵀ e_z,
// so "clearance above the table" is n·x ≥ (table_height − p_z) + clearance.
//
// Frames and units: the world {W} z up, {O} the object's; m.
#pragma once

#include "config/plan_request.hpp"
#include "planner/posture_problem.hpp"

namespace graspd::config {

// Throws InvalidInput naming `field` when the object reaches more than 1 mm below the table
// (it cannot rest there: a wrong height or pose) or the values are not finite.
planner::SupportPlane tablePlane(const ObjectRequest& object, double table_height, double clearance,
                                 const std::string& field);

// How far below the table the object's lowest surface point lies, m (negative: above it).
double depthBelowTable(const ObjectRequest& object, double table_height);

}  // namespace graspd::config
