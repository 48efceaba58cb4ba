// sd_notify for graspd; see systemd_notifier.hpp.
#include "service/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>

namespace graspd::service {

SystemdNotifier::SystemdNotifier() {
  under_systemd_ = std::getenv("NOTIFY_SOCKET") != nullptr;
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ = std::chrono::microseconds(usec);
}

bool SystemdNotifier::ready(const std::string& status) {
  return sd_notify(0, ("READY=1\nSTATUS=" + status).c_str()) > 0;
}

bool SystemdNotifier::status(const std::string& status) {
  return sd_notify(0, ("STATUS=" + status).c_str()) > 0;
}

bool SystemdNotifier::watchdog() { return sd_notify(0, "WATCHDOG=1") > 0; }

bool SystemdNotifier::stopping() { return sd_notify(0, "STOPPING=1") > 0; }

}  // namespace graspd::service
