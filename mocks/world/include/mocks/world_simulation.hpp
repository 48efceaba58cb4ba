// WorldSimulation: one scene — the arm carrying the hand, the object on its table, the tactile
// sheet — stepped at the physics rate. Each step: the arm moves the wrist, the fingertips (as
// contact spheres in {W}) press on the object, the object answers with contact forces that
// load the fingers' springs, and the object moves under them, gravity and any push.
// It knows no sockets (world_servers.hpp speaks the protocols); tests drive it directly.
#pragma once

#include <optional>
#include <vector>

#include "mocks/arm_simulation.hpp"
#include "mocks/hand_simulation.hpp"
#include "mocks/rigid_object.hpp"
#include "mocks/tactile_simulation.hpp"
#include "mocks/world_config.hpp"

namespace graspd::mocks {

struct Push {
  Vector3 force = Vector3::Zero();   // N, {W}, at the object's centre
  Vector3 torque = Vector3::Zero();  // N·m
  double remaining = 0.0;            // s
};

class WorldSimulation {
 public:
  explicit WorldSimulation(const WorldConfig& config);

  // Advances one physics step (1 / rates.physics s).
  void step();
  double time() const { return time_; }
  double stepSize() const { return dt_; }

  HandSimulation& hand() { return hand_; }
  const HandSimulation& hand() const { return hand_; }
  RigidObject& object() { return object_; }
  const RigidObject& object() const { return object_; }
  ArmSimulation& arm() { return arm_; }
  const ArmSimulation& arm() const { return arm_; }
  const std::vector<ContactState>& contacts() const { return contacts_; }
  void push(const Push& push) { push_ = push; }

  // The sheet as it reads now (contacts at their current force, with noise).
  const std::vector<std::uint8_t>& renderTactile();
  const TactileSimulationSettings& tactileSettings() const { return tactile_.settings(); }

 private:
  double dt_;
  double time_ = 0.0;
  HandSimulation hand_;
  RigidObject object_;
  ArmSimulation arm_;
  TactileSimulation tactile_;
  std::vector<ContactProbe> probes_;
  std::vector<ContactState> contacts_;
  std::vector<Vector3> tip_forces_;
  Push push_;
};

}  // namespace graspd::mocks
