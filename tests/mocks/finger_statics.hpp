// A finger pressed on a fixed sphere, for the worlds' tests: where the sphere sits, and the
// finger's statics by finite differences, independent of the simulations it checks — the 3 × 3
// Jacobian of a point fixed in the fingertip frame (central differences of its position) and the
// gravity torques ∂V/∂q (central differences of the potential energy), at the link angles q.
// Frames and units: the hand frame {H} (gravity given there), m, rad, N·m.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "planner_online/finger_kinematics.hpp"

namespace graspd::testing {

struct FingerStatics {
  Eigen::Matrix3d jacobian;         // ∂p/∂q of the point, {H}
  Eigen::Vector3d gravity_torque;   // ∂V/∂q
};

inline FingerStatics fingerStatics(online::FingerKinematics& chain, const Eigen::Vector3d& point_in_tip,
                                   const std::vector<double>& q, const Eigen::Vector3d& gravity) {
  const int tip_row = static_cast<int>(chain.model().rows.size()) - 1;
  FingerStatics s;
  for (int j = 0; j < 3; ++j) {
    auto plus = q, minus = q;
    plus[static_cast<std::size_t>(j)] += 1e-6;
    minus[static_cast<std::size_t>(j)] -= 1e-6;
    (void)chain.update(plus);
    const Eigen::Vector3d p_plus = chain.point(tip_row, point_in_tip);
    const double v_plus = chain.potentialEnergy(gravity);
    (void)chain.update(minus);
    s.jacobian.col(j) = (p_plus - chain.point(tip_row, point_in_tip)) / 2e-6;
    s.gravity_torque(j) = (v_plus - chain.potentialEnergy(gravity)) / 2e-6;
  }
  (void)chain.update(q);
  return s;
}

// Where a sphere of `radius` is just touched by the fingertip's contact sphere (centre
// `centre_in_tip`, radius `contact_radius`) at the link angles q_touch, placed along the way the
// fingertip moves as both flexions grow: its centre in {H}.
inline Eigen::Vector3d touchedSphereCentre(online::FingerKinematics& chain, const Eigen::Vector3d& centre_in_tip,
                                           const std::vector<double>& q_touch, double radius, double contact_radius) {
  const int tip_row = static_cast<int>(chain.model().rows.size()) - 1;
  (void)chain.update(q_touch);
  const Eigen::Vector3d tip = chain.point(tip_row, centre_in_tip);
  std::vector<double> q_more = q_touch;
  q_more[1] += 1e-3;
  q_more[2] += 1e-3;
  (void)chain.update(q_more);
  const Eigen::Vector3d motion = (chain.point(tip_row, centre_in_tip) - tip).normalized();
  return tip + motion * (radius + contact_radius);
}

}  // namespace graspd::testing
