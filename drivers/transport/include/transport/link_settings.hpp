// LinkSettings: what every driver's link shares in its parameters — where the device is, when
// its data counts as stale, and how reconnection backs off.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>

#include "drivers/driver_parameters.hpp"
#include "transport/socket_fd.hpp"

namespace graspd::transport {

struct LinkSettings {
  std::string endpoint;          // "host:port", "can0" or "unix:/path"
  int stale_after_ms = 50;       // the I/O thread listened this long without data: read() says Stale
  // The I/O thread has not looked at its socket for this long: Stale (it is not running). Far
  // above stale_after_ms: the machine stalling every thread at once is the loop's overrun.
  int io_silent_after_ms = 500;
  int connect_timeout_ms = 200;  // one connection attempt
  int reconnect_initial_ms = 20;  // first back-off after a failed attempt, doubling …
  int reconnect_max_ms = 1000;    // … up to this
  // The I/O thread's scheduling: SCHED_FIFO at io_priority (1 … 97, below the control loop's),
  // 0 an ordinary thread. io_realtime "require" refuses to activate without the privilege,
  // "warn" runs as an ordinary thread and says so in activate()'s message.
  int io_priority = 0;
  bool io_realtime_required = false;
};

// Reads endpoint (required), stale_after_ms, io_silent_after_ms, connect_timeout_ms,
// reconnect_initial_ms, reconnect_max_ms, io_priority and io_realtime; throws
// drivers::ParameterError naming the key.
inline LinkSettings parseLinkSettings(const drivers::DriverParameters& p, int default_stale_ms) {
  LinkSettings s;
  s.endpoint = p.requiredText("endpoint");
  s.stale_after_ms = static_cast<int>(p.integer("stale_after_ms", default_stale_ms, 1, 60'000));
  s.io_silent_after_ms = static_cast<int>(p.integer("io_silent_after_ms", std::max(500, 4 * s.stale_after_ms), s.stale_after_ms, 600'000));
  s.connect_timeout_ms = static_cast<int>(p.integer("connect_timeout_ms", s.connect_timeout_ms, 1, 60'000));
  s.reconnect_initial_ms = static_cast<int>(p.integer("reconnect_initial_ms", s.reconnect_initial_ms, 1, 60'000));
  s.reconnect_max_ms = static_cast<int>(p.integer("reconnect_max_ms", s.reconnect_max_ms, s.reconnect_initial_ms, 600'000));
  s.io_priority = static_cast<int>(p.integer("io_priority", 0, 0, 97));
  const std::string realtime = p.text("io_realtime", "warn");
  if (realtime != "warn" && realtime != "require")
    throw drivers::ParameterError("io_realtime: expected \"warn\" or \"require\", got '" + realtime + "'");
  s.io_realtime_required = realtime == "require";
  return s;
}

// endpoint must be host:port (TCP drivers); throws drivers::ParameterError naming "endpoint".
inline void requireHostPort(const std::string& endpoint) {
  try {
    (void)parseHostPort(endpoint);
  } catch (const std::invalid_argument& e) {
    throw drivers::ParameterError(std::string("endpoint: ") + e.what());
  }
}

}  // namespace graspd::transport
