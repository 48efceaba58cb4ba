// A goal's request and plan moved to where the object really is. A goal is planned, or
// supplied with a plan, for the object at the pose it declares; when graspd knows better (the
// pose where it last put the object down), the same grasp problem holds at the new pose X′: the
// posture problem lives in the object frame {O}, so only what the world adds to it changes —
// the table's plane in {O} (table_plane.hpp) and the arm's reach — and a plan made for the old
// pose X moves rigidly with the object: every world quantity x ↦ T x, T = X′ X⁻¹ (normals by
// its rotation), while the posture in {O} stays what it was.
//
// Moved rigidly, a plan meets the table the same way only when the object rests on it the same
// way: X′ tilted from X, or higher or lower, would put the hand somewhere else relative to the
// table, so such a move is refused (plan the goal instead).
//
// Frames and units: {W} the world (z up), {O} the object's; m, rad. Supervisor thread; throws
// online::InvalidInput naming `field`.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"

namespace graspd::config {

struct RelocationLimits {
  // rad, 1°: the largest tilt of the object's vertical between X and X′ a plan may be moved by.
  double max_tilt = 0.01745;
  // m: the largest change of the object's height (a different table, or a stacked object).
  double max_height_change = 0.002;
};

// The request with {O} at `object_in_world`: the table plane re-derived at the request's table
// height and the reach checked again.
PlanRequest relocatedRequest(const PlanRequest& request, const Eigen::Isometry3d& object_in_world,
                             const std::string& field);

// The plan made for the object at `from`, moved with it to `to`.
PlannedGrasp relocatedPlan(const PlannedGrasp& plan, const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                           const std::string& field, const RelocationLimits& limits = {});

}  // namespace graspd::config
