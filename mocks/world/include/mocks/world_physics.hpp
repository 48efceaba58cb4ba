// WorldPhysics: what mock_world's servers need of a physics back end, so that graspd cannot tell
// which world it talks to. Two implement it: WorldSimulation (the project's penalty contacts and
// overdamped links, `physics.engine: penalty`) and MujocoSimulation (MuJoCo 2.2's soft contacts
// with elliptic cones and links with inertia, `physics.engine: mujoco`). makeWorldPhysics picks
// one from the world config.
//
// Every back end keeps the same conventions: actuated joints in the hand file's order (finger by
// finger), motor angles θ following their commands at the motor speed limit within the joint
// limits, the reported joint torque the spring's K(θ − q); the wrist moved by ArmSimulation; the
// object's pose T_WO and velocity in {W} (z up); contacts one per fingertip (ContactState, {W}).
// Units SI, angles rad. Not real-time code (mock_world's thread, or a test's).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mocks/arm_simulation.hpp"
#include "mocks/rigid_object.hpp"
#include "mocks/tactile_simulation.hpp"
#include "mocks/world_config.hpp"

namespace graspd::mocks {

struct Push {
  Vector3 force = Vector3::Zero();   // N, {W}, at the object's centre
  Vector3 torque = Vector3::Zero();  // N·m
  double remaining = 0.0;            // s
};

// Parts of the hand other than the fingertip pads that touched something in the last step: what
// the tactile sheet cannot see. The penalty world's links touch nothing (its only contacts are
// the fingertip spheres on the object); MuJoCo's links, palm and pads meet the object and the table.
struct HandPartContacts {
  int with_object = 0;  // contacts of a link or the palm with the object
  int with_table = 0;   // contacts of any part of the hand with the table
};

class WorldPhysics {
 public:
  virtual ~WorldPhysics() = default;

  // Advances one physics step (stepSize() s).
  virtual void step() = 0;
  virtual double time() const = 0;
  virtual double stepSize() const = 0;

  // The hand.
  virtual int fingerCount() const = 0;
  virtual int jointCount() const = 0;
  // Motor targets, jointCount() entries, rad (clamped to the joint limits, as the firmware does).
  virtual void setMotorCommand(std::span<const double> theta) = 0;
  // Links at q, motors at θ = q, commands at q (placing the hand, e.g. at start).
  virtual void setPosture(std::span<const double> q) = 0;
  // Fault injection: a frozen joint keeps its link angle whatever the torque; a load is an
  // external torque on a joint's link (N·m, positive closes).
  virtual void setFrozen(int joint, bool frozen) = 0;
  virtual void setLoad(int joint, double torque) = 0;
  virtual const std::vector<double>& jointPosition() const = 0;  // q, rad
  virtual const std::vector<double>& motorPosition() const = 0;  // θ, rad
  virtual std::vector<double> jointTorque() const = 0;           // K(θ − q), N·m
  virtual double stiffness(int joint) const = 0;                 // K, N·m/rad

  // The object.
  virtual Eigen::Isometry3d objectPose() const = 0;  // T_WO
  virtual Vector3 objectVelocity() const = 0;        // of its centre, {W}, m/s
  // At `pose`, at rest (the scene set up again between runs).
  virtual void placeObject(const Eigen::Isometry3d& pose) = 0;
  // Pinned in place (a fixture): contact forces still act on the fingers, the object stays.
  virtual void setObjectFixed(bool fixed) = 0;
  // An external wrench on the object for push.remaining seconds.
  virtual void push(const Push& push) = 0;

  virtual ArmSimulation& arm() = 0;
  virtual const ArmSimulation& arm() const = 0;
  // One per finger, as of the last step.
  virtual const std::vector<ContactState>& contacts() const = 0;
  virtual HandPartContacts handPartContacts() const = 0;

  // The sheet as it reads now (contacts at their current force, with noise).
  virtual const std::vector<std::uint8_t>& renderTactile() = 0;
  virtual const TactileSimulationSettings& tactileSettings() const = 0;
};

// The back end config.physics.engine names. Throws online::InvalidInput for a scene it cannot
// build (naming the part), e.g. MuJoCo refusing the generated model.
std::unique_ptr<WorldPhysics> makeWorldPhysics(const WorldConfig& config);

}  // namespace graspd::mocks
