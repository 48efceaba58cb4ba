// receiveStream: the receive loop of a TCP driver's I/O thread — wait up to wait_ms for bytes,
// hand each chunk to on_bytes, and return when the peer closes, the socket fails or running
// reads false. before_wait() runs first in every round (e.g. to send queued commands) and ends
// the loop by returning false. Returns whether any bytes arrived. Every wait is reported to the
// link (DeviceLink::ioLooked), so its stale judgement counts the time the thread listened.
#pragma once

#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <span>
#include <vector>

#include "transport/device_link.hpp"
#include "transport/socket_fd.hpp"

namespace graspd::transport {

template <typename OnBytes, typename BeforeWait>
bool receiveStream(int fd, const std::atomic<bool>& running, int wait_ms, std::vector<std::uint8_t>& buffer,
                   DeviceLink& link, OnBytes&& on_bytes, BeforeWait&& before_wait) {
  bool received = false;
  while (running.load()) {
    if (!before_wait()) return received;
    const int ready = waitReadable(fd, wait_ms);
    link.ioLooked(rt::monotonicNowNs(), static_cast<std::int64_t>(wait_ms) * 1'000'000);
    if (ready == 0) continue;
    const ssize_t n = ready > 0 ? ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT) : -1;
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (n <= 0) return received;
    received = true;
    on_bytes(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
  }
  return received;
}

}  // namespace graspd::transport
