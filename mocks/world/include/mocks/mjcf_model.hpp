// The MuJoCo model (MJCF) of a mock_world scene, generated from the hand file and the world
// config, never drawn by hand, so that the two worlds hold the same hand and object:
//   - the wrist: a mocap body at the arm's start pose (MujocoSimulation moves it as ArmSimulation
//     follows the PA10 commands); each finger's base is fixed in it at the hand file's transform;
//   - each DH row a body, ^{i-1}T_i = RotX(α)·TransX(a)·RotZ(φ)·TransZ(d): the body frame is that
//     transform at q = 0 and a row driven by a joint has a hinge about its own z axis through its
//     origin (RotZ(q) commutes with TransZ(d), so RotZ(φ + q)·TransZ(d) is the body frame turned
//     about that axis); the actuated joints carry the hand file's limits, the link damping D and
//     the armature; a coupled row (ratio ≠ 0 on an actuated joint's later row) has its own hinge
//     tied to its source by an equality, q_row = ratio · q_source;
//   - the link masses as each row's inertial (a point mass there, with the inertia of a 5 mm
//     sphere so the body has one; a row without a mass gets 1 mg, as MuJoCo needs every body to
//     have some);
//   - the link capsules and the palm plates (each a convex mesh: its corners offset by ± the half
//     thickness along the plate's normal) as geoms, and on each fingertip the contact sphere of
//     fingertip_sphere.hpp (geom `<finger>_tip`, what the tactile sheet reads);
//   - the flexible joints as position actuators: force = kp·(ctrl − q) with kp the joint stiffness
//     K, ctrl the motor angle θ (MujocoSimulation moves θ at the motor speed limit), so the
//     spring torque K(θ − q) acts on the link as in the flexible-joint law;
//   - the object from the world's shape, mass and μ (MuJoCo's own inertia of a uniform solid), on
//     a free joint; the table a plane at table_height with the same μ and the rolling resistance
//     as MuJoCo's rolling friction (c_rr · ρ, a length, with ρ the object's smallest half extent:
//     the lying cylinder's radius);
//   - `option`: the time step 1 / physics.mujoco.rate_hz, gravity, elliptic cones, physics.mujoco's
//     impratio and noslip iterations (MuJoCo's soft friction creeps otherwise); contacts of condim 3
//     (a point contact with friction, the planner's model) between the hand and the object, 6 (with
//     torsion and rolling) against the table; the hand's own parts never collide with each other.
//
// Names: the wrist body `wrist`; finger bodies `<finger>_row<i>`; actuated joints
// `<finger>_<joint name>` with actuators of the same name; coupled joints `<finger>_row<i>`; the
// object body and geom `object`, the table geom `table`.
//
// Frames and units: {W} z up, {H} the wrist; m, rad, kg, N·m/rad, N·m·s/rad. Not real-time code.
#pragma once

#include <string>

#include "mocks/world_config.hpp"

namespace graspd::mocks {

// The scene's MJCF document. Throws online::InvalidInput for a hand it cannot express (a row
// driven by a joint that has no row of its own before it).
std::string mjcfFromWorld(const WorldConfig& config);

// The model's <option> and <default>: the time step, gravity, cones, impratio and noslip, and
// the classes `hand`, `object` and `table` (collision bits, condim, friction, solref), for
// scenes built beside the world's with the same contacts.
std::string mjcfPhysics(const WorldConfig& config);

// Names shared by the generator and the simulation.
std::string mjcfRowName(const std::string& finger, int row);
std::string mjcfJointName(const std::string& finger, const std::string& joint);
std::string mjcfTipName(const std::string& finger);

}  // namespace graspd::mocks
