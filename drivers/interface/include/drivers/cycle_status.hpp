// What a driver's per-cycle call tells the control loop. Returned by read()/write() and the arm
// commands; the loop acts on it (docs/faults.md, in the daemon issue):
//   Ok              fresh data read / command accepted
//   Stale           no new data within the driver's stale_after bound (or not connected); the
//                   sample holds the last values received, with their receive time
//   Fault           the device reported a fault (error frame, fault state) or the driver is not
//                   active; recover() on the supervisor clears it
//   InvalidCommand  the command had the wrong size, a non-finite value or one outside the wire
//                   range; nothing was sent
#pragma once

namespace graspd::drivers {

enum class [[nodiscard]] CycleStatus { Ok, Stale, Fault, InvalidCommand };

constexpr const char* toString(CycleStatus status) noexcept {
  switch (status) {
    case CycleStatus::Ok: return "ok";
    case CycleStatus::Stale: return "stale";
    case CycleStatus::Fault: return "fault";
    case CycleStatus::InvalidCommand: return "invalid_command";
  }
  return "unknown";
}

}  // namespace graspd::drivers
