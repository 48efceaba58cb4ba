// HandSimulation: motors, springs and overdamped links (see the header).
#include "mocks/hand_simulation.hpp"

#include <algorithm>
#include <cmath>

#include "mocks/fingertip_sphere.hpp"

namespace graspd::mocks {

HandSimulation::HandSimulation(const config::HandConfig& hand, HandSimulationSettings settings)
    : settings_(settings) {
  for (std::size_t f = 0; f < hand.model.fingers.size(); ++f) {
    fingers_.emplace_back(hand.model.fingers[f]);
    // The contact sphere touches the object where the pad does: its surface through the tip.
    probe_centres_.push_back(fingertipSphereCentre(hand, static_cast<int>(f), settings_.contact_radius));
    for (int j = 0; j < fingers_.back().actuatedCount(); ++j) {
      stiffness_.push_back(hand.joints[static_cast<std::size_t>(j)].stiffness);
      lower_.push_back(hand.model.lower[f](j));
      upper_.push_back(hand.model.upper[f](j));
    }
  }
  q_ = lower_;
  theta_ = lower_;
  command_ = lower_;
  frozen_.assign(q_.size(), false);
  load_.assign(q_.size(), 0.0);
  tip_velocity_world_.assign(fingers_.size(), Vector3::Zero());
  updateChains();
}

void HandSimulation::updateChains() {
  int offset = 0;
  for (auto& finger : fingers_) {
    (void)finger.update(std::span<const double>(q_.data() + offset, static_cast<std::size_t>(finger.actuatedCount())));
    offset += finger.actuatedCount();
  }
  previous_tip_world_.assign(fingers_.size(), Vector3::Constant(std::nan("")));  // no velocity yet
}

void HandSimulation::setMotorCommand(std::span<const double> theta) {
  for (std::size_t i = 0; i < command_.size() && i < theta.size(); ++i)
    command_[i] = std::clamp(theta[i], lower_[i], upper_[i]);
}

void HandSimulation::setPosture(std::span<const double> q) {
  for (std::size_t i = 0; i < q_.size() && i < q.size(); ++i) q_[i] = theta_[i] = command_[i] = std::clamp(q[i], lower_[i], upper_[i]);
  updateChains();
}

void HandSimulation::setFrozen(int joint, bool frozen) {
  if (joint >= 0 && joint < jointCount()) frozen_[static_cast<std::size_t>(joint)] = frozen;
}

void HandSimulation::setLoad(int joint, double torque) {
  if (joint >= 0 && joint < jointCount()) load_[static_cast<std::size_t>(joint)] = torque;
}

std::vector<double> HandSimulation::jointTorque() const {
  std::vector<double> tau(q_.size());
  for (std::size_t i = 0; i < q_.size(); ++i) tau[i] = stiffness_[i] * (theta_[i] - q_[i]);
  return tau;
}

void HandSimulation::step(double dt, const Eigen::Isometry3d& wrist, std::span<const Vector3> tip_forces_world) {
  const Eigen::Quaterniond hand_rotation(wrist.linear());
  const Vector3 gravity_hand = online::gravityInHand(hand_rotation);
  const double max_motor_step = settings_.motor_speed * dt;
  int offset = 0;
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    auto& finger = fingers_[f];
    const int n = finger.actuatedCount();
    Eigen::VectorXd gravity(n);
    finger.gravityTorques(gravity_hand, gravity);
    Eigen::Matrix3Xd jacobian(3, n);
    // The object pushes on the contact sphere's centre, a point fixed in the fingertip frame.
    finger.pointJacobian(lastRow(f), finger.point(lastRow(f), probe_centres_[f]), jacobian);
    const Vector3 force_hand = f < tip_forces_world.size() ? Vector3(wrist.linear().transpose() * tip_forces_world[f]) : Vector3::Zero();
    const Eigen::VectorXd contact_torque = jacobian.transpose() * force_hand;
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(offset + j);
      theta_[i] += std::clamp(command_[i] - theta_[i], -max_motor_step, max_motor_step);
      if (frozen_[i]) continue;
      const double net = stiffness_[i] * (theta_[i] - q_[i]) - gravity(j) + contact_torque(j) + load_[i];
      q_[i] = std::clamp(q_[i] + dt * net / settings_.link_damping, lower_[i], upper_[i]);
    }
    (void)finger.update(std::span<const double>(q_.data() + offset, static_cast<std::size_t>(n)));
    const Vector3 tip_world = wrist * finger.point(lastRow(f), probe_centres_[f]);
    tip_velocity_world_[f] = previous_tip_world_[f].allFinite() ? Vector3((tip_world - previous_tip_world_[f]) / dt) : Vector3::Zero();
    previous_tip_world_[f] = tip_world;
    offset += n;
  }
}

ContactProbe HandSimulation::probe(int finger, const Eigen::Isometry3d& wrist) const {
  const auto f = static_cast<std::size_t>(finger);
  return {wrist * fingers_[f].point(lastRow(f), probe_centres_[f]), tip_velocity_world_[f], settings_.contact_radius};
}

}  // namespace graspd::mocks
