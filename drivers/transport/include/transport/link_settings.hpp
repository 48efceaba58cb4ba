// LinkSettings: what every driver's link shares in its parameters — where the device is, when
// its data counts as stale, and how reconnection backs off.
#pragma once

#include <stdexcept>
#include <string>

#include "drivers/driver_parameters.hpp"
#include "transport/socket_fd.hpp"

namespace graspd::transport {

struct LinkSettings {
  std::string endpoint;          // "host:port", "can0" or "unix:/path"
  int stale_after_ms = 50;       // no new data for this long: read() says Stale
  int connect_timeout_ms = 200;  // one connection attempt
  int reconnect_initial_ms = 20;  // first back-off after a failed attempt, doubling …
  int reconnect_max_ms = 1000;    // … up to this
};

// Reads endpoint (required), stale_after_ms, connect_timeout_ms, reconnect_initial_ms and
// reconnect_max_ms; throws drivers::ParameterError naming the key.
inline LinkSettings parseLinkSettings(const drivers::DriverParameters& p, int default_stale_ms) {
  LinkSettings s;
  s.endpoint = p.requiredText("endpoint");
  s.stale_after_ms = static_cast<int>(p.integer("stale_after_ms", default_stale_ms, 1, 60'000));
  s.connect_timeout_ms = static_cast<int>(p.integer("connect_timeout_ms", s.connect_timeout_ms, 1, 60'000));
  s.reconnect_initial_ms = static_cast<int>(p.integer("reconnect_initial_ms", s.reconnect_initial_ms, 1, 60'000));
  s.reconnect_max_ms = static_cast<int>(p.integer("reconnect_max_ms", s.reconnect_max_ms, s.reconnect_initial_ms, 600'000));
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
