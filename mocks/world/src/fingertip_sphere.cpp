// The fingertip's contact sphere (see the header).
#include "mocks/fingertip_sphere.hpp"

#include <Eigen/Eigenvalues>

namespace graspd::mocks {

namespace {

Vector3 padNormal(const std::optional<online::FingertipCloud>& cloud, const Vector3& tip) {
  if (!cloud) return Vector3::Zero();
  Vector3 mean = Vector3::Zero();
  std::vector<Vector3> near;
  for (Eigen::Index k = 0; k < cloud->nodes.cols(); ++k)
    if ((cloud->nodes.col(k) - tip).norm() < 0.003) near.emplace_back(cloud->nodes.col(k));
  if (near.size() < 3) return Vector3::Zero();
  for (const Vector3& p : near) mean += p / static_cast<double>(near.size());
  const Vector3 pad_centroid = cloud->nodes.rowwise().mean();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vector3& p : near) scatter += (p - mean) * (p - mean).transpose();
  Vector3 n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  return n.dot(tip - pad_centroid) < 0.0 ? Vector3(-n) : n;
}

}  // namespace

Vector3 fingertipSphereCentre(const config::HandConfig& hand, int finger, double contact_radius) {
  const Vector3& tip = hand.model.fingers[static_cast<std::size_t>(finger)].tip;
  return tip - contact_radius * padNormal(hand.fingertip_cloud, tip);
}

}  // namespace graspd::mocks
