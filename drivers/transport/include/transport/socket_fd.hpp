// SocketFd: an owned file descriptor (closed on destruction, movable), and the small POSIX
// socket helpers the driver I/O threads share: TCP connect with a time-out, a CAN endpoint
// (SocketCAN raw or a SOCK_SEQPACKET Unix socket of struct can_frame records), waiting for
// readability. These run on driver I/O threads and the supervisor, never on the control loop.
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <span>
#include <string>

namespace graspd::transport {

class SocketFd {
 public:
  SocketFd() = default;
  explicit SocketFd(int fd) noexcept : fd_(fd) {}
  SocketFd(SocketFd&& other) noexcept : fd_(other.release()) {}
  SocketFd& operator=(SocketFd&& other) noexcept;
  SocketFd(const SocketFd&) = delete;
  SocketFd& operator=(const SocketFd&) = delete;
  ~SocketFd() { close(); }

  int get() const noexcept { return fd_; }
  bool valid() const noexcept { return fd_ >= 0; }
  int release() noexcept;
  void close() noexcept;

 private:
  int fd_ = -1;
};

struct ConnectResult {
  SocketFd fd;
  std::string error;  // empty on success: "connect 127.0.0.1:7001: Connection refused"
};

// TCP connect to host:port (numeric or resolvable host) within timeout_ms; the socket comes
// back non-blocking with TCP_NODELAY.
ConnectResult connectTcp(const std::string& host, int port, int timeout_ms);

// A TCP listening socket on host:port (port 0: the kernel picks; listeningPort tells).
ConnectResult listenTcp(const std::string& host, int port);
int listeningPort(const SocketFd& fd);

// CAN endpoint: "can0" (any interface name: AF_CAN SOCK_RAW bound to it, error frames enabled)
// or "unix:/path" (SOCK_SEQPACKET, one struct can_frame per record). Non-blocking.
ConnectResult openCan(const std::string& endpoint);
// The mock's side of "unix:/path": a listening SOCK_SEQPACKET socket (removes a stale file).
ConnectResult listenUnixSeqpacket(const std::string& path);

// Waits until fd is readable or timeout_ms passes. 1 readable, 0 timeout, −1 error or hang-up.
int waitReadable(int fd, int timeout_ms) noexcept;

// What one read of a CAN record brought. A record of another size than struct can_frame is
// never a frame: ShortRecord and LongRecord (seen through MSG_TRUNC, its tail discarded by the
// kernel) are for the caller to count; the link goes on.
enum class CanRead { Frame, Nothing, ShortRecord, LongRecord, Gone };
const char* toString(CanRead read) noexcept;
// Reads one CAN record.
CanRead readCanFrame(int fd, can_frame& out) noexcept;
// Writes one CAN frame. false when the link is gone or the queue is full.
bool writeCanFrame(int fd, const can_frame& frame) noexcept;

// Sends all bytes on a (non-blocking) stream socket, waiting up to timeout_ms in all for room.
bool sendAll(int fd, std::span<const std::uint8_t> bytes, int timeout_ms) noexcept;

// Splits "host:port" (port 1..65535, or 0 — "any" — for a server when allow_any_port); throws
// std::invalid_argument naming the text otherwise.
std::pair<std::string, int> parseHostPort(const std::string& endpoint, bool allow_any_port = false);

}  // namespace graspd::transport
