// CycleStatus: what a per-cycle call of planner_online reports to the control loop.
//
// The real-time side has one error regime: per-cycle calls (the flexible-joint law, finger
// kinematics, contact stop) are noexcept, never allocate and return one of these instead of
// throwing; the loop acts on it (hold the last command, fault the grasp). Bad configuration
// never gets this far: constructors refuse it with InvalidInput naming the field.
#pragma once

#include <cstdint>
#include <string_view>

namespace graspd::online {

enum class [[nodiscard]] CycleStatus : std::uint8_t{
    Ok,              // outputs written
    WrongSize,       // a span's length does not match the configured layout; nothing written
    NonFiniteInput,  // NaN or ±∞ among the inputs; nothing written
};

constexpr std::string_view toString(CycleStatus status) noexcept {
  switch (status) {
    case CycleStatus::Ok:
      return "ok";
    case CycleStatus::WrongSize:
      return "wrong_size";
    case CycleStatus::NonFiniteInput:
      return "non_finite_input";
  }
  return "unknown";
}

}  // namespace graspd::online
