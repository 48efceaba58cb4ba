// HeldForces: can the hand hold the task's object at the planned contacts within its joint
// torque limits? The seed's planner (§5.3, §7.1.2) plans in wrench space with a grasp force
// F_G and knows no torque limit, so a plan may be robust and still ask a joint for more torque
// than it has: graspd then fails at FORCE, after the approach and the closing (the lying
// cylinder's lift, docs/online-control.md: the thumb's distal flexion needs 0.49 N·m of its
// 0.45). This is the force problem graspd solves in FORCE (seed §6.2, §7.2.2; ForceOptimizer of
// planner_online), posed at the plan's fingertips instead of the tactile contacts:
//   contacts   where the fingertips touch (the tips, or their contact spheres' contacts:
//              fingertip_contact.hpp), the object's inward normals there, each finger's
//              Jacobian of the link point under its contact at the planned posture;
//   wrenches   the weight m·g_k about the centre, with the centre of mass at the nominal centre
//              and the corners of its box (capped at the object as graspd caps it), for the
//              hold (g_0 alone) and each turn k = 1 … n−1 as graspd holds it: g_{k−1} (where it
//              is), g_k (where it goes) and the apex (g_{k−1} + g_k) / (2 cos²(Δ/2)) of the
//              great-circle arc between them (grasp_motion.hpp, gravityArcApex: forces that hold
//              both ends and the apex hold the whole way);
//   limits     |τ| ≤ torque_limits per joint (graspd passes its limits.torque_margin times the
//              hand file's), friction μ and the cone's edges of the plan, δp = contact_uncertainty.
// Each of these n problems is one LP; the first that fails is the verdict.
//
// Frames and units: {O}; N, N·m, m, kg, m/s². Planner thread (allocates; never throws: a problem
// the force optimiser refuses is a verdict that says why).
#pragma once

#include <string>
#include <vector>

#include "planner/fingertip_contact.hpp"
#include "planner/object_shape.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::planner {

struct HeldForces {
  std::vector<Vector3> gravity;        // m/s², {O}, per task state (TaskRequest::gravity)
  double mass = 0.0;                   // kg
  double center_of_mass_uncertainty = 0.0;  // m, half-width of the box about the centre
  std::vector<double> torque_limits;   // N·m per actuated joint, in the hand's joint order
  double contact_uncertainty = 0.0;    // m, δp of the force problem (0: the planned contacts exactly)
};

struct HeldForcesVerdict {
  bool held = false;
  int failed_state = -1;           // the first state not held (0: the hold, k: the turn to state k)
  std::string reason;              // when not held: the force optimiser's words
  double sum_normal_force = 0.0;   // N, the largest Σ f_n over all states (when held)
  double torque_fraction = 0.0;    // the largest |τ| / limit over all states and joints (when held)
  std::string tightest_joint;      // "thumb joint 2" (joints counted from 0 in each finger)
};

// `posture` at the plan (updated); `centre`: the nominal centre of mass in {O}; μ and the cone's
// edges as the plan's wrench space has them; `contact_radius` (m) the fingertips' contact
// sphere as the plan has it (PadTilt::contact_radius, 0: the tip points).
HeldForcesVerdict heldForcesAt(const HandPosture& posture, const ObjectShape& shape, const Vector3& centre,
                               double friction, int cone_edges, const HeldForces& held,
                               double contact_radius = 0.0);

// The great-circle apex of the arc from a to b (|a| = |b|, the angle between them < π).
Vector3 gravityArcApex(const Vector3& a, const Vector3& b);

}  // namespace graspd::planner
