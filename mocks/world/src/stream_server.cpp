// The mock's TCP and CAN endpoints with fault injection (see the header).
#include "mocks/stream_server.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>

#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

#include "wire/byte_order.hpp"
#include "wire/crc32.hpp"

namespace graspd::mocks {

TcpStreamServer::TcpStreamServer(const std::string& endpoint, std::uint32_t magic, std::size_t max_payload)
    : decoder_(magic, max_payload) {
  const auto [host, port] = transport::parseHostPort(endpoint, true);
  host_ = host;
  transport::ConnectResult listen = transport::listenTcp(host, port);
  if (!listen.fd.valid()) throw std::runtime_error(listen.error);
  listener_ = std::move(listen.fd);
}

std::string TcpStreamServer::endpoint() const { return host_ + ":" + std::to_string(transport::listeningPort(listener_)); }

void TcpStreamServer::drop() {
  client_.close();
  delayed_.clear();
  decoder_.reset();
}

void TcpStreamServer::disconnect(int refuse_ms, std::int64_t now_ns) {
  drop();
  refuse_until_ns_ = now_ns + static_cast<std::int64_t>(refuse_ms) * 1'000'000;
}

void TcpStreamServer::service(std::int64_t now_ns) {
  const int fd = ::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd >= 0) {
    if (now_ns < refuse_until_ns_ || client_.valid()) {
      ::close(fd);  // refused: the link is "down", or a client is already served
    } else {
      client_ = transport::SocketFd(fd);
      // Each frame goes out at once: with Nagle's algorithm a small state frame waits for the
      // ACK of the one before, which the client may delay 40 ms (seen: 44 ms gaps in the arm's
      // stream whenever graspd sent a command).
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      decoder_.reset();
      ++accepted_;
    }
  }
  while (!delayed_.empty() && delayed_.front().first <= now_ns) {
    transmit(delayed_.front().second);
    if (!delayed_.empty()) delayed_.pop_front();
  }
}

void TcpStreamServer::transmit(const std::vector<std::uint8_t>& bytes) {
  if (!client_.valid()) return;
  if (!transport::sendAll(client_.get(), bytes, 5)) drop();
}

void TcpStreamServer::sendFrame(std::vector<std::uint8_t> frame, std::int64_t now_ns) {
  if (!client_.valid() || faults_.silent || frame.size() < wire::kFrameOverheadBytes) return;
  // Number the frame and recompute its CRC, then apply the faults to the bytes on the wire. A
  // dropped frame still takes its sequence number: the receiver sees the gap.
  wire::putLe<std::uint32_t>(frame.data() + 8, ++sequence_);
  if (faults_.drop_probability > 0.0 && std::uniform_real_distribution<double>(0, 1)(rng_) < faults_.drop_probability) return;
  const std::size_t body = frame.size() - wire::kFrameCrcBytes;
  wire::putLe<std::uint32_t>(frame.data() + body, wire::crc32(std::span<const std::uint8_t>(frame.data(), body)));
  if (faults_.corrupt_probability > 0.0 && std::uniform_real_distribution<double>(0, 1)(rng_) < faults_.corrupt_probability) {
    const auto at = std::uniform_int_distribution<std::size_t>(0, frame.size() - 1)(rng_);
    frame[at] ^= static_cast<std::uint8_t>(1U << std::uniform_int_distribution<int>(0, 7)(rng_));
  }
  if (faults_.truncate_next) {
    faults_.truncate_next = false;
    frame.resize(frame.size() / 2);
    transmit(frame);
    drop();
    return;
  }
  if (faults_.delay_ms > 0) {
    delayed_.emplace_back(now_ns + static_cast<std::int64_t>(faults_.delay_ms) * 1'000'000, std::move(frame));
    return;
  }
  transmit(frame);
}

void TcpStreamServer::receive(const std::function<void(const wire::FrameView&)>& on_frame) {
  if (!client_.valid()) return;
  std::uint8_t chunk[4096];
  while (true) {
    const ssize_t n = ::recv(client_.get(), chunk, sizeof chunk, MSG_DONTWAIT);
    if (n > 0) {
      decoder_.feed(std::span<const std::uint8_t>(chunk, static_cast<std::size_t>(n)), on_frame);
      continue;
    }
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) drop();
    return;
  }
}

CanHandServer::CanHandServer(const std::string& endpoint) : endpoint_(endpoint) {
  if (endpoint.rfind("unix:", 0) == 0) {
    unix_path_ = endpoint.substr(5);
    transport::ConnectResult listen = transport::listenUnixSeqpacket(unix_path_);
    if (!listen.fd.valid()) throw std::runtime_error(listen.error);
    listener_ = std::move(listen.fd);
    return;
  }
  transport::ConnectResult bus = transport::openCan(endpoint);
  if (!bus.fd.valid()) throw std::runtime_error(bus.error);
  peer_ = std::move(bus.fd);
}

CanHandServer::~CanHandServer() {
  if (!unix_path_.empty()) ::unlink(unix_path_.c_str());
}

void CanHandServer::service() {
  if (!listener_.valid()) return;
  const int fd = ::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd >= 0) peer_ = transport::SocketFd(fd);  // a new client replaces the old one
}

void CanHandServer::send(const can_frame& frame) {
  if (!peer_.valid() || silent) return;
  if (transport::writeCanFrame(peer_.get(), frame)) return;
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) ++dropped_;  // graspd did not read in time
  else if (!unix_path_.empty()) peer_.close();
}

void CanHandServer::receive(const std::function<void(const can_frame&)>& on_frame) {
  if (!peer_.valid()) return;
  can_frame frame{};
  transport::CanRead got = transport::CanRead::Nothing;
  while ((got = transport::readCanFrame(peer_.get(), frame)) != transport::CanRead::Nothing) {
    if (got == transport::CanRead::Frame) on_frame(frame);
    else if (got == transport::CanRead::Gone) break;
  }
  if (got == transport::CanRead::Gone && !unix_path_.empty()) peer_.close();
}

}  // namespace graspd::mocks
