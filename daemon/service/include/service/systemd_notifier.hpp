// SystemdNotifier: graspd's messages to systemd for a Type=notify unit, through libsystemd's
// sd_notify (READY=1, STATUS=…, WATCHDOG=1, STOPPING=1). Without $NOTIFY_SOCKET (not started
// by systemd, or in tests) every call is a no-op that returns false. watchdogInterval() is
// WatchdogSec= as systemd passed it ($WATCHDOG_USEC), 0 when the watchdog is off.
// Supervisor thread only (sd_notify does socket I/O).
#pragma once

#include <chrono>
#include <string>

namespace graspd::service {

class SystemdNotifier {
 public:
  SystemdNotifier();
  bool ready(const std::string& status);
  bool status(const std::string& status);
  bool watchdog();
  bool stopping();
  std::chrono::microseconds watchdogInterval() const { return watchdog_; }
  bool underSystemd() const { return under_systemd_; }

 private:
  std::chrono::microseconds watchdog_{0};
  bool under_systemd_ = false;
};

}  // namespace graspd::service
