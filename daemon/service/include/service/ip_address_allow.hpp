// The systemd drop-in that lets graspd's sandbox (systemd/graspd.service: IPAddressDeny=any,
// IPAddressAllow=localhost) reach what its configuration names: the IPv4 endpoints of the
// drivers (the PA10's controller, the Tekscan bridge), and with dds.interfaces their networks
// and DDS's discovery multicast group. `graspd --ip-address-allow FILE` prints it; the operator
// writes it to /etc/systemd/system/graspd.service.d/ (docs/dds.md, "Security"). Lifecycle only.
#pragma once

#include <string>

#include "config/daemon_config.hpp"

namespace graspd::service {

// The multicast group of the standard DDS discovery (RTPS 2.x, SPDP): 239.255.0.1.
inline constexpr const char* kDdsDiscoveryMulticast = "239.255.0.1";

// "[Service]\nIPAddressAllow=localhost\n# drivers.arm endpoint\nIPAddressAllow=192.0.2.10\n…", a
// comment line before each saying what it is for (systemd has no comments after a value). A driver endpoint that is a host name, or an interface without an IPv4
// address, is written as a comment saying so (IPAddressAllow= takes addresses and networks).
std::string ipAddressAllowDropIn(const config::DaemonConfig& config);

}  // namespace graspd::service
