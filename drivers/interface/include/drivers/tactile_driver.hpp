// TactileDriver: tactile arrays on the fingertips (Tekscan sheets through the Windows bridge).
// The sample is the newest frame of raw 8-bit sensels, and each fingertip's 4 × 4 active
// region cut out of it (which sensels form each region is configuration), row-major as
// planner_online's tactile_centroid.hpp expects. Times CLOCK_MONOTONIC ns of this host; the
// bridge's own clock is passed through for rate and gap checks only.
//
// Per-cycle call, from the control loop only: noexcept, allocation-free, no socket.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/cycle_status.hpp"
#include "drivers/driver.hpp"

namespace graspd::drivers {

inline constexpr int kMaxFingertips = 8;
inline constexpr int kMaxTactileSensels = 64 * 64;

struct TactileSample {
  int fingertip_count = 0;
  std::array<std::array<std::uint8_t, 16>, kMaxFingertips> fingertips{};  // 4 × 4, row-major
  int rows = 0;
  int cols = 0;
  std::array<std::uint8_t, kMaxTactileSensels> sensels{};  // the whole frame, rows·cols used
  std::uint64_t bridge_time_ns = 0;
  std::uint32_t sequence = 0;
  std::int64_t receive_time_ns = 0;
};

class TactileDriver : public Driver {
 public:
  DeviceKind kind() const noexcept final { return DeviceKind::Tactile; }
  [[nodiscard]] virtual CycleStatus read(TactileSample& out) noexcept = 0;
};

}  // namespace graspd::drivers
