// What crosses the control loop's boundary, each way through an rt/ buffer: LoopCommand (the
// supervisor's sequencer → the loop: what the hand should do), ForceSetpoint (the worker → the
// loop: the newest robust contact forces) and LoopSnapshot (the loop → the supervisor and the
// worker: what the loop saw and did in its newest cycle). All fixed-size and trivially copyable,
// so the loop copies them without allocating.
//
// Frames and units: joint vectors finger after finger (planner_online's JointLayout), rad, N·m;
// forces and contact points in the hand frame {H}, N and m; times CLOCK_MONOTONIC ns.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "drivers/arm_driver.hpp"
#include "drivers/cycle_status.hpp"
#include "drivers/hand_driver.hpp"
#include "planner_online/joint_layout.hpp"

namespace graspd::control {

inline constexpr int kMaxJoints = drivers::kMaxHandJoints;
inline constexpr int kMaxFingers = online::JointLayout::kMaxFingers;
inline constexpr int kMaxJointsPerFinger = online::JointLayout::kMaxJointsPerFinger;

using JointArray = std::array<double, kMaxJoints>;
using Point3 = std::array<double, 3>;

// What the loop does with the motor commands.
enum class HandMode : std::uint8_t {
  Hold,    // keep the commands where they are
  MoveTo,  // toward `target` at `speed` (pre-shaping, the slow opening of a safe state)
  Close,   // toward `target` at `speed`, each finger frozen on its own tactile contact
  Force,   // the flexible-joint law toward the worker's newest ForceSetpoint
};
std::string_view toString(HandMode mode) noexcept;

struct LoopCommand {
  std::uint64_t generation = 0;  // increases with every new command; the loop acts on a change
  HandMode mode = HandMode::Hold;
  JointArray target{};           // rad (MoveTo, Close)
  double speed = 0.0;            // rad/s toward target, capped by the loop's motor speed limit
  // MoveTo, Close: every joint arrives at the same time — `speed` is the joint with the
  // farthest to go, the others slower in proportion (fingers touch together, not one by one).
  bool synchronized = false;
  // Close with `synchronized`: every joint reaches `arrive_together` (rad: the planned contact
  // posture) at the same moment instead of `target`, and goes on at its rate toward `target`.
  // Each finger may then overshoot its planned contact by its own margin (a finger with little
  // travel would otherwise get a sliver of the overshoot) while the fingers still touch together.
  bool has_arrive_together = false;
  JointArray arrive_together{};
  bool clear_fault = false;      // a reset: forget the latched fault (the device must be healthy)
  bool watch_contacts = false;   // holding: contact lost and slip are faults
  std::uint64_t min_force_task = 0;  // Force: only setpoints of this force task or a newer one
  std::uint8_t sequencer_state = 0;  // for the flight recorder only
};

struct ForceSetpoint {
  std::uint64_t generation = 0;  // 0: none yet
  std::uint64_t task_id = 0;     // the worker's force task it answers (worker/held_grasp_forces.hpp)
  int finger_count = 0;
  std::array<Point3, kMaxFingers> force{};  // desired force of each fingertip on the object, {H}, N
  std::int64_t contact_time_ns = 0;  // the snapshot of contacts these forces were solved for
  // The link angles (rad, the hand's joint layout) of that snapshot: the posture the forces were
  // solved for. The loop evaluates the flexible-joint law there, as the seed does "for a given q
  // (after contact detection)" (§7.3.3), so the joint springs also hold the fingers at it.
  JointArray link_reference{};
};

// Why the loop went to its safe state (it holds the motor commands where they are).
enum class LoopFault : std::uint8_t {
  None,
  HandLink,      // the hand driver reported fault or stale data
  TactileLink,   // tactile data stale or faulted while closing or holding
  ArmLink,       // the arm driver reported fault or stale data
  Overrun,       // sustained missed deadlines (overrun_budget, control_loop.hpp)
  TorqueLimit,   // the law asked for more than the torque limit for torque_fault_cycles
  ContactLost,   // a held finger lost tactile contact and its contact torque
  Slip,          // a held contact moved across the fingertip beyond slip_distance
  BadSample,     // a driver sample outside the device's model (sample_check.hpp), or a NaN
                 // reaching the law or the limiter
  Tracking,      // a motor that does not follow its command, or a link that does not follow
                 // its free motor, beyond the hand file's tracking bounds for their time
};
std::string_view toString(LoopFault fault) noexcept;

// Which value of which sample (or which stage of the loop) a fault is about.
enum class FaultField : std::uint8_t {
  None,
  JointCount,       // hand: a sample with another joint count than the hand model's
  LinkAngle,        // hand: q, rad
  MotorAngle,       // hand: θ, rad
  JointTorque,      // hand: τ, N·m
  ArmJointAngle,    // arm: joint angle, rad
  ArmPosition,      // arm: wrist position, m (the distance from limits.workspace's centre)
  ArmOrientation,   // arm: the quaternion's norm
  TactileCount,     // tactile: a fingertip sensel, raw counts
  TactileRows,      // tactile: the frame's rows
  TactileCols,      // tactile: the frame's columns
  TactileRegions,   // tactile: the fingertip count
  LinkStatus,       // a driver's read() said fault or stale (the driver's text says why)
  HandWrite,        // hand: write() failed for write_failure_cycles cycles in a row
  MotorCommand,     // the limiter's input: a measured angle, previous or desired command
  ForceLaw,         // the flexible-joint law's input (a NaN force, gravity or posture)
  MotorTracking,    // |θ_cmd − θ|, rad
  LinkTracking,     // |θ − q| of a free finger, rad
  Torque,           // the law's torque window, joint
};
std::string_view toString(FaultField field) noexcept;

// What a latched fault is about, beyond its kind: the device, field, index and value of a bad
// sample, the joint of a tracking or torque fault, a link's status and how long its last good
// sample was ago. Plain data, written by the loop when it latches.
struct FaultDetail {
  bool has_device = false;
  drivers::DeviceKind device = drivers::DeviceKind::Hand;
  FaultField field = FaultField::None;
  int index = -1;                 // the joint, fingertip or sensel; −1 if none
  double value = 0.0;             // the value that failed (SI, as the field says)
  double bound = 0.0;             // the bound it broke (same unit)
  drivers::CycleStatus status = drivers::CycleStatus::Ok;  // LinkStatus, HandWrite: the driver's
  std::int64_t sample_age_ns = -1;  // LinkStatus: now − the last good sample's receive time
};

struct FingerState {
  bool contact = false;          // debounced tactile contact
  bool stopped = false;          // frozen by contact stop (Close)
  bool reached_target = false;   // Close: at its target without contact
  double load = 0.0;             // raw tactile units above the noise floor
  double centroid_x = 0.0, centroid_y = 0.0;  // m, array coordinates
  bool point_valid = false;
  Point3 point{};                // the tactile contact point mapped onto the fingertip, {H}, m
  Point3 point_in_tip{};         // the same point in the fingertip frame, m (slip is measured here)
  std::uint64_t stop_cycle = 0;
};

struct LoopSnapshot {
  std::uint64_t cycle = 0;
  std::int64_t time_ns = 0;
  std::uint64_t command_generation = 0;  // the command in force
  std::uint64_t force_generation = 0;    // the setpoint in force (Force mode)
  HandMode mode = HandMode::Hold;
  LoopFault fault = LoopFault::None;
  int fault_finger = -1;         // the finger a contact fault is about, −1 if none
  FaultDetail fault_detail;      // what the fault is about (device, field, value)
  bool hand_ready = false;       // a hand sample has been seen and the commands initialised
  int joint_count = 0, finger_count = 0;
  JointArray joint_position{}, motor_position{}, joint_torque{}, motor_command{};
  std::array<FingerState, kMaxFingers> fingers{};
  std::int64_t tactile_time_ns = 0;  // receive time of the tactile frame used
  std::int64_t tactile_receive_ns = 0;  // receive time of the newest tactile frame read
  std::int64_t hand_time_ns = 0;     // receive time of the newest hand sample read
  drivers::CycleStatus hand_status = drivers::CycleStatus::Stale;
  drivers::CycleStatus tactile_status = drivers::CycleStatus::Stale;
  drivers::CycleStatus arm_status = drivers::CycleStatus::Stale;
  drivers::ArmSample arm;
  std::uint64_t missed_deadlines = 0;     // total, as the loop saw them
  std::int64_t contact_to_force_ns = -1;  // contact snapshot → the setpoint taken, last one
  std::uint64_t hand_write_failures = 0;
  std::uint64_t bad_samples = 0;          // samples refused (each device, every cycle it failed)
};

}  // namespace graspd::control
