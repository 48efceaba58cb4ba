// ClosingPreshape: per finger, the pre-shape from which closing meets the planned contact first.
// The fingers close straight in joint space from the pre-shape through the planned posture
// (and an overshoot beyond it) and stop on tactile contact, so where a tip first touches is
// decided by that line. Opening every flexion from the plan is not safe for every finger: on a
// finger curled along a cylinder's axis the opened tip swings past the end cap and meets its
// edge first, and on one whose extension presses the tip into the surface the opened pre-shape
// starts inside the object. Each finger's candidates, in order of preference:
//   - its flexions opened by `opening`·k/K from the plan (k = K … 1), toward the open posture,
//     or one of its joints alone turned that far either way (within its limits);
//   - its tip backed off by up to `standoff` along the outward surface normal at its contact,
//     p = c + d·n, by damped least squares on its actuated joints within their limits,
//     Δq = Jᵀ(J Jᵀ + λ² I)⁻¹ (p − tip(q)), which closes head-on whichever way the joints turn;
// a candidate is clean when its tip starts off the surface and the closing line's first touch
// is within `touch_tolerance` of the planned contact, the tip moving into the surface within
// `max_approach_angle` of its normal (a grazing tip slides along the object and pushes it). The
// clean candidate with the largest gap wins; a finger without one keeps its planned angles
// (gap 0, which the approach then rejects). With the plan's contact radius r > 0 (PlannedGrasp::
// contact_radius) "the tip" is the fingertip's contact sphere: its centre c = tip − r·n_pad is
// what moves and backs off, its gap is sd(c) − r, and it touches at c − r·∇sd(c).
//
// Frames and units: the hand frame {H} (the plan's wrist), the object's shape in {O}; m, rad.
// Supervisor thread (allocates, never throws for a finger it cannot place).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner/object_shape.hpp"
#include "planner_online/hand_model.hpp"

namespace graspd::sequencer {

struct PreshapeSettings {
  double opening = 0.45;          // rad the flexions open at most (≈ 26°)
  int opening_steps = 10;         // K above: the smaller openings tried
  double standoff = 0.02;         // m the tip backs off its contact at most along the normal
  double overshoot = 0.21;        // rad the closing line runs past the plan (largest joint, ≈ 12°)
  double touch_tolerance = 0.002; // m: a first touch this close to the planned contact is clean…
  double max_approach_angle = 0.79; // rad (45°) …and no more oblique to the surface normal
  double path_step = 0.002;       // rad between checks along the closing line (largest joint)
  // m: the plan's fingertip contact sphere (PlannedGrasp::contact_radius): what closes is that
  // sphere, touching where it meets the surface; 0, or a finger without a pad normal: the tip.
  double contact_radius = 0.0;
  int ik_iterations = 40;         // damped least-squares iterations per standoff step
  double ik_damping = 0.01;       // λ, m
};

struct FingerPreshape {
  double gap = 0.0;               // m from the tip to the surface at the pre-shape
  double first_touch_offset = 0;  // m from the closing line's first touch to the planned contact
  double approach_angle = 0.0;    // rad between the tip's motion there and the inward normal
  std::string kind;               // "opened 26.0°", "standoff 12.0 mm" or "planned"
};

struct ClosingPreshape {
  Eigen::VectorXd posture;              // the hand's actuated joints, rad
  std::vector<FingerPreshape> fingers;  // what each finger got
};

// planned: the plan's actuated joint angles; open: the open posture (openings never pass it);
// object_in_hand: {O} in {H} at the planned grasp.
ClosingPreshape closingPreshape(const online::HandModel& hand, const planner::ObjectShape& shape,
                                const Eigen::Isometry3d& object_in_hand, const Eigen::VectorXd& planned,
                                const Eigen::VectorXd& open, const PreshapeSettings& settings);

}  // namespace graspd::sequencer
