// Driver: the lifecycle every device driver shares (after ros2_control's hardware interfaces):
//
//   Unconfigured --configure--> Inactive --activate--> Active --deactivate--> Inactive
//        any ------------------------enterFault(cause)-------------> Fault --recover--> Inactive
//        any ---shutdown---> Finalized
//
// Two error regimes with one boundary. The lifecycle calls here run on the supervisor thread:
// they may block (connect, join a thread), allocate and return a LifecycleResult with a message.
// The per-cycle calls of the typed interfaces (hand_driver.hpp, arm_driver.hpp,
// tactile_driver.hpp) are noexcept, allocation-free, never touch a socket and return
// CycleStatus. A driver exchanges with its own I/O thread through rt/ buffers.
//
// Thread use: lifecycle calls and diagnostics() from one supervisor thread; state() from any.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "drivers/driver_parameters.hpp"

namespace graspd::drivers {

enum class LifecycleState : std::uint8_t { Unconfigured, Inactive, Active, Fault, Finalized };

constexpr const char* toString(LifecycleState state) noexcept {
  switch (state) {
    case LifecycleState::Unconfigured: return "unconfigured";
    case LifecycleState::Inactive: return "inactive";
    case LifecycleState::Active: return "active";
    case LifecycleState::Fault: return "fault";
    case LifecycleState::Finalized: return "finalized";
  }
  return "unknown";
}

enum class DeviceKind : std::uint8_t { Hand, Arm, Tactile };

constexpr const char* toString(DeviceKind kind) noexcept {
  switch (kind) {
    case DeviceKind::Hand: return "hand";
    case DeviceKind::Arm: return "arm";
    case DeviceKind::Tactile: return "tactile";
  }
  return "unknown";
}

struct LifecycleResult {
  bool ok = true;
  std::string message;  // why it failed (names the parameter, endpoint or errno), or a note
  static LifecycleResult success(std::string note = {}) { return {true, std::move(note)}; }
  static LifecycleResult failure(std::string why) { return {false, std::move(why)}; }
};

// Counters by kind and the link's state, for logs and the status topic (supervisor side).
struct DriverDiagnostics {
  bool connected = false;
  std::string endpoint;
  std::string fault;  // the device's last fault in its own terms, empty if none
  std::uint64_t reconnects = 0;       // connections after the first
  std::int64_t last_sample_ns = 0;    // CLOCK_MONOTONIC of the last good sample, 0: never
  std::int64_t silent_ns = 0;         // how long the I/O thread has listened without one
  std::int64_t worst_gap_ns = 0;      // the longest time between two good samples
  std::vector<std::pair<std::string, std::uint64_t>> decode_errors;  // by kind, since activation
  std::vector<std::pair<std::string, std::uint64_t>> counters;       // everything else
};

class Driver {
 public:
  virtual ~Driver() = default;
  Driver() = default;
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  virtual DeviceKind kind() const noexcept = 0;
  virtual DriverDiagnostics diagnostics() const = 0;

  LifecycleState state() const noexcept { return state_.load(std::memory_order_acquire); }

  LifecycleResult configure(const DriverParameters& parameters) {
    if (state() != LifecycleState::Unconfigured) return wrongState("configure");
    try {
      LifecycleResult r = onConfigure(parameters);
      if (r.ok) setState(LifecycleState::Inactive);
      return r;
    } catch (const ParameterError& e) {
      return LifecycleResult::failure(std::string("parameter ") + e.what());
    } catch (const std::exception& e) {
      return LifecycleResult::failure(std::string("configure: ") + e.what());
    }
  }
  LifecycleResult activate() {
    if (state() != LifecycleState::Inactive) return wrongState("activate");
    LifecycleResult r = onActivate();
    if (r.ok) setState(LifecycleState::Active);
    return r;
  }
  LifecycleResult deactivate() {
    if (state() != LifecycleState::Active) return wrongState("deactivate");
    LifecycleResult r = onDeactivate();
    if (r.ok) setState(LifecycleState::Inactive);
    return r;
  }
  // From Inactive or Active: stop exchanging with the device, hold it safe; the cause is kept.
  LifecycleResult enterFault(std::string cause) {
    const LifecycleState s = state();
    if (s == LifecycleState::Unconfigured || s == LifecycleState::Finalized) return wrongState("enterFault");
    if (s == LifecycleState::Active) (void)onDeactivate();
    fault_cause_ = std::move(cause);
    setState(LifecycleState::Fault);
    return LifecycleResult::success();
  }
  LifecycleResult recover() {
    if (state() != LifecycleState::Fault) return wrongState("recover");
    LifecycleResult r = onRecover();
    if (r.ok) {
      fault_cause_.clear();
      setState(LifecycleState::Inactive);
    }
    return r;
  }
  LifecycleResult shutdown() {
    if (state() == LifecycleState::Finalized) return LifecycleResult::success("already finalized");
    if (state() == LifecycleState::Active) (void)onDeactivate();
    LifecycleResult r = onShutdown();
    setState(LifecycleState::Finalized);
    return r;
  }
  const std::string& faultCause() const noexcept { return fault_cause_; }

 protected:
  virtual LifecycleResult onConfigure(const DriverParameters& parameters) = 0;
  virtual LifecycleResult onActivate() = 0;      // connect, start the I/O thread
  virtual LifecycleResult onDeactivate() = 0;    // stop the I/O thread, disconnect
  virtual LifecycleResult onRecover() = 0;       // clear the latched device fault
  virtual LifecycleResult onShutdown() = 0;      // release everything

  bool isActive() const noexcept { return state() == LifecycleState::Active; }

 private:
  LifecycleResult wrongState(const char* call) const {
    return LifecycleResult::failure(std::string(call) + " is not allowed in state " + toString(state()));
  }
  void setState(LifecycleState s) noexcept { state_.store(s, std::memory_order_release); }
  std::atomic<LifecycleState> state_{LifecycleState::Unconfigured};
  std::string fault_cause_;
};

}  // namespace graspd::drivers
