// HandDriver: a multifingered hand with flexible joints (the DLR/HIT II: 5 fingers × 3 actuated
// joints). In: link angles q (joint encoders), motor angles θ, joint (spring) torques τ. Out:
// motor position commands θ_cmd. Joints are finger after finger, as planner_online's
// JointLayout; units rad and N·m; times CLOCK_MONOTONIC ns of this host.
//
// Per-cycle calls, from the control loop only: noexcept, allocation-free, no socket.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/cycle_status.hpp"
#include "drivers/driver.hpp"

namespace graspd::drivers {

inline constexpr int kMaxHandJoints = 32;

struct HandSample {
  int joint_count = 0;
  std::array<double, kMaxHandJoints> joint_position{};  // q, rad
  std::array<double, kMaxHandJoints> motor_position{};  // θ, rad
  std::array<double, kMaxHandJoints> joint_torque{};    // τ, N·m (positive along +q)
  std::uint32_t sequence = 0;                           // status cycles received so far
  std::int64_t receive_time_ns = 0;                     // when the newest cycle was complete
};

class HandDriver : public Driver {
 public:
  DeviceKind kind() const noexcept final { return DeviceKind::Hand; }
  virtual int jointCount() const noexcept = 0;
  // The newest complete sample (also on Stale: the last one, with its receive time).
  [[nodiscard]] virtual CycleStatus read(HandSample& out) noexcept = 0;
  // Motor position commands, jointCount() entries, rad. Sent by the I/O thread within one of its
  // cycles; the newest command replaces an unsent one.
  [[nodiscard]] virtual CycleStatus write(std::span<const double> motor_position) noexcept = 0;
};

}  // namespace graspd::drivers
