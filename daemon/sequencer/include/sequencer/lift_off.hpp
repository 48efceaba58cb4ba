// LiftOff: the fingers leave an object that was set down along its surface normals, before the
// hand opens. Opening straight to the pre-shape turns each fingertip about its joints: the
// contact point sweeps along the surface while the finger still presses, and the fingers let go
// one after another, so the last ones push the object (in mock_world a put-down cylinder ended
// 7.5 mm from where it was taken). Lifted first, each contact point c_f rises by `distance`
// along the object's outward normal n_f, all fingers together (a synchronized move), and only
// then does the hand open.
//
// Per finger, damped Gauss–Newton on its own actuated joints q_f, in {H}:
//     min ‖c_f(q_f) − (c_f(q_f⁰) + d n_f)‖²_W,   W = n nᵀ + w² (I − n nᵀ),
//     Δq_f = (Jᵀ W J + λ² I)⁻¹ Jᵀ W r   over the joints not held at a limit (an active set),
// with c_f the contact point fixed in the fingertip frame and J its 3 × n_a Jacobian. Where the
// limits allow the whole rise the answer is exact; where they do not, the weight w trades the
// rise against a slide along the surface (w < 1: rise more, slide more). A finger without a
// contact keeps its joints. The sequencer unloads the joint springs before this move.
//
// Frames and units: {H} the hand frame; m, rad. Supervisor thread (allocates; never throws for
// a posture it cannot reach: `lifted` says how far each contact rises).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planner_online/hand_model.hpp"

namespace graspd::sequencer {

struct LiftOffSettings {
  // m, 8 mm: more than the tactile uncertainty and the put-down's clearance together, so that no
  // finger still touches; small enough that four of the seed grasp's five fingers reach it
  // straight out (the index, at its joint limit, rises 4.4 mm).
  double distance = 0.008;
  int iterations = 10;
  double damping = 1e-3;  // m: λ of the damped least squares (steps near a singular finger stay short)
  // How a slide along the surface weighs against the rise, where a finger's joint limits do not
  // allow the whole rise straight out. Any motion with a rise leaves the surface at once, so the
  // slide costs little; 0.5: in the seed's grasp the index (its first flexion 1.2° above its
  // 5° limit) then rises 4.4 mm, its path 63° from the normal; a weight of 10 left it at 0.01 mm.
  double tangential_weight = 0.5;
};

// One finger's contact: the point in its fingertip frame (the last DH frame) and the object's
// outward normal there, in {H}.
struct FingerContact {
  Eigen::Vector3d point_in_tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d outward_normal = Eigen::Vector3d::UnitZ();
};

struct LiftOff {
  Eigen::VectorXd posture;     // rad, the hand's joints with every contact lifted
  std::vector<double> lifted;  // m, per finger: how far its contact point rose along its normal (0 without contact)
};

LiftOff liftOffPosture(const online::HandModel& hand, const Eigen::VectorXd& joints,
                       const std::vector<std::optional<FingerContact>>& contacts, const LiftOffSettings& settings = {});

}  // namespace graspd::sequencer
