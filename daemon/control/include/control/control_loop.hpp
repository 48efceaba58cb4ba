// ControlLoop: one period of graspd's control loop (design.md "Threads of graspd"), as a plain
// object that the loop thread calls once per deadline and tests call directly:
//
//   1. take the newest LoopCommand and ForceSetpoint (ToRtBuffer, lock-free);
//   2. read the newest sample of the hand, the tactile sheet and the arm;
//   3. per finger: centre of force of its 4 × 4 region, debounced contact, the contact point
//      on the fingertip cloud (eq. 6.1), contact stop while closing (seed §6.1 step 3);
//   3a. every sample checked against the device's model before anything uses it
//      (sample_check.hpp): a sample outside is a bad_sample fault and is not used;
//   4. faults: a driver fault or stale data (a loop that woke late by L first gives the links L
//      to catch up), sustained overruns, torque beyond limits, contact
//      lost or slipping while holding, repeated hand write failures, a motor or link that does
//      not follow — latched with what they are about (FaultDetail), the commands held;
//   5. the commands of the mode: hold, move, close, or the flexible-joint law
//      θ = q + K⁻¹(g(q) + J_iᵀ f) toward the worker's forces (docs/online-control.md);
//   6. limits on every command: |K(θ − q)| ≤ margin · τ_max, motor speed, and the joint limits
//      last (command_limiter.hpp); a NaN anywhere in its inputs is a bad_sample, never a command;
//   7. write the commands, publish a LoopSnapshot, record the cycle in the flight recorder.
//
// Real-time: cycle() is noexcept, allocates nothing, takes no lock, does no I/O and runs in
// time bounded by the (fixed) joint and finger counts. The constructor validates and may throw
// online::InvalidInput naming the setting. Units: rad, N, N·m, m, s; forces and points in {H}.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "control/command_limiter.hpp"
#include "control/fingertip_contacts.hpp"
#include "control/flight_recorder.hpp"
#include "control/loop_interface.hpp"
#include "control/sample_check.hpp"
#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"
#include "planner_online/contact_stop.hpp"
#include "planner_online/flexible_joint_law.hpp"
#include "planner_online/hand_model.hpp"
#include "rt/rt_log_queue.hpp"
#include "rt/triple_buffer.hpp"

namespace graspd::control {

struct ControlLoopSettings {
  double period = 1e-3;                 // s, one cycle (1 kHz nominal)
  CommandLimits limits;                 // joint limits, speed, torque (command_limiter.hpp)
  FingertipContactSettings contact;     // tactile detection and mapping
  double torque_residual_threshold = 0.0;  // N·m for contact stop, 0: tactile only
  double stop_kept_deflection = 0.0;    // [0, 1] of the spring's deflection a stopped finger keeps
  double force_ramp_time = 0.5;         // s over which the first forces of a grasp grow from 0 to full
  double reach_tolerance = 1e-3;        // rad: a closing finger's command counts as arrived
  // Sustained overruns, as a leaky bucket: every missed deadline adds one, every cycle drains
  // overrun_drain; Overrun when the bucket passes overrun_budget. A lone stall of the machine
  // (tens of ms on a shared VM) is absorbed; a loop that misses every other deadline faults in
  // about 2·budget cycles.
  double overrun_budget = 100.0;        // missed deadlines
  double overrun_drain = 0.02;          // per cycle (2 % of the deadlines may be missed for ever)
  int torque_fault_cycles = 20;         // cycles in a row the law is torque-clamped → TorqueLimit
  double slip_distance = 0.008;         // m on the fingertip from where holding began → Slip
  int lost_cycles = 50;                 // cycles without tactile contact and torque → ContactLost
  double lost_torque_fraction = 0.3;    // of the contact torque the forces ask for
  // The plausibility bounds of every sample (sample_check.hpp). The hand's joint count and limits
  // are filled in from the hand model; the rest comes from the configuration's plausibility.
  SampleBounds samples;
  // Hand write() refusals (InvalidCommand, Fault) in a row before hand_link latches (a hand that
  // takes no commands while it still reports): 10 cycles, 10 ms at 1 kHz. A Stale write (the
  // link is down) is the read side's to judge, with the driver's stale time.
  int write_failure_cycles = 10;
  // Tracking (the hand file's `tracking`): a motor farther than motor_tracking_error from its
  // command, or a free finger's link farther than link_tracking_error from its motor, for
  // tracking_time in a row, is a Tracking fault naming the joint.
  double motor_tracking_error = 0.0873;  // rad (5°): the motor lags a 60°/s command by ~0.1°
  double link_tracking_error = 0.349;    // rad (20°): a free link deflects its spring by ~1°
  double tracking_time = 0.3;            // s
};

// The buffers the loop reads and writes (owned by the daemon, shared with the other threads).
struct LoopChannels {
  rt::ToRtBuffer<LoopCommand>* command = nullptr;
  rt::ToRtBuffer<ForceSetpoint>* forces = nullptr;
  rt::FromRtBuffer<LoopSnapshot>* to_supervisor = nullptr;
  rt::FromRtBuffer<LoopSnapshot>* to_worker = nullptr;
  rt::FromRtBuffer<LoopSnapshot>* to_status = nullptr;  // may be null: the status publisher (DDS)
  FlightRecorder* recorder = nullptr;   // may be null
  rt::RtLogQueue* log = nullptr;        // may be null
};

struct LoopDrivers {
  drivers::HandDriver* hand = nullptr;
  drivers::TactileDriver* tactile = nullptr;
  drivers::ArmDriver* arm = nullptr;
};

class ControlLoop {
 public:
  // hand: the model (its FingerKinematics and joint limits); stiffness per joint (JointLayout
  // order), N·m/rad; torque_limits the same, N·m.
  ControlLoop(const online::HandModel& hand, const std::vector<double>& stiffness,
              const std::vector<double>& torque_limits, const online::FingertipCloud& cloud,
              ControlLoopSettings settings, LoopDrivers drivers, LoopChannels channels);

