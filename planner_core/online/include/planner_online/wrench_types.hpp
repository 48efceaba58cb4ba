// Eigen value types shared by planner_core.
//
// Units: SI everywhere (m, rad, N, N·m). A wrench is (force; torque) in the global frame {N};
// where a torque scale ρ (m) applies, the torque rows are divided by ρ so that force and torque
// rows are commensurate (both in N).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace graspd::online {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Cross-product matrix S(r): S(r) x = r × x (seed §2.2).
inline Matrix3 crossMatrix(const Vector3& r) {
  Matrix3 s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

}  // namespace graspd::online
