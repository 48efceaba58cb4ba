// DeviceLink: what every driver's link shares, between its I/O thread, the control loop and the
// supervisor — whether it is connected, the device fault latched with its text, the stale
// judgement on the loop side, and the connect / serve / back-off / reconnect loop.
//
// Stale is judged from the I/O thread's own observations, not from the loop's clock: the I/O
// thread adds up the time it spent *awake and looking* for data since the last good sample —
// each wait counted at most for what it asked (plus kWaitSlackNs), so a wait the machine
// overslept (a stalled VM, a busy core) adds only the time asked for. The link is stale when
// that silence passes stale_after_ms (the device really sent nothing while we listened), or when
// the I/O thread itself has not looked for io_silent_after_ms (it is not running at all). A loop
// that woke late therefore sees its own overrun, not a device fault (docs/faults.md).
#pragma once

#include <algorithm>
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

  // I/O thread: it looked for data until now, having asked to wait up to asked_ns.
  void ioLooked(std::int64_t now_ns, std::int64_t asked_ns) noexcept {
    const std::int64_t last = io_looked_ns_.load(std::memory_order_relaxed);
    if (last != 0) {
      const std::int64_t counted = std::min(now_ns - last, asked_ns + kWaitSlackNs);
      silent_ns_.store(silent_ns_.load(std::memory_order_relaxed) + std::max<std::int64_t>(0, counted), std::memory_order_release);
    }
    io_looked_ns_.store(now_ns, std::memory_order_release);
  }
  // I/O thread: a whole good sample arrived at now_ns.
  void sampleArrived(std::int64_t now_ns) noexcept {
    const std::int64_t last = last_sample_ns_.load(std::memory_order_relaxed);
    if (last != 0 && now_ns - last > worst_gap_ns_.load(std::memory_order_relaxed))
      worst_gap_ns_.store(now_ns - last, std::memory_order_relaxed);
    silent_ns_.store(0, std::memory_order_release);
    io_looked_ns_.store(now_ns, std::memory_order_release);
    last_sample_ns_.store(now_ns, std::memory_order_release);
  }

  // Control loop: the link's status (see the header). receive_time_ns: the sample's (0: never).
  drivers::CycleStatus statusOf(bool active, std::int64_t receive_time_ns, const LinkSettings& link) const noexcept {
    if (!active || fault_.load(std::memory_order_acquire)) return drivers::CycleStatus::Fault;
    if (receive_time_ns == 0) return drivers::CycleStatus::Stale;
    const std::int64_t stale_ns = static_cast<std::int64_t>(link.stale_after_ms) * 1'000'000;
    if (silent_ns_.load(std::memory_order_acquire) > stale_ns) return drivers::CycleStatus::Stale;
    const std::int64_t looked = io_looked_ns_.load(std::memory_order_acquire);
    if (rt::monotonicNowNs() - looked > static_cast<std::int64_t>(link.io_silent_after_ms) * 1'000'000)
      return drivers::CycleStatus::Stale;
    return drivers::CycleStatus::Ok;
  }
  // Any thread: the time the I/O thread listened without a good sample, ns.
  std::int64_t silentNs() const noexcept { return silent_ns_.load(std::memory_order_acquire); }
  std::int64_t lastSampleNs() const noexcept { return last_sample_ns_.load(std::memory_order_acquire); }
  // The longest time between two good samples since the driver was made, ns.
  std::int64_t worstGapNs() const noexcept { return worst_gap_ns_.load(std::memory_order_relaxed); }
  bool faultLatched() const noexcept { return fault_.load(std::memory_order_acquire); }

  // Supervisor: connection, endpoint and fault for DriverDiagnostics (counters added by the driver).
  drivers::DriverDiagnostics diagnostics(const std::string& endpoint) const {
    drivers::DriverDiagnostics d;
    d.connected = connected();
    d.endpoint = endpoint;
    d.reconnects = connects() > 0 ? connects() - 1 : 0;
    d.last_sample_ns = lastSampleNs();
    d.silent_ns = silentNs();
    d.worst_gap_ns = worstGapNs();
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
      for (int waited = 0, delay = backoff.nextDelayMs(); waited < delay && running.load(); waited += 5) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ioLooked(rt::monotonicNowNs(), 5'000'000);  // down is silence too
      }
    }
  }
  std::uint64_t connects() const noexcept { return connects_.load(std::memory_order_relaxed); }
  std::uint64_t disconnects() const noexcept { return disconnects_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::int64_t kWaitSlackNs = 5'000'000;  // a wait may overrun by this much and still count whole
  std::atomic<std::int64_t> silent_ns_{0};
  std::atomic<std::int64_t> io_looked_ns_{0};
  std::atomic<std::int64_t> last_sample_ns_{0};
  std::atomic<std::int64_t> worst_gap_ns_{0};
  std::atomic<bool> connected_{false};
  std::atomic<bool> fault_{false};
  std::atomic<std::uint64_t> connects_{0};
  std::atomic<std::uint64_t> disconnects_{0};
  mutable std::mutex mutex_;  // the fault text: I/O thread ↔ supervisor only, never the loop
  std::string fault_text_;
};

}  // namespace graspd::transport
