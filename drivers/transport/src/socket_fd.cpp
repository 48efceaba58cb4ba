// POSIX socket helpers of the driver I/O threads (see the header).
#include "transport/socket_fd.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>
#include <linux/can/raw.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "rt/monotonic_clock.hpp"

namespace graspd::transport {
namespace {

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

bool setNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  return flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

bool resolve(const std::string& host, int port, sockaddr_in& out, std::string& error) {
  std::memset(&out, 0, sizeof out);
  out.sin_family = AF_INET;
  out.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &out.sin_addr) == 1) return true;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
    error = "cannot resolve host '" + host + "'";
    return false;
  }
  out.sin_addr = reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return true;
}

}  // namespace

SocketFd& SocketFd::operator=(SocketFd&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.release();
  }
  return *this;
}

int SocketFd::release() noexcept {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void SocketFd::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

ConnectResult connectTcp(const std::string& host, int port, int timeout_ms) {
  const std::string where = "connect " + host + ":" + std::to_string(port);
  sockaddr_in address{};
  std::string error;
  if (!resolve(host, port, address, error)) return {SocketFd(), where + ": " + error};
  SocketFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!fd.valid() || !setNonBlocking(fd.get())) return {SocketFd(), errnoText(where)};
  const int one = 1;
  setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (::connect(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    if (errno != EINPROGRESS) return {SocketFd(), errnoText(where)};
    pollfd p{fd.get(), POLLOUT, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready == 0) return {SocketFd(), where + ": timed out after " + std::to_string(timeout_ms) + " ms"};
    int so_error = 0;
    socklen_t length = sizeof so_error;
    getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &so_error, &length);
    if (ready < 0 || so_error != 0) {
      errno = so_error != 0 ? so_error : errno;
      return {SocketFd(), errnoText(where)};
    }
  }
  return {std::move(fd), {}};
}

ConnectResult listenTcp(const std::string& host, int port) {
  const std::string where = "listen " + host + ":" + std::to_string(port);
  sockaddr_in address{};
  std::string error;
  if (!resolve(host, port, address, error)) return {SocketFd(), where + ": " + error};
  SocketFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  const int one = 1;
  if (!fd.valid()) return {SocketFd(), errnoText(where)};
  setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(fd.get(), 4) != 0 || !setNonBlocking(fd.get()))
    return {SocketFd(), errnoText(where)};
  return {std::move(fd), {}};
}

int listeningPort(const SocketFd& fd) {
  sockaddr_in address{};
  socklen_t length = sizeof address;
  if (getsockname(fd.get(), reinterpret_cast<sockaddr*>(&address), &length) != 0) return -1;
  return ntohs(address.sin_port);
}

ConnectResult openCan(const std::string& endpoint) {
  if (endpoint.rfind("unix:", 0) == 0) {
    const std::string path = endpoint.substr(5);
    sockaddr_un address{};
    if (path.empty() || path.size() >= sizeof address.sun_path)
      return {SocketFd(), "endpoint '" + endpoint + "': a unix path of 1.." + std::to_string(sizeof address.sun_path - 1) + " characters"};
    address.sun_family = AF_UNIX;
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    SocketFd fd(::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0));
    if (!fd.valid() || ::connect(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        !setNonBlocking(fd.get()))
      return {SocketFd(), errnoText("connect " + endpoint)};
    return {std::move(fd), {}};
  }
  if (endpoint.empty() || endpoint.size() >= IFNAMSIZ)
    return {SocketFd(), "endpoint '" + endpoint + "': a CAN interface name (can0) or unix:/path"};
  SocketFd fd(::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW));
  if (!fd.valid()) return {SocketFd(), errnoText("socket AF_CAN for " + endpoint)};
  const unsigned index = if_nametoindex(endpoint.c_str());
  if (index == 0) return {SocketFd(), errnoText("CAN interface " + endpoint)};
  const can_err_mask_t errors = CAN_ERR_MASK;
  setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || !setNonBlocking(fd.get()))
    return {SocketFd(), errnoText("bind " + endpoint)};
  return {std::move(fd), {}};
}

ConnectResult listenUnixSeqpacket(const std::string& path) {
  sockaddr_un address{};
  if (path.empty() || path.size() >= sizeof address.sun_path) return {SocketFd(), "unix path too long: " + path};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  ::unlink(path.c_str());
  SocketFd fd(::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0));
  if (!fd.valid() || ::bind(fd.get(), reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(fd.get(), 2) != 0 || !setNonBlocking(fd.get()))
    return {SocketFd(), errnoText("listen unix:" + path)};
  return {std::move(fd), {}};
}

int waitReadable(int fd, int timeout_ms) noexcept {
  pollfd p{fd, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? 0 : -1;
  if (ready == 0) return 0;
  if ((p.revents & POLLIN) != 0) return 1;
  return -1;  // POLLHUP / POLLERR without data
}

const char* toString(CanRead read) noexcept {
  switch (read) {
    case CanRead::Frame: return "frame";
    case CanRead::Nothing: return "nothing";
    case CanRead::ShortRecord: return "short_record";
    case CanRead::LongRecord: return "long_record";
    case CanRead::Gone: return "gone";
  }
  return "unknown";
}

CanRead readCanFrame(int fd, can_frame& out) noexcept {
  // MSG_TRUNC: recv returns the record's real length even when it was longer than the buffer.
  const ssize_t n = ::recv(fd, &out, sizeof out, MSG_DONTWAIT | MSG_TRUNC);
  if (n == static_cast<ssize_t>(sizeof out)) return CanRead::Frame;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return CanRead::Nothing;
  if (n > static_cast<ssize_t>(sizeof out)) return CanRead::LongRecord;
  if (n > 0) return CanRead::ShortRecord;
  return CanRead::Gone;  // 0: the peer closed (an empty record cannot be told from it); < 0: an error
}

bool writeCanFrame(int fd, const can_frame& frame) noexcept {
  return ::send(fd, &frame, sizeof frame, MSG_DONTWAIT | MSG_NOSIGNAL) == static_cast<ssize_t>(sizeof frame);
}

bool sendAll(int fd, std::span<const std::uint8_t> bytes, int timeout_ms) noexcept {
  const std::int64_t deadline = rt::monotonicNowNs() + static_cast<std::int64_t>(timeout_ms) * 1'000'000;
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return false;
    const std::int64_t left_ms = (deadline - rt::monotonicNowNs()) / 1'000'000;
    if (left_ms <= 0) return false;
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left_ms)) < 0 && errno != EINTR) return false;
  }
  return true;
}

std::pair<std::string, int> parseHostPort(const std::string& endpoint, bool allow_any_port) {
  const auto colon = endpoint.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == endpoint.size())
    throw std::invalid_argument("expected host:port, got '" + endpoint + "'");
  char* end = nullptr;
  const long port = std::strtol(endpoint.c_str() + colon + 1, &end, 10);
  if (*end != '\0' || port < (allow_any_port ? 0 : 1) || port > 65535)
    throw std::invalid_argument(std::string("expected a port ") + (allow_any_port ? "0" : "1") + "..65535 in '" + endpoint + "'");
  return {endpoint.substr(0, colon), static_cast<int>(port)};
}

}  // namespace graspd::transport
