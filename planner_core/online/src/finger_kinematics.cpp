// Modified-DH finger chains; see finger_kinematics.hpp.
#include "planner_online/finger_kinematics.hpp"

#include <cmath>
#include <string>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

FingerKinematics::FingerKinematics(FingerModel model) : model_(std::move(model)) {
  if (model_.rows.empty() || static_cast<int>(model_.rows.size()) > kMaxRows)
    throw InvalidInput("rows", "needs 1 … " + std::to_string(kMaxRows) + " DH rows, got " +
                                   std::to_string(model_.rows.size()));
  if (model_.actuated_count < 0 || model_.actuated_count > kMaxActuated)
    throw InvalidInput("actuated_count", "must be 0 … " + std::to_string(kMaxActuated) + ", got " +
                                             std::to_string(model_.actuated_count));
  for (std::size_t i = 0; i < model_.rows.size(); ++i) {
    if (model_.rows[i].source >= model_.actuated_count)
      throw InvalidInput("rows[" + std::to_string(i) + "].source",
                         "must be an actuated joint (< " + std::to_string(model_.actuated_count) +
                             ") or −1 for a fixed row");
  }
  for (auto& f : frames_) f.setIdentity();
}

CycleStatus FingerKinematics::update(std::span<const double> q) noexcept {
  if (q.size() != static_cast<std::size_t>(model_.actuated_count)) return CycleStatus::WrongSize;
  Eigen::Isometry3d t = model_.base;
  for (std::size_t i = 0; i < model_.rows.size(); ++i) {
    const DhRow& r = model_.rows[i];
    const double theta = r.theta + (r.source >= 0 ? r.ratio * q[r.source] : 0.0);
    t = t * Eigen::AngleAxisd(r.alpha, Vector3::UnitX()) * Eigen::Translation3d(r.a, 0.0, 0.0) *
        Eigen::AngleAxisd(theta, Vector3::UnitZ()) * Eigen::Translation3d(0.0, 0.0, r.d);
    frames_[i] = t;
  }
  return CycleStatus::Ok;
}

void FingerKinematics::pointJacobian(int row, const Vector3& p,
                                     Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept {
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

void FingerKinematics::tipJacobian(Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept {
  const int last = static_cast<int>(model_.rows.size()) - 1;
  pointJacobian(last, tipPosition(), out);
}

void FingerKinematics::gravityTorques(const Vector3& gravity,
                                      Eigen::Ref<Eigen::VectorXd> out) const noexcept {
  // V = −Σ m gᵀ p(q)  ⇒  ∂V/∂q = −Σ m J_pᵀ g.
  out.setZero();
  Eigen::Matrix<double, 3, kMaxActuated> j;
  for (const LinkMass& link : model_.masses) {
    auto block = j.leftCols(model_.actuated_count);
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

void updateChecked(FingerKinematics& chain, const Eigen::VectorXd& q, const std::string& field) {
  const std::span<const double> joints(q.data(), static_cast<std::size_t>(q.size()));
  if (chain.update(joints) != CycleStatus::Ok)
    throw InvalidInput(field, "needs " + std::to_string(chain.actuatedCount()) +
                                  " joint angles (rad), got " + std::to_string(q.size()));
}

Vector3 gravityInHand(const Eigen::Quaterniond& hand_in_world,
                      const Vector3& world_gravity) noexcept {
  return hand_in_world.normalized().conjugate() * world_gravity;
}

}  // namespace graspd::online
