// Flexible-joint command law; see flexible_joint_law.hpp.
#include "planner_core/flexible_joint_law.hpp"

#include <cmath>

#include "planner_core/invalid_input.hpp"

namespace graspd::planner {

FlexibleJointLaw::FlexibleJointLaw(std::vector<FingerKinematics> fingers,
                                   std::vector<Eigen::VectorXd> stiffness)
    : fingers_(std::move(fingers)), stiffness_(std::move(stiffness)) {
  if (fingers_.size() != stiffness_.size())
    throw InvalidInput("stiffness", "needs one stiffness vector per finger");
  int widest = 0;
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    const int n = fingers_[i].actuated();
    const std::string field = "stiffness[" + std::to_string(i) + "]";
    if (stiffness_[i].size() != n)
      throw InvalidInput(field, "needs one value per actuated joint (" + std::to_string(n) + ")");
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!std::isfinite(stiffness_[i][k]) || !(stiffness_[i][k] > 0.0))
        throw InvalidInput(field, "must be finite and > 0 (N·m/rad)");
    }
    joints_ += n;
    widest = std::max(widest, n);
  }
  jacobian_.resize(3, widest);
  gravity_torque_.resize(widest);
}

FlexibleJointLaw::Status FlexibleJointLaw::compute(const double* q, const Vector3* forces,
                                                   const Vector3& gravity, double* theta,
                                                   double* torques) noexcept {
  for (int j = 0; j < joints_; ++j) {
    if (!std::isfinite(q[j])) return Status::NonFiniteInput;
  }
  for (int i = 0; i < fingerCount(); ++i) {
    if (!forces[i].allFinite()) return Status::NonFiniteInput;
  }
  if (!gravity.allFinite()) return Status::NonFiniteInput;

  int offset = 0;
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    FingerKinematics& finger = fingers_[i];
    const int n = finger.actuated();
    finger.update(q + offset);
    auto j = jacobian_.leftCols(n);
    finger.tipJacobian(j);
    auto g = gravity_torque_.head(n);
    finger.gravityTorques(gravity, g);
    for (int k = 0; k < n; ++k) {
      const double tau = g[k] + j.col(k).dot(forces[i]);
      theta[offset + k] = q[offset + k] + tau / stiffness_[i][k];
      if (torques) torques[offset + k] = tau;
    }
    offset += n;
  }
  return Status::Ok;
}

}  // namespace graspd::planner
