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
//   physics: {normal_stiffness, normal_damping, tangential_stiffness, tangential_damping,
//             link_damping, motor_speed, contact_radius}
//   tactile: {rows: 8, cols: 20, regions: "r,c;…", counts_per_newton, spread, noise, seed}
//   faults: ["corrupt tactile 0.01", …]   # fault-injection commands run at start
//   priority: 60                          # the world thread's SCHED_FIFO priority when
//                                         #   permitted (0: an ordinary thread); it says so if not
// Units SI; poses in {W} (z up).
#pragma once

#include <string>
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

struct WorldConfig {
  config::HandConfig hand;
  config::ObjectRequest object_model;  // shape, dimensions and start pose
  RigidObjectSettings object;
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  WorldEndpoints endpoints;
  WorldRates rates;
  HandSimulationSettings hand_settings;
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
