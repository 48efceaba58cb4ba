// MockWorld: the simulated world as a service — WorldSimulation stepped in real time on its own
// thread (1 kHz ticks, the physics sub-stepped inside each), speaking the three wire formats on
// its endpoints (hand on CAN, arm and tactile bridge on TCP) and taking fault-injection
// commands on a control socket (TCP, one line per command, answered "ok" or "error: …").
//
// Fault-injection commands (also accepted from the config's `faults` and from inject()):
//   silence hand|arm|tactile on|off     stop / resume a stream
//   drop arm|tactile P                  lose each outgoing frame with probability P
//   delay arm|tactile MS                hold every outgoing frame MS milliseconds
//   corrupt arm|tactile P               flip one random bit in a frame with probability P
//   truncate arm|tactile                send half of the next frame, then drop the connection
//   disconnect arm|tactile MS           drop the connection and refuse new ones for MS ms
//   can_error                           send a SocketCAN error frame (bus-off)
//   hand_fault CODE                     a hand fault frame, and the heartbeat in state fault
//   arm_fault CODE                      the arm goes to mode fault with CODE
//   bridge_status ok|sensor_lost|overload
//   freeze JOINT on|off                 the link of actuated joint JOINT stops moving
//   load JOINT TORQUE                   an external torque on the link of JOINT (N·m, |τ| ≤ 5;
//                                       positive closes): what makes the loop's torque_limit trip
//   push FX FY FZ TX TY TZ SECONDS      an external wrench on the object ({W}, N, N·m)
//   place                               the object back at its configured pose, at rest
//   clear                               every fault off (the arm reset to stopped; the bridge
//                                       state is sent again only by bridge_status)
//   state                               (control socket) one JSON line of the world's state:
//                                       its engine, time, object, wrist, arm, contacts, the
//                                       hand's other contacts (world_physics.hpp), joints
#pragma once

#include <atomic>
#include <istream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mocks/stream_server.hpp"
#include "mocks/world_config.hpp"
#include "mocks/world_physics.hpp"
#include "wire/can_protocol.hpp"

namespace graspd::mocks {

struct WorldSnapshot {
  double time = 0.0;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();
  Vector3 object_velocity = Vector3::Zero();
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  std::vector<double> joint_position, motor_position, joint_torque, motor_command;
  std::vector<ContactState> contacts;
  HandPartContacts hand_parts;  // links, palm or pads touching what the sheet cannot see
  std::uint64_t hand_commands = 0;  // command frames received
  std::uint64_t arm_commands = 0;
  std::uint64_t arm_bad_commands = 0;  // command bytes that failed framing or payload checks
  std::uint64_t arm_clients = 0;
  std::uint64_t tactile_clients = 0;
  bool hand_connected = false, arm_connected = false, tactile_connected = false;  // a client now
  std::uint64_t hand_frames_dropped = 0;  // status frames graspd's full receive queue refused
};

class MockWorld {
 public:
  explicit MockWorld(const WorldConfig& config);
  ~MockWorld();
  MockWorld(const MockWorld&) = delete;
  MockWorld& operator=(const MockWorld&) = delete;

  void start();
  void stop();

  // The endpoints as clients use them (ports resolved).
  std::string handEndpoint() const { return hand_.endpoint(); }
  std::string armEndpoint() const { return arm_endpoint_; }
  std::string tactileEndpoint() const { return tactile_endpoint_; }
  std::string controlEndpoint() const { return control_endpoint_; }

  // Runs a fault-injection command on the world's thread at its next tick; returns "ok" or
  // "error: …" (throws nothing). Thread-safe.
  std::string inject(const std::string& command);
  WorldSnapshot snapshot() const;

  // Direct access for tests, only while stopped.
  WorldPhysics& simulation() { return *sim_; }

 private:
  void run();
 public:
  // What the world thread got of its priority (config `priority`), once it has started.
  std::string schedulingReport() const;
 private:
  void tick(std::int64_t now_ns, std::uint64_t tick_index);
  void serviceHand(std::uint64_t tick_index);
  void serviceArm(std::int64_t now_ns, std::uint64_t tick_index);
  void serviceTactile(std::int64_t now_ns, std::uint64_t tick_index);
  void serviceControl(std::int64_t now_ns);
  std::string execute(const std::string& command, std::int64_t now_ns);
  std::string executeStreamFault(const std::string& verb, std::istream& in, std::int64_t now_ns);
  std::string executeDeviceFault(const std::string& verb, std::istream& in);
  std::string executeWorldFault(const std::string& verb, std::istream& in);
  std::string stateJson() const;
  void publishSnapshot();

  WorldConfig config_;
  std::unique_ptr<WorldPhysics> sim_;  // the back end the config's physics.engine names
  CanHandServer hand_;
  TcpStreamServer arm_;
  TcpStreamServer tactile_;
  transport::SocketFd control_listener_;
  std::vector<transport::SocketFd> control_clients_;
  std::vector<std::string> control_buffers_;
  std::string arm_endpoint_, tactile_endpoint_, control_endpoint_;
  wire::can::CanIdMap id_map_;
  wire::can::CanCounters can_counters_;
  std::vector<double> motor_command_;
  std::uint8_t status_cycle_ = 0;
  std::uint16_t heartbeat_counter_ = 0;
  wire::can::HandState hand_state_ = wire::can::HandState::Operational;
  std::uint8_t hand_error_ = 0;
  wire::tactile::BridgeStatus bridge_status_;
  bool send_bridge_status_ = false;
  std::uint64_t hand_commands_ = 0, arm_commands_ = 0;
  wire::DecodeCounters arm_command_errors_;

  mutable std::mutex mutex_;  // guards pending_, replies_ and snapshot_ (world thread ↔ others)
  std::vector<std::pair<std::uint64_t, std::string>> pending_;
  std::vector<std::pair<std::uint64_t, std::string>> replies_;
  std::uint64_t next_request_ = 1;
  WorldSnapshot snapshot_;
  std::atomic<bool> running_{false};
  mutable std::mutex report_mutex_;
  std::string scheduling_report_;
  std::thread thread_;
};

}  // namespace graspd::mocks
