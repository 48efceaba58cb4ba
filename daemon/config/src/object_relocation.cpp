// A goal's request and plan moved to where the object is; see object_relocation.hpp.
#include "config/object_relocation.hpp"

#include <cmath>
#include <cstdio>

#include "config/table_plane.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::config {

PlanRequest relocatedRequest(const PlanRequest& request, const Eigen::Isometry3d& object_in_world,
                             const std::string& field) {
  PlanRequest moved = request;
  moved.object.pose = object_in_world;
  if (moved.table_height)
    moved.settings.problem.support = tablePlane(moved.object, *moved.table_height, moved.table_clearance, field);
  checkObjectInReach(moved, field);
  return moved;
}

PlannedGrasp relocatedPlan(const PlannedGrasp& plan, const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                           const std::string& field, const RelocationLimits& limits) {
  // The world's vertical seen from the object, before and after: the same for a slide or a turn
  // about the vertical, different for a tilt.
  const Eigen::Vector3d up_before = from.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_after = to.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double tilt = std::atan2(up_before.cross(up_after).norm(), up_before.dot(up_after));
  const double rise = to.translation().z() - from.translation().z();
  char text[200];
  if (tilt > limits.max_tilt) {
    std::snprintf(text, sizeof text, "the object rests tilted by %.1f° from the pose the plan was made for (at most %.1f°): plan the goal instead",
                  tilt * online::kDegreesPerRadian, limits.max_tilt * online::kDegreesPerRadian);
    throw online::InvalidInput(field, text);
  }
  if (std::abs(rise) > limits.max_height_change) {
    std::snprintf(text, sizeof text, "the object rests %.1f mm %s than the pose the plan was made for (at most %.1f mm): plan the goal instead",
                  std::abs(rise) * 1e3, rise > 0.0 ? "higher" : "lower", limits.max_height_change * 1e3);
    throw online::InvalidInput(field, text);
  }
  const Eigen::Isometry3d move = to * from.inverse();
  PlannedGrasp moved = plan;
  moved.wrist_in_world = move * plan.wrist_in_world;
  moved.contacts = move * plan.contacts;
  moved.normals = move.linear() * plan.normals;
  for (planner::Matrix3X& points : moved.deviated) points = move * points;
  return moved;
}

}  // namespace graspd::config
