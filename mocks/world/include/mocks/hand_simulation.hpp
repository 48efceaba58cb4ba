// HandSimulation: the simulated flexible-joint hand. Per actuated joint i: the motor angle θᵢ
// follows its command at a bounded speed (a stiff position servo); the link angle qᵢ moves
// overdamped under the spring, gravity and the contact,
//     D·q̇ = K(θ − q) − g(q) + Jᵀ f_finger,
// within the joint limits (f_finger the force the object exerts on the fingertip, J the tip
// Jacobian, g(q) = ∂V/∂q; the distal joint follows the second flexion 1:1 inside the chain).
// The joint torque the hand reports is the spring's, τ = K(θ − q). At rest this is exactly the
// flexible-joint law of planner_online: K(θ − q) = g(q) + Jᵀ f with f = −f_finger.
//
// Frames and units: the hand frame {H} placed in the world {W} by the wrist pose; rad, N·m,
// N·m/rad, N·m·s/rad, m. Not real-time code (mock_world's thread).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "config/hand_config.hpp"
#include "mocks/rigid_object.hpp"
#include "planner_online/finger_kinematics.hpp"

namespace graspd::mocks {

struct HandSimulationSettings {
  double link_damping = 0.02;   // D, N·m·s/rad: K/D ≈ 10 ms settling of a free link
  double motor_speed = 2.0;     // rad/s, the fastest a motor follows its command
  // m: the fingertip as a sphere whose surface passes through the chain's tip point (centred
  // contact_radius inside the pad, along the fingertip cloud's normal there)
  double contact_radius = 0.003;
};

class HandSimulation {
 public:
  HandSimulation(const config::HandConfig& hand, HandSimulationSettings settings);

  int fingerCount() const { return static_cast<int>(fingers_.size()); }
  int jointCount() const { return static_cast<int>(q_.size()); }

  // Motor targets, jointCount() entries, rad (clamped to the joint limits, as the hand's
  // firmware does).
  void setMotorCommand(std::span<const double> theta);
  // Links at q, motors at θ = q, commands at q (placing the hand, e.g. at start).
  void setPosture(std::span<const double> q);
  // A frozen joint keeps its link angle whatever the torque (fault injection).
  void setFrozen(int joint, bool frozen);
  // An external torque on a joint's link (N·m, positive closes), beside the spring's and the
  // contact's: a finger pushed by something graspd does not model (fault injection).
  void setLoad(int joint, double torque);

  // Advances dt. tip_forces_world[f]: force the object exerts on fingertip f, {W}.
  void step(double dt, const Eigen::Isometry3d& wrist, std::span<const Vector3> tip_forces_world);

  // The fingertip spheres in {W} at the current state (velocity by the last step's difference).
  ContactProbe probe(int finger, const Eigen::Isometry3d& wrist) const;
  const online::FingerKinematics& finger(int f) const { return fingers_[static_cast<std::size_t>(f)]; }
  // The centre of finger f's contact sphere in its fingertip frame (the last DH frame), m.
  const Vector3& contactCentre(int f) const { return probe_centres_[static_cast<std::size_t>(f)]; }

  const std::vector<double>& jointPosition() const { return q_; }
  const std::vector<double>& motorPosition() const { return theta_; }
  std::vector<double> jointTorque() const;  // K(θ − q)
  double stiffness(int joint) const { return stiffness_[static_cast<std::size_t>(joint)]; }

 private:
  void updateChains();  // forward kinematics at q_, forgetting the tip velocities
  int lastRow(std::size_t f) const { return static_cast<int>(fingers_[f].model().rows.size()) - 1; }

  std::vector<online::FingerKinematics> fingers_;
  HandSimulationSettings settings_;
  std::vector<double> q_, theta_, command_, stiffness_, lower_, upper_;
  std::vector<bool> frozen_;
  std::vector<double> load_;  // N·m per joint
  std::vector<Vector3> tip_velocity_world_;
  std::vector<Vector3> previous_tip_world_;
  std::vector<Vector3> probe_centres_;  // per finger, the contact sphere's centre in its last frame
};

}  // namespace graspd::mocks
