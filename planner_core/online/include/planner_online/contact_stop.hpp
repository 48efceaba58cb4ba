// ContactStopDetector: stops each finger where it touches the object (seed §6.1 step 3,
// §7.2.2 step 3). Per finger, on the first cycle its tactile contact is reported (already
// debounced by ContactDetector) — or, optionally, its joint-torque residual exceeds a threshold —
// the commanded motor positions of that finger are frozen, and an event records which finger,
// when, and why. Frozen where: θ_frozen = q + r·(θ_cmd − q) per joint, q the link angle and θ_cmd
// the command of that cycle. r = 1 keeps the command (the thesis's literal "stop"); with a flexible
// joint the command leads the link by the spring's deflection, so the stopped finger keeps
// pressing with the force it had built up, and a light object on a table slides away before the
// last finger arrives. r = 0 lets the spring go slack: the finger rests where it touched.
//
// Motor commands follow the hand's JointLayout (joint_layout.hpp), the same layout the
// flexible-joint law writes. Units: rad, N·m, s.
// Real-time safe: the constructor validates the configuration (throws InvalidInput naming the
// field); update() is noexcept, allocation-free, fixed-size state.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "planner_online/cycle_status.hpp"
#include "planner_online/joint_layout.hpp"

namespace graspd::online {

class ContactStopDetector {
 public:
  enum class Cause : std::uint8_t { None, Tactile, TorqueResidual };
  struct Event {
    Cause cause = Cause::None;
    std::uint64_t cycle = 0;
    double time_s = 0.0;
  };
  struct Config {
    JointLayout layout;  // the hand's joints, finger after finger
    // N·m: a finger stops when max_k |τ_measured − τ_expected| of its joints exceeds this;
    // 0 (nominal) disables the torque trigger and leaves tactile contact alone to stop fingers.
    double torque_residual_threshold = 0.0;
    // r in [0, 1] (above): the share of the spring's deflection at contact a stopped finger keeps;
    // 1 (nominal) freezes the command. Used only when update() is given the link angles.
    double kept_deflection = 1.0;
  };

  explicit ContactStopDetector(Config config);
  void reset() noexcept;

  // One control cycle. tactile_contact: one flag per finger; torque_residual: per finger the
  // largest |τ_measured − τ_expected| (N·m), or empty when not available; motor_command:
  // layout().jointCount() values, overwritten with the frozen values for stopped fingers;
  // link_position: the measured link angles q (rad, jointCount() values), or empty to freeze
  // the command as it is. WrongSize changes nothing. The fingers that stopped in this cycle:
  // newlyStopped().
  [[nodiscard]] CycleStatus update(std::uint64_t cycle, double time_s,
                                   std::span<const bool> tactile_contact,
                                   std::span<const double> torque_residual,
                                   std::span<double> motor_command,
                                   std::span<const double> link_position = {}) noexcept;

  const JointLayout& layout() const noexcept { return config_.layout; }
  // Bit f set: finger f stopped in the last update().
  std::uint32_t newlyStopped() const noexcept { return newly_stopped_; }
  bool stopped(int finger) const noexcept { return events_[finger].cause != Cause::None; }
  bool allStopped() const noexcept;
  const Event& event(int finger) const noexcept { return events_[finger]; }

 private:
  Config config_;
  std::uint32_t newly_stopped_ = 0;
  std::array<Event, JointLayout::kMaxFingers> events_{};
  std::array<std::array<double, JointLayout::kMaxJointsPerFinger>, JointLayout::kMaxFingers>
      frozen_{};
};

std::string_view toString(ContactStopDetector::Cause cause) noexcept;

}  // namespace graspd::online
