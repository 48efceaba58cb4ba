// WorldSimulation: one scene — the arm carrying the hand, the object on its table, the tactile
// sheet — stepped at the physics rate. Each step: the arm moves the wrist, the fingertips (as
// contact spheres in {W}) press on the object, the object answers with contact forces that
// load the fingers' springs, and the object moves under them, gravity and any push.
// The penalty back end of WorldPhysics (`physics.engine: penalty`). It knows no sockets
// (mock_world.hpp speaks the protocols); tests drive it directly.
#pragma once

#include <optional>
#include <vector>

#include "mocks/arm_simulation.hpp"
#include "mocks/hand_simulation.hpp"
#include "mocks/rigid_object.hpp"
#include "mocks/tactile_simulation.hpp"
#include "mocks/world_config.hpp"
#include "mocks/world_physics.hpp"

namespace graspd::mocks {

class WorldSimulation final : public WorldPhysics {
 public:
  explicit WorldSimulation(const WorldConfig& config);

  // Advances one physics step (1 / rates.physics s).
  void step() override;
  double time() const override { return time_; }
  double stepSize() const override { return dt_; }

  HandSimulation& hand() { return hand_; }
  const HandSimulation& hand() const { return hand_; }
  RigidObject& object() { return object_; }
  const RigidObject& object() const { return object_; }
  ArmSimulation& arm() override { return arm_; }
  const ArmSimulation& arm() const override { return arm_; }
  const std::vector<ContactState>& contacts() const override { return contacts_; }
  HandPartContacts handPartContacts() const override { return {}; }  // only the fingertips touch here
  void push(const Push& push) override { push_ = push; }

  // WorldPhysics, by the hand and the object above.
  int fingerCount() const override { return hand_.fingerCount(); }
  int jointCount() const override { return hand_.jointCount(); }
  void setMotorCommand(std::span<const double> theta) override { hand_.setMotorCommand(theta); }
  void setPosture(std::span<const double> q) override { hand_.setPosture(q); }
  void setFrozen(int joint, bool frozen) override { hand_.setFrozen(joint, frozen); }
  void setLoad(int joint, double torque) override { hand_.setLoad(joint, torque); }
  const std::vector<double>& jointPosition() const override { return hand_.jointPosition(); }
  const std::vector<double>& motorPosition() const override { return hand_.motorPosition(); }
  std::vector<double> jointTorque() const override { return hand_.jointTorque(); }
  double stiffness(int joint) const override { return hand_.stiffness(joint); }
  Eigen::Isometry3d objectPose() const override { return object_.pose(); }
  Vector3 objectVelocity() const override { return object_.velocity(); }
  void placeObject(const Eigen::Isometry3d& pose) override { object_.place(pose); }
  void setObjectFixed(bool fixed) override { object_.setFixed(fixed); }

  // The sheet as it reads now (contacts at their current force, with noise).
  const std::vector<std::uint8_t>& renderTactile() override;
  const TactileSimulationSettings& tactileSettings() const override { return tactile_.settings(); }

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
