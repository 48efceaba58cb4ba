// ContactStopDetector: stops each finger where it touches the object (seed §6.1 step 3,
// §7.2.2 step 3). Per finger, on the first cycle its tactile contact is reported (already
// debounced by ContactDetector) — or, optionally, its joint-torque residual exceeds a threshold —
// the commanded motor positions of that finger are frozen at their values of that cycle, and an
// event records which finger, when, and why.
//
// Real-time safe: fixed-size state, no allocation, no exceptions. Units: rad, N·m, s.
#pragma once

#include <array>
#include <cstdint>

namespace graspd::planner {

class ContactStopDetector {
 public:
  static constexpr int kMaxFingers = 8;
  static constexpr int kMaxJointsPerFinger = 4;

  enum class Cause : std::uint8_t { None, Tactile, TorqueRise };
  struct Event {
    Cause cause = Cause::None;
    std::uint64_t cycle = 0;
    double time_s = 0.0;
  };
  struct Config {
    int fingers = 5;
    int joints_per_finger = 3;
    double torque_rise = 0.0;  // N·m; ≤ 0 disables the torque trigger
  };

  explicit ContactStopDetector(Config config) noexcept;
  void reset() noexcept;

  // One control cycle. tactile_contact: one flag per finger; torque_residual: per finger the
  // largest |τ_measured − τ_expected| (nullptr when not available); motor_command:
  // fingers × joints_per_finger values, overwritten with the frozen values for stopped fingers.
  // Returns a bit mask of the fingers that stopped in this cycle.
  std::uint32_t update(std::uint64_t cycle, double time_s, const bool* tactile_contact,
                       const double* torque_residual, double* motor_command) noexcept;

  bool stopped(int finger) const noexcept { return events_[finger].cause != Cause::None; }
  bool allStopped() const noexcept;
  const Event& event(int finger) const noexcept { return events_[finger]; }

 private:
  Config config_;
  std::array<Event, kMaxFingers> events_{};
  std::array<std::array<double, kMaxJointsPerFinger>, kMaxFingers> frozen_{};
};

}  // namespace graspd::planner
