// The fingers lifted off a set-down object along its normals; see lift_off.hpp.
#include "sequencer/lift_off.hpp"

#include <vector>

#include <Eigen/Cholesky>

#include "planner_online/finger_kinematics.hpp"

namespace graspd::sequencer {

namespace {

// One damped, weighted least-squares step Δq of the free joints toward the residual r: the
// tangential part of r weighs `tangential_weight` against the normal part (below 1, a finger its
// limits stop rises more and slides more). Joints a step would push past a limit are
// held there and the step is solved again without them (an active set, at most n rounds).
Eigen::VectorXd boundedStep(const Eigen::Matrix3Xd& jacobian, const Eigen::Vector3d& residual, const Eigen::Vector3d& normal,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                            const LiftOffSettings& settings) {
  const Eigen::Matrix3d along = normal * normal.transpose();
  const double w = settings.tangential_weight * settings.tangential_weight;
  const Eigen::Matrix3d weight = along + w * (Eigen::Matrix3d::Identity() - along);
  const Eigen::Index n = q.size();
  std::vector<bool> held(static_cast<std::size_t>(n), false);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(n);
  for (Eigen::Index round = 0; round <= n; ++round) {
    Eigen::Matrix3Xd j = jacobian;
    for (Eigen::Index k = 0; k < n; ++k)
      if (held[static_cast<std::size_t>(k)]) j.col(k).setZero();
    const Eigen::MatrixXd normal_matrix =
        j.transpose() * weight * j + settings.damping * settings.damping * Eigen::MatrixXd::Identity(n, n);
    step = normal_matrix.ldlt().solve(j.transpose() * weight * residual);
    bool changed = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (held[static_cast<std::size_t>(k)]) {
        step[k] = 0.0;
      } else if (q[k] + step[k] < lower[k] || q[k] + step[k] > upper[k]) {
        held[static_cast<std::size_t>(k)] = changed = true;
      }
    }
    if (!changed) break;
  }
  return (q + step).cwiseMax(lower).cwiseMin(upper) - q;
}

// Finger f's joints with its contact point moved toward `target` ({H}), within its limits.
Eigen::VectorXd reachPoint(online::FingerKinematics& chain, Eigen::VectorXd q, const FingerContact& contact,
                           const Eigen::Vector3d& target, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           const LiftOffSettings& settings) {
  const int last = static_cast<int>(chain.model().rows.size()) - 1;
  Eigen::Matrix3Xd jacobian(3, chain.actuatedCount());
  for (int k = 0; k < settings.iterations; ++k) {
    online::updateChecked(chain, q);
    const Eigen::Vector3d point = chain.point(last, contact.point_in_tip);
    const Eigen::Vector3d residual = target - point;
    if (residual.norm() < 1e-7) break;
    chain.pointJacobian(last, point, jacobian);
    q += boundedStep(jacobian, residual, contact.outward_normal.normalized(), q, lower, upper, settings);
  }
  return q;
}

}  // namespace

LiftOff liftOffPosture(const online::HandModel& hand, const Eigen::VectorXd& joints,
                       const std::vector<std::optional<FingerContact>>& contacts, const LiftOffSettings& settings) {
  LiftOff out{joints, std::vector<double>(static_cast<std::size_t>(hand.fingerCount()), 0.0)};
  for (int f = 0; f < hand.fingerCount() && f < static_cast<int>(contacts.size()); ++f) {
    const std::optional<FingerContact>& c = contacts[static_cast<std::size_t>(f)];
    if (!c) continue;
    const int offset = hand.jointOffset(f), n = hand.fingers[static_cast<std::size_t>(f)].actuated_count;
    online::FingerKinematics chain(hand.fingers[static_cast<std::size_t>(f)]);
    const Eigen::VectorXd start = joints.segment(offset, n);
    online::updateChecked(chain, start);
    const int last = static_cast<int>(chain.model().rows.size()) - 1;
    const Eigen::Vector3d from = chain.point(last, c->point_in_tip);
    const Eigen::Vector3d normal = c->outward_normal.normalized();
    const Eigen::VectorXd q = reachPoint(chain, start, *c, from + settings.distance * normal,
                                         hand.lower[static_cast<std::size_t>(f)], hand.upper[static_cast<std::size_t>(f)], settings);
    online::updateChecked(chain, q);
    out.posture.segment(offset, n) = q;
    out.lifted[static_cast<std::size_t>(f)] = (chain.point(last, c->point_in_tip) - from).dot(normal);
  }
  return out;
}

}  // namespace graspd::sequencer
