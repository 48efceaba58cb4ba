// Flexible-joint command law; see flexible_joint_law.hpp.
#include "planner_online/flexible_joint_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

namespace {

JointLayout layoutOf(const std::vector<FingerKinematics>& fingers) {
  std::vector<int> counts;
  for (const FingerKinematics& f : fingers) counts.push_back(f.actuatedCount());
  return JointLayout(counts, "fingers");
}

bool allFinite(std::span<const double> values) noexcept {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

FlexibleJointLaw::FlexibleJointLaw(std::vector<FingerKinematics> fingers,
                                   std::vector<Eigen::VectorXd> stiffness)
    : fingers_(std::move(fingers)), stiffness_(std::move(stiffness)), layout_(layoutOf(fingers_)) {
  if (fingers_.size() != stiffness_.size())
    throw InvalidInput("stiffness", "needs one stiffness vector per finger (" +
                                        std::to_string(fingers_.size()) + ")");
  int widest = 0;
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    const int n = fingers_[i].actuatedCount();
    const std::string field = "stiffness[" + std::to_string(i) + "]";
    if (stiffness_[i].size() != n)
      throw InvalidInput(field, "needs one value per actuated joint (" + std::to_string(n) + ")");
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!std::isfinite(stiffness_[i][k]) || !(stiffness_[i][k] > 0.0))
        throw InvalidInput(field, "must be finite and > 0 (N·m/rad)");
    }
    widest = std::max(widest, n);
  }
  jacobian_.resize(3, widest);
  gravity_torque_.resize(widest);
}

CycleStatus FlexibleJointLaw::compute(std::span<const double> q, std::span<const Vector3> forces,
                                      const Vector3& gravity, std::span<double> theta,
                                      std::span<double> torques) noexcept {
  const auto joints = static_cast<std::size_t>(jointCount());
  if (q.size() != joints || theta.size() != joints ||
      forces.size() != static_cast<std::size_t>(fingerCount()) ||
      (!torques.empty() && torques.size() != joints))
    return CycleStatus::WrongSize;
  if (!allFinite(q) || !gravity.allFinite() ||
      !std::all_of(forces.begin(), forces.end(), [](const Vector3& f) { return f.allFinite(); }))
    return CycleStatus::NonFiniteInput;

  for (int i = 0; i < fingerCount(); ++i) {
    FingerKinematics& finger = fingers_[static_cast<std::size_t>(i)];
    const int n = layout_.jointsOf(i);
    const auto q_finger = layout_.fingerSlice(q, i);
    if (finger.update(q_finger) != CycleStatus::Ok) return CycleStatus::WrongSize;
    auto j = jacobian_.leftCols(n);
    finger.tipJacobian(j);
    auto g = gravity_torque_.head(n);
    finger.gravityTorques(gravity, g);
    const auto theta_finger = layout_.fingerSlice(theta, i);
    const Eigen::VectorXd& k = stiffness_[static_cast<std::size_t>(i)];
    for (int a = 0; a < n; ++a) {
      const double tau = g[a] + j.col(a).dot(forces[static_cast<std::size_t>(i)]);
      theta_finger[a] = q_finger[a] + tau / k[a];
      if (!torques.empty()) layout_.fingerSlice(torques, i)[a] = tau;
    }
  }
  return CycleStatus::Ok;
}

}  // namespace graspd::online