  // One period. now_ns: CLOCK_MONOTONIC; missed_before: deadlines skipped before this cycle
  // (rt::CycleTiming); wake_latency_ns and the previous cycle's execution for the recorder.
  void cycle(std::int64_t now_ns, std::uint64_t missed_before, std::int64_t wake_latency_ns) noexcept;

  const LoopSnapshot& snapshot() const noexcept { return snapshot_; }
  int jointCount() const noexcept { return layout_.jointCount(); }

 private:
  void takeCommand() noexcept;
  void readDevices() noexcept;
  void checkFaults(std::uint64_t missed_before, std::int64_t now_ns) noexcept;
  void checkHeldContacts() noexcept;
  void latch(LoopFault fault, int finger = -1, const FaultDetail& detail = {}) noexcept;
  bool accepted(const FaultDetail& check) noexcept;  // false (and bad_sample) when it failed
  void checkLink(LoopFault fault, drivers::DeviceKind device, drivers::CycleStatus status, bool& seen,
                 std::int64_t receive_ns, std::int64_t now_ns) noexcept;
  void checkTracking() noexcept;
  void writeCommands() noexcept;
  void computeCommands(std::int64_t now_ns) noexcept;
  void closeFingers(std::int64_t now_ns) noexcept;
  void moveToward() noexcept;
  bool applyForceLaw(std::int64_t now_ns) noexcept;
  void publish(std::int64_t now_ns, std::int64_t wake_latency_ns) noexcept;

  online::JointLayout layout_;
  ControlLoopSettings settings_;
  LoopDrivers drivers_;
  LoopChannels channels_;
  online::FlexibleJointLaw law_;
  online::ContactStopDetector contact_stop_;
  FingertipContacts contacts_;
  CommandLimiter limiter_;
  SampleCheck samples_;

  LoopCommand command_;
  ForceSetpoint forces_;
  drivers::HandSample hand_{};
  drivers::TactileSample tactile_{};
  LoopSnapshot snapshot_{};
  JointArray output_{};     // the motor commands being sent
  JointArray desired_{};    // before limits
  JointArray rate_share_{}; // per joint, its share of the command's speed (1 unsynchronised)
  std::array<Point3, kMaxFingers> hold_reference_{};  // contacts in the tip frame when holding began
  std::array<int, kMaxFingers> lost_streak_{};
  std::array<online::Vector3, kMaxFingers> law_forces_{};
  bool holding_started_ = false;
  std::uint64_t force_ramp_cycles_ = 0;  // cycles of forces applied since Force mode began
  bool seen_hand_ = false, seen_tactile_ = false, seen_arm_ = false;  // each has delivered once
  double overrun_bucket_ = 0.0;
  std::int64_t stale_grace_until_ns_ = 0;  // no stale-link fault before this (after a late wake)
  int torque_streak_ = 0;
  int write_failure_streak_ = 0;
  bool hand_plausible_ = false;  // this cycle's hand sample passed its checks
  bool last_write_ok_ = false;   // the commands in output_ reached the driver last cycle
  int tracking_cycles_ = 1;
  std::array<int, kMaxJoints> motor_lag_streak_{}, link_lag_streak_{};
  drivers::ArmSample arm_read_{};  // the newest arm sample, before its checks
  std::uint64_t cycle_ = 0;
  std::uint64_t fault_generation_ = 0;  // the command in force when the fault latched
};

}  // namespace graspd::control
