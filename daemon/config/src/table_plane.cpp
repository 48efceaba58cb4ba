// The table in the object frame (see the header).
#include "config/table_plane.hpp"

#include <cmath>
#include <cstdio>

#include "planner_online/invalid_input.hpp"

namespace graspd::config {

double depthBelowTable(const ObjectRequest& object, double table_height) {
  // The lowest surface point by the shape's own parametrisation: 128 × 128 samples leave a
  // curved surface's minimum within (1 − cos(π/128))·r of the true one (3 µm for 2.25 cm).
  double lowest = HUGE_VAL;
  constexpr int kSamples = 128;
  for (int i = 0; i <= kSamples; ++i)
    for (int j = 0; j <= kSamples; ++j) {
      const planner::Vector3 p = object.model->surfacePoint(static_cast<double>(i) / kSamples, static_cast<double>(j) / kSamples);
      lowest = std::min(lowest, (object.pose * p).z());
    }
  return table_height - lowest;
}

planner::SupportPlane tablePlane(const ObjectRequest& object, double table_height, double clearance,
                                 const std::string& field) {
  if (!std::isfinite(table_height)) throw online::InvalidInput(field, "must be a finite height (m, world z)");
  if (!(clearance >= 0.0 && clearance <= 0.05)) throw online::InvalidInput(field, "clearance must be 0 … 0.05 m");
  const double depth = depthBelowTable(object, table_height);
  if (depth > 1e-3) {
    char text[160];
    std::snprintf(text, sizeof text, "the object reaches %.1f mm below the table: it cannot rest on it (a wrong height or pose)",
                  depth * 1e3);
    throw online::InvalidInput(field, text);
  }
  planner::SupportPlane plane;
  plane.normal = object.pose.linear().transpose() * planner::Vector3::UnitZ();
  plane.offset = table_height - object.pose.translation().z();
  plane.clearance = clearance;
  return plane;
}

}  // namespace graspd::config
