// WorldConfig: mock_world's scene and endpoints, read from YAML (config/sim/mock_world.yaml is the
// default; keys below). Unknown keys and bad values are errors naming the key path.
//
//   hand: ../hands/dlr_hit2.yaml          # relative to the config file
//   object: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, mass: 0.1,
//            friction: 0.3, pose: {position: [x, y, z], orientation: [w, x, y, z]}}
//   table_height: 0.2275                  # optional, m in {W}
//   wrist: {position: […], orientation: […]}   # the arm's start pose
//   endpoints: {hand: unix:/tmp/…, arm: 127.0.0.1:0, tactile: 127.0.0.1:0, control: 127.0.0.1:0}
//   rates_hz: {physics: 10000, hand_status: 1000, tactile: 200, arm_state: 200}
//   physics: {engine: penalty | mujoco,   # the back end (world_physics.hpp); penalty if absent
//             normal_stiffness, normal_damping, tangential_stiffness, tangential_damping,
//                                         #   the penalty contacts (rigid_object.hpp)
//             link_damping, motor_speed, contact_radius,   # both engines
//             mujoco: {rate_hz, contact_time_constant, contact_damping_ratio, link_armature, impratio,
//                      noslip_iterations}}
//   tactile: {rows: 8, cols: 20, regions: "r,c;…", counts_per_newton, spread, noise, seed}
//   faults: ["corrupt tactile 0.01", …]   # fault-injection commands run at start
//   priority: 60                          # the world thread's SCHED_FIFO priority when
//                                         #   permitted (0: an ordinary thread); it says so if not
// Units SI; poses in {W} (z up).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "config/hand_config.hpp"
#include "config/plan_request.hpp"
#include "mocks/hand_simulation.hpp"
#include "mocks/rigid_object.hpp"
#include "mocks/tactile_simulation.hpp"

namespace graspd::mocks {

struct WorldEndpoints {
  std::string hand = "unix:/tmp/graspd-mock-hand.sock";
  std::string arm = "127.0.0.1:0";
  std::string tactile = "127.0.0.1:0";
  std::string control = "127.0.0.1:0";
};

struct WorldRates {
  double physics = 10000.0;     // Hz, the integration step
  double hand_status = 1000.0;  // Hz, CAN status cycles
  double tactile = 200.0;       // Hz, sensel frames
  double arm_state = 200.0;     // Hz, arm state frames
};

// Which physics steps the scene (world_physics.hpp).
enum class PhysicsEngine {
  Penalty,  // the project's own: penalty contacts, overdamped links (world_simulation.hpp)
  Mujoco,   // MuJoCo 2.2: soft constraints, elliptic friction cones, links with inertia
};
std::string_view toString(PhysicsEngine engine);  // "penalty", "mujoco"

// MuJoCo's contact and joint parameters (`physics.mujoco`), each MuJoCo's own meaning.
struct MujocoSettings {
  // Hz, MuJoCo's step (its own: rates_hz.physics is the penalty world's 10 kHz, which MuJoCo's
  // implicit joint damping and soft contacts do not need). A multiple of mock_world's 1 kHz tick.
  double rate = 2000.0;
  // solref[0], s: how fast a contact's penetration is pushed out. ASSUMED 4 ms: MuJoCo's 20 ms
  // default lets a fingertip sink millimetres under a grasp's newtons (the penalty world's 3 mm
  // for 10 N). MuJoCo needs it ≥ 2 time steps (2 / rate).
  double contact_time_constant = 0.004;
  double contact_damping_ratio = 1.0;  // solref[1]: critically damped, no bounce
  // kg·m² on each actuated joint: the motor-side inertia reflected through the spring is not in
  // the link; a little keeps the 15 g distal link (≈ 1e-6 kg·m²) from ringing at the step.
  // ASSUMED 1e-5, a tenth of the proximal link's own inertia.
  double link_armature = 1e-5;
  // MuJoCo's friction is a soft constraint: a pinch that holds creeps (≈ 4 mm/s for the 100 g
  // box of the tests at impratio 1). impratio makes friction stiffer than the normal; the noslip
  // solver then removes what slip remains inside the cone. ASSUMED 10 and 10 (MuJoCo's own advice
  // for grasping with elliptic cones is impratio > 1 and noslip).
  double impratio = 10.0;
  int noslip_iterations = 10;
};

struct WorldConfig {
  config::HandConfig hand;
  config::ObjectRequest object_model;  // shape, dimensions and start pose
  RigidObjectSettings object;
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  WorldEndpoints endpoints;
  WorldRates rates;
  HandSimulationSettings hand_settings;
  PhysicsEngine engine = PhysicsEngine::Penalty;
  MujocoSettings mujoco;
  TactileSimulationSettings tactile;
  std::vector<std::string> faults;
  // The world thread (physics and every stream server) runs SCHED_FIFO at this priority when the
  // process may (root, CAP_SYS_NICE, RLIMIT_RTPRIO), below graspd's I/O threads and loop, so a
  // busy machine does not stall the devices graspd listens to; 0: an ordinary thread.
  int priority = 0;
};

// Throws online::InvalidInput naming the file and key path.
WorldConfig loadWorldConfig(const std::string& path);
WorldConfig parseWorldConfig(const config::Json& document, const std::string& base_dir);

}  // namespace graspd::mocks
