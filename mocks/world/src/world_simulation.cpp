// WorldSimulation: arm, hand, object and sheet, stepped together (see the header).
#include "mocks/world_simulation.hpp"

namespace graspd::mocks {

WorldSimulation::WorldSimulation(const WorldConfig& config)
    : dt_(1.0 / config.rates.physics),
      hand_(config.hand, config.hand_settings),
      object_(config.object_model.model, config.object_model.pose, config.object),
      arm_(config.wrist),
      tactile_(*config.hand.fingertip_cloud, config.tactile) {
  probes_.resize(static_cast<std::size_t>(hand_.fingerCount()));
  tip_forces_.assign(probes_.size(), Vector3::Zero());
}

void WorldSimulation::step() {
  arm_.step(dt_);
  const Eigen::Isometry3d& wrist = arm_.pose();
  for (int f = 0; f < hand_.fingerCount(); ++f) probes_[static_cast<std::size_t>(f)] = hand_.probe(f, wrist);
  Vector3 force = Vector3::Zero(), torque = Vector3::Zero();
  if (push_.remaining > 0.0) {
    force = push_.force;
    torque = push_.torque;
    push_.remaining -= dt_;
  }
  object_.step(dt_, probes_, contacts_, force, torque);
  for (std::size_t f = 0; f < probes_.size(); ++f)
    tip_forces_[f] = contacts_[f].touching ? Vector3(-contacts_[f].force_on_object) : Vector3::Zero();
  hand_.step(dt_, wrist, tip_forces_);
  time_ += dt_;
}

const std::vector<std::uint8_t>& WorldSimulation::renderTactile() {
  tactile_.beginFrame();
  const Eigen::Isometry3d& wrist = arm_.pose();
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const auto& c = contacts_.empty() ? ContactState{} : contacts_[static_cast<std::size_t>(f)];
    if (!c.touching) continue;
    const auto& finger = hand_.finger(f);
    const int last_row = static_cast<int>(finger.model().rows.size()) - 1;
    const Eigen::Isometry3d fingertip_in_world = wrist * finger.frame(last_row);
    tactile_.addContact(f, fingertip_in_world.inverse() * c.point, c.normal_force);
  }
  tactile_.endFrame();
  return tactile_.sensels();
}

}  // namespace graspd::mocks
