// Modified-DH finger chains; see finger_kinematics.hpp.
#include "planner_core/finger_kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace graspd::planner {

FingerKinematics::FingerKinematics(FingerModel model) : model_(std::move(model)) {
  if (model_.rows.empty() || static_cast<int>(model_.rows.size()) > kMaxRows ||
      model_.actuated > kMaxActuated) {
    throw std::invalid_argument("FingerKinematics: 1 to 8 DH rows and at most 4 actuated joints");
  }
  for (auto& f : frames_) f.setIdentity();
}

void FingerKinematics::update(const double* q) {
  Eigen::Isometry3d t = model_.base;
  for (std::size_t i = 0; i < model_.rows.size(); ++i) {
    const DhRow& r = model_.rows[i];
    const double theta = r.theta + (r.source >= 0 ? r.ratio * q[r.source] : 0.0);
    t = t * Eigen::AngleAxisd(r.alpha, Vector3::UnitX()) * Eigen::Translation3d(r.a, 0.0, 0.0) *
        Eigen::AngleAxisd(theta, Vector3::UnitZ()) * Eigen::Translation3d(0.0, 0.0, r.d);
    frames_[i] = t;
  }
}

void FingerKinematics::pointJacobian(int row, const Vector3& p,
                                     Eigen::Ref<Eigen::Matrix3Xd> out) const {
  out.setZero();
  // In modified DH the joint of row i turns about the z axis of the frame after row i.
  for (int i = 0; i <= row; ++i) {
    const DhRow& r = model_.rows[i];
    if (r.source < 0) continue;
    const Vector3 axis = frames_[i].linear().col(2);
    const Vector3 origin = frames_[i].translation();
    out.col(r.source) += r.ratio * axis.cross(p - origin);
  }
}

void FingerKinematics::tipJacobian(Eigen::Ref<Eigen::Matrix3Xd> out) const {
  const int last = static_cast<int>(model_.rows.size()) - 1;
  pointJacobian(last, tipPosition(), out);
}

void FingerKinematics::gravityTorques(const Vector3& gravity,
                                      Eigen::Ref<Eigen::VectorXd> out) const {
  // V = −Σ m gᵀ p(q)  ⇒  ∂V/∂q = −Σ m J_pᵀ g.
  out.setZero();
  Eigen::Matrix<double, 3, kMaxActuated> j;
  for (const LinkMass& link : model_.masses) {
    auto block = j.leftCols(model_.actuated);
    pointJacobian(link.row, point(link.row, link.center), block);
    out -= link.mass * block.transpose() * gravity;
  }
}

double FingerKinematics::potentialEnergy(const Vector3& gravity) const {
  double v = 0.0;
  for (const LinkMass& link : model_.masses)
    v -= link.mass * gravity.dot(point(link.row, link.center));
  return v;
}

Vector3 gravityInHand(const Eigen::Quaterniond& hand_in_world, const Vector3& world_gravity) {
  return hand_in_world.normalized().conjugate() * world_gravity;
}

}  // namespace graspd::planner
