// RigidObject: the simulated object — one of the planner's shapes (planner/object_shape.hpp)
// with mass and inertia, moved by gravity, the fingertips, a table and pushes, integrated with
// semi-implicit Euler at the physics step.
//
// Contacts are penalty contacts: a fingertip is a sphere (centre c, radius r); its penetration
// d = r − sd(c) (sd the shape's signed distance) gives the normal force
//     f_n = max(0, k_n·d − c_n·ḋ_n)
// along the outward normal, and the tangential force is a stick spring with Coulomb cap: an
// anchor point fixed on the object when contact starts, f_t = −k_t·δ_t − c_t·v_t, and when
// |f_t| > μ·f_n the contact slides (|f_t| = μ·f_n, the anchor follows). The table is the plane
// z = table_height of {W} against sample points of the surface, with the same law.
//
// Frames and units: world {W} with z up, gravity (0, 0, −g); the object's pose T_WO places the
// shape's frame {O}; SI units. Not real-time code (it runs in mock_world's thread).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "planner/object_shape.hpp"

namespace graspd::mocks {

using Vector3 = Eigen::Vector3d;

struct ContactLaw {
  double normal_stiffness = 3000.0;     // k_n, N/m: ~3 mm for the 10 N a fingertip may push
  // c_n, N·s/m. The fingers' links are overdamped (HandSimulation) and take the contact's
  // damping explicitly, one step late: c·J²/D must stay well below 1 (J ≈ 0.1 m, D = 0.02
  // N·m·s/rad gives c < 2), or finger and contact chatter. The links' own damping, in series
  // with the contact spring, is what calms a held object.
  double normal_damping = 1.0;
  double tangential_stiffness = 2000.0;  // k_t, N/m: sticks within ~1 mm before sliding
  double tangential_damping = 1.0;       // c_t, N·s/m, bounded like c_n
};

// One fingertip sphere as the object sees it this step.
struct ContactProbe {
  Vector3 centre = Vector3::Zero();    // {W}, m
  Vector3 velocity = Vector3::Zero();  // {W}, m/s
  double radius = 0.003;               // m
};

// The contact's state and what it did this step (all {W}).
struct ContactState {
  bool touching = false;
  bool sliding = false;
  double penetration = 0.0;           // m
  double normal_force = 0.0;          // N, ≥ 0
  Vector3 force_on_object = Vector3::Zero();  // N
  Vector3 point = Vector3::Zero();    // the surface point nearest the probe centre
  Vector3 normal = Vector3::Zero();   // outward surface normal there
  Vector3 anchor_in_object = Vector3::Zero();  // {O}
};

struct RigidObjectSettings {
  double mass = 0.1;         // kg
  double friction = 0.3;     // μ at fingertips and table
  std::optional<double> table_height;  // z of the table in {W}; none: no table
  double gravity = 9.81;     // m/s²
  double rest_speed = 0.002; // m/s: below it an object on the table can stick (static friction)
  // Rolling resistance on the table, c_rr: a torque c_rr · N · ρ against the object's roll (ρ its
  // centre's height over the table). ASSUMED 0.01 (hard plastic on a lab table: 0.005–0.02):
  // without it a rolling object never slows, and a 0.1 N touch sent the lying cylinder off the table.
  double rolling_resistance = 0.01;
  ContactLaw law;
};

class RigidObject {
 public:
  RigidObject(std::shared_ptr<const planner::ObjectShape> shape, const Eigen::Isometry3d& pose, RigidObjectSettings settings);

  // Advances dt with the probes' contact forces (states updated in place, one per probe), plus an
  // external wrench (force, torque about the centre, {W}) applied for this step.
  void step(double dt, const std::vector<ContactProbe>& probes, std::vector<ContactState>& contacts,
            const Vector3& external_force = Vector3::Zero(), const Vector3& external_torque = Vector3::Zero());

  const Eigen::Isometry3d& pose() const { return pose_; }
  const Vector3& velocity() const { return velocity_; }
  const Vector3& angularVelocity() const { return angular_velocity_; }
  const planner::ObjectShape& shape() const { return *shape_; }
  const RigidObjectSettings& settings() const { return settings_; }
  // Pins the object in place (a fixture): forces are still computed, the object does not move.
  void setFixed(bool fixed) { fixed_ = fixed; }
  // Puts the object at `pose`, at rest (the scene set up again between runs).
  void place(const Eigen::Isometry3d& pose) {
    pose_ = pose;
    velocity_.setZero();
    angular_velocity_.setZero();
  }

 private:
  void contactForce(const ContactProbe& probe, ContactState& state) const;
  void tableForces(Vector3& force, Vector3& torque) const;
  Vector3 rollingResistance(double table_normal, const Eigen::Matrix3d& inertia_world, double dt) const;  // N·m, {W}

  std::shared_ptr<const planner::ObjectShape> shape_;
  Eigen::Isometry3d pose_;
  RigidObjectSettings settings_;
  Eigen::Matrix3d inertia_body_;  // about the centre, {O}
  std::vector<Vector3> support_points_;  // surface samples in {O}, for the table
  Vector3 velocity_ = Vector3::Zero();
  Vector3 angular_velocity_ = Vector3::Zero();
  bool fixed_ = false;
};

}  // namespace graspd::mocks
