// Hand posture kinematics in the object frame; see hand_posture.hpp.
#include "planner_online/hand_posture.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

Matrix3 rotationFromVector(const Vector3& r) {
  const double angle = r.norm();
  if (angle < 1e-300) return Matrix3::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Matrix3 rightJacobianSO3(const Vector3& r) {
  const double t = r.norm();
  const Matrix3 k = crossMatrix(r);
  // Series below 1e-4 rad keep full precision where the closed form cancels.
  const double a = t < 1e-4 ? 0.5 - t * t / 24.0 : (1.0 - std::cos(t)) / (t * t);
  const double b = t < 1e-4 ? 1.0 / 6.0 - t * t / 120.0 : (t - std::sin(t)) / (t * t * t);
  return Matrix3::Identity() - a * k + b * k * k;
}

Vector3 rotationVectorFrom(const Matrix3& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

HandPosture::HandPosture(HandModel hand) : hand_(std::move(hand)) {
  validateHandModel(hand_);
  joint_count_ = hand_.jointCount();
  for (const FingerModel& m : hand_.fingers) chains_.emplace_back(m);
  v_ = Eigen::VectorXd::Zero(variableCount());
}

void HandPosture::update(const Eigen::VectorXd& v) {
  if (v.size() != variableCount())
    throw InvalidInput("posture", "needs " + std::to_string(variableCount()) + " variables");
  v_ = v;
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const std::span<const double> q(v_.data() + hand_.jointOffset(f),
                                    static_cast<std::size_t>(chains_[f].actuatedCount()));
    // The span is cut to the chain's own count, so the chain cannot refuse it.
    if (chains_[f].update(q) != CycleStatus::Ok)
      throw InvalidInput("posture", "finger " + std::to_string(f) + " refused its joints");
  }
  translation_ = v_.segment<3>(joint_count_);
  const Vector3 r = v_.segment<3>(joint_count_ + 3);
  rotation_ = rotationFromVector(r);
  right_jacobian_ = rightJacobianSO3(r);
}

void HandPosture::addWristColumns(const Vector3& in_hand, PointJacobian& j) const {
  j.middleCols<3>(joint_count_) = Matrix3::Identity();
  j.middleCols<3>(joint_count_ + 3) = -rotation_ * crossMatrix(in_hand) * right_jacobian_;
}

PointJacobian HandPosture::attachedJacobian(int finger, int row, const Vector3& in_hand) const {
  const FingerKinematics& chain = chains_[finger];
  Eigen::Matrix3Xd local(3, chain.actuatedCount());
  chain.pointJacobian(row, in_hand, local);
  PointJacobian j = PointJacobian::Zero(3, variableCount());
  j.middleCols(hand_.jointOffset(finger), chain.actuatedCount()) = rotation_ * local;
  addWristColumns(in_hand, j);
  return j;
}

Vector3 HandPosture::tip(int finger) const {
  return rotation_ * chains_[finger].tipPosition() + translation_;
}

PointJacobian HandPosture::tipJacobian(int finger) const {
  const FingerKinematics& chain = chains_[finger];
  return attachedJacobian(finger, static_cast<int>(chain.model().rows.size()) - 1,
                          chain.tipPosition());
}

Eigen::Matrix3Xd HandPosture::fingerJacobianInObject(int finger) const {
  const FingerKinematics& chain = chains_[finger];
  Eigen::Matrix3Xd local(3, chain.actuatedCount());
  chain.tipJacobian(local);
  return rotation_ * local;
}

Vector3 HandPosture::linkPoint(int finger, int row, const Vector3& local) const {
  return rotation_ * chains_[finger].point(row, local) + translation_;
}

PointJacobian HandPosture::linkPointJacobian(int finger, int row, const Vector3& local) const {
  return attachedJacobian(finger, row, chains_[finger].point(row, local));
}

PointJacobian HandPosture::linkPointJacobianAt(int finger, int row, const Vector3& in_object) const {
  return attachedJacobian(finger, row, toHand(in_object));
}

Vector3 HandPosture::handPoint(const Vector3& in_hand) const {
  return rotation_ * in_hand + translation_;
}

Vector3 HandPosture::toHand(const Vector3& in_object) const {
  return rotation_.transpose() * (in_object - translation_);
}

PointJacobian HandPosture::handPointJacobian(const Vector3& in_hand) const {
  PointJacobian j = PointJacobian::Zero(3, variableCount());
  addWristColumns(in_hand, j);
  return j;
}

std::vector<Vector3> HandPosture::chainPoints(int finger) const {
  const FingerKinematics& chain = chains_[finger];
  std::vector<Vector3> points{rotation_ * chain.model().base.translation() + translation_};
  for (int row = 0; row < static_cast<int>(chain.model().rows.size()); ++row)
    points.push_back(rotation_ * chain.frame(row).translation() + translation_);
  points.push_back(tip(finger));
  return points;
}

}  // namespace graspd::online
