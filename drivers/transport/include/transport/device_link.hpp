// DeviceLink: what every driver's link shares, between its I/O thread, the control loop and the
// supervisor — whether it is connected, the device fault latched with its text, the stale
// judgement on the loop side, and the connect / serve / back-off / reconnect loop.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "drivers/cycle_status.hpp"
#include "drivers/driver.hpp"
#include "rt/monotonic_clock.hpp"
#include "transport/link_settings.hpp"
#include "transport/reconnect_backoff.hpp"
#include "transport/socket_fd.hpp"

namespace graspd::transport {

class DeviceLink {
 public:
  // I/O thread: a device fault (until clearFault, from the supervisor's recover()).
  void latchFault(const std::string& text) {
    {
      std::lock_guard lock(mutex_);
      fault_text_ = text;
    }
    fault_.store(true, std::memory_order_release);
  }
  void clearFault() {
    fault_.store(false, std::memory_order_release);
    std::lock_guard lock(mutex_);
    fault_text_.clear();
  }
  bool connected() const noexcept { return connected_.load(std::memory_order_acquire); }

  // Control loop: the status of a sample received at receive_time_ns (0: never).
  drivers::CycleStatus statusOf(bool active, std::int64_t receive_time_ns, int stale_after_ms) const noexcept {
    if (!active || fault_.load(std::memory_order_acquire)) return drivers::CycleStatus::Fault;
    const std::int64_t age = rt::monotonicNowNs() - receive_time_ns;
    if (receive_time_ns == 0 || age > static_cast<std::int64_t>(stale_after_ms) * 1'000'000) return drivers::CycleStatus::Stale;
    return drivers::CycleStatus::Ok;
  }
  bool faultLatched() const noexcept { return fault_.load(std::memory_order_acquire); }

  // Supervisor: connection, endpoint and fault for DriverDiagnostics (counters added by the driver).
  drivers::DriverDiagnostics diagnostics(const std::string& endpoint) const {
    drivers::DriverDiagnostics d;
    d.connected = connected();
    d.endpoint = endpoint;
    std::lock_guard lock(mutex_);
    d.fault = fault_text_;
    return d;
  }

  // I/O thread: until running reads false, connect() → ConnectResult; on success serve(fd)
  // until it returns (the link is gone), true when the session brought data. Between attempts
  // it waits with back-off; only a session that brought data resets the back-off, so a peer that
  // accepts and drops at once (a server refusing clients) is not hammered.
  template <typename Connect, typename Serve>
  void run(const std::atomic<bool>& running, const LinkSettings& link, Connect&& connect, Serve&& serve) {
    ReconnectBackoff backoff(link.reconnect_initial_ms, link.reconnect_max_ms);
    while (running.load()) {
      ConnectResult result = connect();
      if (result.fd.valid()) {
        connected_.store(true, std::memory_order_release);
        connects_.fetch_add(1, std::memory_order_relaxed);
        const bool brought_data = serve(result.fd.get());
        connected_.store(false, std::memory_order_release);
        disconnects_.fetch_add(1, std::memory_order_relaxed);
        if (brought_data) backoff.reset();
      }
      for (int waited = 0, delay = backoff.nextDelayMs(); waited < delay && running.load(); waited += 5)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::uint64_t connects() const noexcept { return connects_.load(std::memory_order_relaxed); }
  std::uint64_t disconnects() const noexcept { return disconnects_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> connected_{false};
  std::atomic<bool> fault_{false};
  std::atomic<std::uint64_t> connects_{0};
  std::atomic<std::uint64_t> disconnects_{0};
  mutable std::mutex mutex_;  // the fault text: I/O thread ↔ supervisor only, never the loop
  std::string fault_text_;
};

}  // namespace graspd::transport
