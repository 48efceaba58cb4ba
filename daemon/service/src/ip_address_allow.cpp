// The IPAddressAllow= drop-in of graspd's configuration; see ip_address_allow.hpp.
#include "service/ip_address_allow.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <array>
#include <bit>
#include <sstream>

namespace graspd::service {

namespace {

// "192.0.2.10" of "192.0.2.10:47010"; empty for "can0", "unix:/…" and host names.
std::string ipv4Host(const std::string& endpoint) {
  const std::size_t colon = endpoint.rfind(':');
  if (colon == std::string::npos) return "";
  const std::string host = endpoint.substr(0, colon);
  in_addr a{};
  return inet_pton(AF_INET, host.c_str(), &a) == 1 ? host : "";
}

// "192.168.1.0/24" of the interface's IPv4 address and netmask; empty when it has none.
std::string ipv4Network(const std::string& name) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string network;
  for (ifaddrs* a = list; a != nullptr && network.empty(); a = a->ifa_next) {
    if (a->ifa_name == nullptr || name != a->ifa_name || a->ifa_addr == nullptr || a->ifa_netmask == nullptr ||
        a->ifa_addr->sa_family != AF_INET)
      continue;
    const std::uint32_t address = ntohl(reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr.s_addr);
    const std::uint32_t mask = ntohl(reinterpret_cast<const sockaddr_in*>(a->ifa_netmask)->sin_addr.s_addr);
    in_addr net{};
    net.s_addr = htonl(address & mask);
    std::array<char, INET_ADDRSTRLEN> text{};
    if (inet_ntop(AF_INET, &net, text.data(), text.size()) != nullptr)
      network = std::string(text.data()) + "/" + std::to_string(std::popcount(mask));
  }
  freeifaddrs(list);
  return network;
}

}  // namespace

std::string ipAddressAllowDropIn(const config::DaemonConfig& c) {
  std::ostringstream out;
  out << "# graspd's IP address allow list for " << c.path << " (graspd --ip-address-allow):\n"
      << "# /etc/systemd/system/graspd.service.d/ip-address-allow.conf, then systemctl daemon-reload.\n"
      << "[Service]\nIPAddressAllow=localhost\n";
  for (const auto& [kind, driver] : {std::pair<const char*, const config::DriverChoice*>{"hand", &c.hand_driver},
                                     {"arm", &c.arm_driver}, {"tactile", &c.tactile_driver}}) {
    std::string endpoint;
    for (const auto& [key, value] : driver->parameters)
      if (key == "endpoint") endpoint = value;
    if (endpoint.find(':') == std::string::npos || endpoint.rfind("unix:", 0) == 0)
      continue;  // a CAN interface or a Unix socket: not IP
    const std::string host = ipv4Host(endpoint);
    if (host.empty()) out << "# drivers." << kind << " endpoint '" << endpoint << "' is a host name: add its address\n";
    else out << "# drivers." << kind << " endpoint\nIPAddressAllow=" << host << "\n";
  }
  for (const std::string& name : c.dds.interfaces) {
    const std::string network = ipv4Network(name);
    if (network.empty()) out << "# dds.interfaces '" << name << "' has no IPv4 address here: add its network\n";
    else out << "# dds.interfaces " << name << "\nIPAddressAllow=" << network << "\n";
  }
  if (!c.dds.interfaces.empty()) out << "# DDS discovery multicast\nIPAddressAllow=" << kDdsDiscoveryMulticast << "\n";
  return out.str();
}

}  // namespace graspd::service
