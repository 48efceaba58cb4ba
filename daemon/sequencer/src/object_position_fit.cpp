// The object's position from the measured contacts; see object_position_fit.hpp.
#include "sequencer/object_position_fit.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace graspd::sequencer {

namespace {

// RMS and largest distance of the contacts to the surface.
std::pair<double, double> offSurface(const planner::ObjectShape& shape, const Eigen::Isometry3d& object_in_hand,
                                     const std::vector<Eigen::Vector3d>& contacts) {
  double sum = 0.0, worst = 0.0;
  for (const Eigen::Vector3d& p : contacts) {
    const double d = shape.signedDistance(object_in_hand.inverse() * p);
    sum += d * d;
    worst = std::max(worst, std::abs(d));
  }
  return {contacts.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(contacts.size())), worst};
}

}  // namespace

PositionFit fitObjectPosition(const planner::ObjectShape& shape, const Eigen::Isometry3d& object_in_hand,
                              const std::vector<Eigen::Vector3d>& contacts, const PositionFitSettings& s) {
  PositionFit fit;
  fit.object_in_hand = object_in_hand;
  std::tie(fit.rms_before, fit.worst_after) = offSurface(shape, object_in_hand, contacts);
  fit.rms_after = fit.rms_before;
  if (contacts.empty()) return fit;
  const Eigen::Matrix3d r = object_in_hand.linear();
  Eigen::Vector3d t = object_in_hand.translation();
  for (int it = 0; it < s.iterations; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : contacts) {
      const Eigen::Vector3d in_object = r.transpose() * (p - t);
      const double residual = shape.signedDistance(in_object);
      const Eigen::Vector3d row = -(r * shape.outwardNormal(in_object));  // ∂sd/∂t
      jtj += row * row.transpose();
      jtr += row * residual;
    }
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(jtj, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
    const Eigen::Vector3d step = -(jtj + s.damping * std::max(largest, 1e-12) * Eigen::Matrix3d::Identity()).ldlt().solve(jtr);
    t += step;
    if (step.norm() < s.step_tolerance) {
      fit.converged = true;
      break;
    }
  }
  fit.shift = (t - object_in_hand.translation()).norm();
  Eigen::Isometry3d fitted = object_in_hand;
  fitted.translation() = t;
  const auto [fitted_rms, fitted_worst] = offSurface(shape, fitted, contacts);
  fit.fitted_rms = fitted_rms;
  if (!fit.converged || fit.shift > s.max_shift || fitted_rms > s.max_rms) {
    fit.converged = false;
    return fit;
  }
  fit.object_in_hand = fitted;
  fit.rms_after = fitted_rms;
  fit.worst_after = fitted_worst;
  return fit;
}

}  // namespace graspd::sequencer
