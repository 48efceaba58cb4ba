// sd_notify's protocol for graspd, never blocking; see systemd_notifier.hpp.
#include "service/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace graspd::service {

SystemdNotifier::SystemdNotifier() {
  const char* path = std::getenv("NOTIFY_SOCKET");
  under_systemd_ = path != nullptr;
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ = std::chrono::microseconds(usec);
  if (path == nullptr) return;
  const std::size_t length = std::strlen(path);
  // A filesystem path or an abstract name, as sd_notify accepts; anything else names no socket.
  if (length < 2 || length >= sizeof address_.sun_path || (path[0] != '/' && path[0] != '@')) return;
  address_.sun_family = AF_UNIX;
  std::memcpy(address_.sun_path, path, length);
  if (path[0] == '@') address_.sun_path[0] = '\0';
  // A filesystem path is sent with its terminating NUL, an abstract name without one.
  address_length_ = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + length + (path[0] == '/' ? 1 : 0));
  fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
}

SystemdNotifier::~SystemdNotifier() {
  if (fd_ >= 0) close(fd_);
}

bool SystemdNotifier::send(const std::string& message) {
  if (fd_ < 0) return false;
  const ssize_t sent = sendto(fd_, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT,
                              reinterpret_cast<const sockaddr*>(&address_), address_length_);
  if (sent == static_cast<ssize_t>(message.size())) return true;
  ++dropped_;
  return false;
}

bool SystemdNotifier::ready(const std::string& status) { return send("READY=1\nSTATUS=" + status); }

bool SystemdNotifier::status(const std::string& status) { return send("STATUS=" + status); }

bool SystemdNotifier::watchdog() { return send("WATCHDOG=1"); }

bool SystemdNotifier::stopping() { return send("STOPPING=1"); }

}  // namespace graspd::service
