// SystemdNotifier: graspd's messages to systemd for a Type=notify unit (READY=1, STATUS=…,
// WATCHDOG=1, STOPPING=1): each one datagram to the AF_UNIX socket systemd names in
// $NOTIFY_SOCKET, as sd_notify(3) describes the protocol (a leading '@' names Linux's abstract
// namespace). Sent without blocking, unlike libsystemd's sd_notify, which blocks its caller as
// soon as systemd leaves ten datagrams unread (net.unix.max_dgram_qlen): the supervisor that
// sends them must never stall. A message that finds the queue full is dropped and counted
// (dropped()); a watchdog ping lost so is one systemd was not reading anyway.
// Without $NOTIFY_SOCKET (not started by systemd, or in tests), or with one that names no
// usable socket, every call is a no-op that returns false. watchdogInterval() is WatchdogSec= as
// systemd passed it ($WATCHDOG_USEC, read by libsystemd's sd_watchdog_enabled), 0 when off.
// Supervisor thread only; every call returns at once.
#pragma once

#include <sys/socket.h>
#include <sys/un.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace graspd::service {

class SystemdNotifier {
 public:
  SystemdNotifier();
  ~SystemdNotifier();
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  bool ready(const std::string& status);
  bool status(const std::string& status);
  bool watchdog();
  bool stopping();
  std::chrono::microseconds watchdogInterval() const { return watchdog_; }
  bool underSystemd() const { return under_systemd_; }
  // Messages not delivered: the socket's queue was full, or sending failed.
  std::uint64_t dropped() const { return dropped_; }

 private:
  bool send(const std::string& message);

  std::chrono::microseconds watchdog_{0};
  bool under_systemd_ = false;
  int fd_ = -1;
  sockaddr_un address_{};
  socklen_t address_length_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace graspd::service
