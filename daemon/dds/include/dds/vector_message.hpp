// Eigen vectors as graspd.idl's Vector3 (same frame and unit: the caller's).
#pragma once

#include <Eigen/Core>

#include "graspd.h"

namespace graspd::dds {

inline graspd::Vector3 vectorMessage(const Eigen::Vector3d& v) {
  graspd::Vector3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

}  // namespace graspd::dds
