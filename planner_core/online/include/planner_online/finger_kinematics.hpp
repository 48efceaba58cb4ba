// FingerKinematics: one finger as a serial chain in modified (Craig) Denavit–Hartenberg form,
// with coupled joints, link masses, forward kinematics, the contact-point Jacobian and the
// gravity torques.
//
//   ^{i-1}T_i = RotX(α_i) · TransX(a_i) · RotZ(θ_i) · TransZ(d_i),   θ_i = φ_i + q_{src(i)} (or
//   φ_i)
//
// Each DH row either follows an actuated joint (src ≥ 0, with ratio: the DLR/HIT II distal row
// follows the second flexion 1:1) or is fixed (src < 0, e.g. the fingertip frame). Actuated
// coordinates q (n_a of them) are what motors and encoders see; every Jacobian and torque here
// is in actuated coordinates, so the coupling is already summed in.
//
// Frames and units: the chain starts at the finger base frame, placed in the hand frame {H} by
// `base` (a rigid transform); all outputs are in {H}; lengths m, angles rad, masses kg,
// gravity m/s² (a vector in {H}), torques N·m.
//
// Real-time: the constructor validates and copies the model (it may throw InvalidInput); after
// it, update() and every query are noexcept and allocation-free (fixed-size frame storage).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner_online/cycle_status.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::online {

struct DhRow {
  double alpha = 0.0;  // α_i, rad
  double a = 0.0;      // a_i, m
  double theta = 0.0;  // φ_i, rad (constant offset)
  double d = 0.0;      // d_i, m
  int source = -1;     // actuated joint driving this row, −1 for a fixed row
  double ratio = 1.0;  // θ_i = φ_i + ratio · q_source
};

// A point mass carried by the frame after DH row `row` (its centre in that frame).
struct LinkMass {
  int row = 0;
  double mass = 0.0;
  Vector3 center = Vector3::Zero();
};

struct FingerModel {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // finger base frame in {H}
  std::vector<DhRow> rows;
  int actuated_count = 0;  // n_a, the joints with a motor
  std::vector<LinkMass> masses;
  Vector3 tip = Vector3::Zero();  // fingertip contact centroid in the last frame, m
  // The tactile pad's outward unit normal at the tip, in the last frame (padNormalAt of the
  // hand's fingertip cloud); zero when the hand file names no cloud.
  Vector3 pad_normal = Vector3::Zero();
};

class FingerKinematics {
 public:
  static constexpr int kMaxRows = 8;
  static constexpr int kMaxActuated = 4;

  // Copies the model; no allocation after construction. Throws InvalidInput ("rows",
  // "actuated_count", "rows[i].source") for a chain it cannot evaluate.
  explicit FingerKinematics(FingerModel model);

  const FingerModel& model() const noexcept { return model_; }
  int actuatedCount() const noexcept { return model_.actuated_count; }

  // Frame after each DH row, in {H}, for the actuated joints q (actuatedCount() entries, rad);
  // the chain is evaluated once per call and cached. WrongSize leaves the frames as they were.
  [[nodiscard]] CycleStatus update(std::span<const double> q) noexcept;
  const Eigen::Isometry3d& frame(int row) const noexcept { return frames_[row]; }
  // Point given in the frame after `row`, in {H}.
  Vector3 point(int row, const Vector3& local) const noexcept { return frames_[row] * local; }
  Vector3 tipPosition() const noexcept {
    return point(static_cast<int>(model_.rows.size()) - 1, model_.tip);
  }

  // 3 × n_a Jacobian of a point attached to frame `row` (in {H}) w.r.t. actuated q, at the last
  // update(). Writes into `out` (3 × n_a, preallocated by the caller).
  void pointJacobian(int row, const Vector3& point_in_hand,
                     Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept;
  void tipJacobian(Eigen::Ref<Eigen::Matrix3Xd> out) const noexcept;
  // Gravity torques g(q) = ∂V/∂q (N·m), the torques the motors must supply to hold the links
  // still; `gravity` is the acceleration of gravity in {H} (e.g. (0, 0, −9.81) rotated).
  void gravityTorques(const Vector3& gravity, Eigen::Ref<Eigen::VectorXd> out) const noexcept;
  // Potential energy V(q) = −Σ m gᵀ p (J), for tests of gravityTorques.
  double potentialEnergy(const Vector3& gravity) const;

 private:
  FingerModel model_;
  Eigen::Isometry3d frames_[kMaxRows];
};

// Off the real-time path (may allocate and throw): update() from an Eigen vector, with
// InvalidInput naming `field` when q has the wrong size.
void updateChecked(FingerKinematics& chain, const Eigen::VectorXd& q,
                   const std::string& field = "q");

// Gravity in the hand frame {H} for a hand whose orientation in the world is `hand_in_world`
// (e.g. the wrist pose from the arm), world gravity `world_gravity` (m/s²).
Vector3 gravityInHand(const Eigen::Quaterniond& hand_in_world,
                      const Vector3& world_gravity = Vector3(0.0, 0.0, -9.81)) noexcept;

}  // namespace graspd::online
