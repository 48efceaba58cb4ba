// Tactile centroid to fingertip node (seed eq. 6.1/7.8), tabulated.
#include "planner_online/fingertip_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

void validateFingertipCloud(const FingertipCloud& cloud) {
  if (cloud.nodes.cols() == 0 || !cloud.nodes.allFinite()) {
    throw InvalidInput("fingertip_cloud.nodes", "must be a non-empty list of finite [x, y, z] (m)");
  }
  for (int k = 0; k < 4; ++k) {
    if (cloud.corner_nodes[k] < 0 || cloud.corner_nodes[k] >= cloud.nodes.cols()) {
      throw InvalidInput("fingertip_cloud.corner_nodes[" + std::to_string(k) + "]",
                         "must index a node (0 … " + std::to_string(cloud.nodes.cols() - 1) + ")");
    }
  }
}

Vector3 padNormalAt(const FingertipCloud& cloud, const Vector3& tip) {
  std::vector<Vector3> near;
  for (Eigen::Index k = 0; k < cloud.nodes.cols(); ++k)
    if ((cloud.nodes.col(k) - tip).norm() < kPadNormalRadius) near.emplace_back(cloud.nodes.col(k));
  if (near.size() < 3) return Vector3::Zero();
  Vector3 mean = Vector3::Zero();
  for (const Vector3& p : near) mean += p / static_cast<double>(near.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vector3& p : near) scatter += (p - mean) * (p - mean).transpose();
  const Vector3 n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  const Vector3 pad_centroid = cloud.nodes.rowwise().mean();
  return n.dot(tip - pad_centroid) < 0.0 ? Vector3(-n) : n;
}

int nearestNodeByDistances(const FingertipCloud& cloud, const Eigen::Vector2d& c) {
  double array_dist[4];
  for (int k = 0; k < 4; ++k) array_dist[k] = (c - cloud.corner_array[k]).norm();
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int n = 0; n < cloud.nodes.cols(); ++n) {
    double cost = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double d =
          (cloud.nodes.col(n) - cloud.nodes.col(cloud.corner_nodes[k])).norm() - array_dist[k];
      cost += d * d;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = n;
    }
  }
  return best;
}

FingertipMap::FingertipMap(FingertipCloud cloud, double cell)
    : cloud_(std::move(cloud)), cell_(cell) {
  validateFingertipCloud(cloud_);
  if (!(cell_ > 0.0)) throw InvalidInput("cell", "must be > 0 (m)");
  Eigen::Vector2d lo = cloud_.corner_array[0], hi = cloud_.corner_array[0];
  for (const auto& a : cloud_.corner_array) {
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
  }
  origin_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)));
  table_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d centre = origin_ + cell_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
      table_[static_cast<std::size_t>(iy) * nx_ + ix] = nearestNodeByDistances(cloud_, centre);
    }
  }
}

namespace {
int cellIndex(double value, double origin, double cell, int count) {
  const int i = static_cast<int>(std::floor((value - origin) / cell));
  return std::clamp(i, 0, count - 1);
}
}  // namespace

int FingertipMap::nodeFor(double x, double y) const noexcept {
  const int ix = cellIndex(x, origin_.x(), cell_, nx_);
  const int iy = cellIndex(y, origin_.y(), cell_, ny_);
  return table_[static_cast<std::size_t>(iy) * nx_ + ix];
}

Eigen::Vector2d FingertipMap::cellCentre(double x, double y) const noexcept {
  const int ix = cellIndex(x, origin_.x(), cell_, nx_);
  const int iy = cellIndex(y, origin_.y(), cell_, ny_);
  return origin_ + cell_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

Vector3 contactPointInHand(const FingerKinematics& finger, const FingertipMap& map, double x,
                           double y) noexcept {
  const int last = static_cast<int>(finger.model().rows.size()) - 1;
  return finger.point(last, map.nodePosition(map.nodeFor(x, y)));
}

}  // namespace graspd::online
