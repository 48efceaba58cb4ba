// MujocoSimulation: the scene stepped by MuJoCo 2.2 (`physics.engine: mujoco`), the WorldPhysics
// back end nobody here wrote. The model is mjcf_model.hpp's, generated from the hand file and the
// world config. Each step:
//   - the arm (ArmSimulation, as in the penalty world) moves the wrist; the mocap body follows;
//   - each motor angle θ moves toward its command at the motor speed limit, and is the position
//     actuator's control, so MuJoCo applies the spring K(θ − q) to the link;
//   - fault injection: a load is qfrc_applied on the joint; a frozen joint, and a fixed object,
//     are put back where they were after the step (velocity zero);
//   - mj_step; then each fingertip's contacts with the object (geom `<finger>_tip`) are summed
//     from mj_contactForce into the finger's ContactState: normal force, the force on the object,
//     the point, the object's outward normal, sliding when the tangential force reaches μ·f_n,
//     and the point in the object's frame as the anchor (MuJoCo keeps none: a slip is where the
//     contact has moved to on the object).
// The reported joint torque is the spring's, K(θ − q), as the penalty world reports it. Contacts
// of links or the palm with the object act in MuJoCo but are not fingertip contacts (the sheet
// does not see them); handPartContacts() counts them, and the hand's contacts with the table.
//
// Frames and units: {W} z up; q, θ rad in the hand file's joint order; SI. Not real-time code.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mocks/world_physics.hpp"

// MuJoCo's own types (mujoco/mujoco.h), declared here so this header does not pull MuJoCo in.
struct mjModel_;  // NOLINT(readability-identifier-naming): MuJoCo's name
struct mjData_;   // NOLINT(readability-identifier-naming): MuJoCo's name

namespace graspd::mocks {

// Compiles MJCF text (from memory, no file written). Throws online::InvalidInput("physics.engine",
// …) with MuJoCo's message when MuJoCo refuses it. The caller owns the model (mj_deleteModel).
mjModel_* compileMjcf(const std::string& mjcf);

class MujocoSimulation final : public WorldPhysics {
 public:
  // Builds and compiles the generated model. Throws online::InvalidInput("physics.engine", …) with
  // MuJoCo's message when MuJoCo refuses it.
  explicit MujocoSimulation(const WorldConfig& config);
  ~MujocoSimulation() override;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  void step() override;
  double time() const override;
  double stepSize() const override;

  int fingerCount() const override { return static_cast<int>(fingers_.size()); }
  int jointCount() const override { return static_cast<int>(q_.size()); }
  void setMotorCommand(std::span<const double> theta) override;
  void setPosture(std::span<const double> q) override;
  void setFrozen(int joint, bool frozen) override;
  void setLoad(int joint, double torque) override;
  const std::vector<double>& jointPosition() const override { return q_; }
  const std::vector<double>& motorPosition() const override { return theta_; }
  std::vector<double> jointTorque() const override;
  double stiffness(int joint) const override { return joints_[static_cast<std::size_t>(joint)].stiffness; }

  Eigen::Isometry3d objectPose() const override;
  Vector3 objectVelocity() const override;
  void placeObject(const Eigen::Isometry3d& pose) override;
  void setObjectFixed(bool fixed) override;
  void push(const Push& push) override { push_ = push; }

  ArmSimulation& arm() override { return arm_; }
  const ArmSimulation& arm() const override { return arm_; }
  const std::vector<ContactState>& contacts() const override { return contacts_; }
  HandPartContacts handPartContacts() const override { return part_contacts_; }

  const std::vector<std::uint8_t>& renderTactile() override;
  const TactileSimulationSettings& tactileSettings() const override { return tactile_.settings(); }

  // How far MuJoCo's soft equality lets a coupled row stray from ratio · its source, rad (worst).
  double couplingDeviation() const;
  // The fingertip frame (the chain's last DH frame) of finger f in {W}, as MuJoCo has it now.
  Eigen::Isometry3d fingertipFrame(int f) const;

 private:
  struct Joint {          // an actuated joint
    int qpos = 0, dof = 0, actuator = 0;
    std::vector<std::pair<int, double>> coupled;  // (qpos of a coupled row, ratio)
    double stiffness = 0.0, lower = 0.0, upper = 0.0;
    bool frozen = false;
    double frozen_at = 0.0;
    double load = 0.0;
  };
  struct Finger {
    int tip_geom = -1;
    int tip_body = -1;  // the last DH row's body
  };
  void findIndices(const WorldConfig& config);
  void readJoints();
  void readContacts();
  void setJoint(const Joint& j, double q);

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  ArmSimulation arm_;
  TactileSimulation tactile_;
  double friction_;
  double motor_speed_;
  std::vector<Joint> joints_;
  std::vector<Finger> fingers_;
  std::vector<double> q_, theta_, command_;
  std::vector<ContactState> contacts_;
  int object_body_ = -1, object_geom_ = -1, object_qpos_ = 0, object_dof_ = 0, wrist_mocap_ = 0;
  bool object_fixed_ = false;
  std::vector<double> object_fixed_at_;  // 7 qpos values
  int table_geom_ = -1;  // none without a table
  HandPartContacts part_contacts_;
  Push push_;
};

}  // namespace graspd::mocks
