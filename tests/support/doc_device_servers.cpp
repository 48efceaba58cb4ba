// Device servers from docs/protocols.md's byte layouts; see doc_device_servers.hpp.
#include "support/doc_device_servers.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace graspd::testing {

namespace {

void put16(std::vector<std::uint8_t>& b, std::size_t at, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  b[at] = static_cast<std::uint8_t>(u & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(u >> 8);
}

void append32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void append64(std::vector<std::uint8_t>& b, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

void appendDouble(std::vector<std::uint8_t>& b, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, 8);
  append64(b, bits);
}

// 1e-4 per LSB, rounded to nearest, saturated at the int16 range (§4 "Scaling").
std::int16_t scaled(double v) {
  const double lsb = std::nearbyint(v * 1e4);
  return static_cast<std::int16_t>(std::clamp(lsb, -32768.0, 32767.0));
}

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

std::uint32_t documentCrc32(const std::uint8_t* bytes, std::size_t count) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < count; ++i) {
    crc ^= bytes[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// ---- the hand ----------------------------------------------------------------------------

DocHandServer::DocHandServer(std::string path) : path_(std::move(path)) {
  for (int j = 0; j < kJoints; ++j) q_[j] = theta_[j] = j % 3 == 0 ? 0.0 : 0.2;  // inside every limit
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path_.c_str(), sizeof address.sun_path - 1);
  ::unlink(path_.c_str());
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 1) != 0)
    throw std::runtime_error("DocHandServer: cannot listen on " + path_);
  thread_ = std::thread([this] { run(); });
}

DocHandServer::~DocHandServer() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
  ::close(listen_fd_);
  ::unlink(path_.c_str());
}

void DocHandServer::setState(const std::array<double, kJoints>& q, const std::array<double, kJoints>& theta,
                             const std::array<double, kJoints>& tau) {
  std::lock_guard lock(mutex_);
  q_ = q;
  theta_ = theta;
  tau_ = tau;
}

void DocHandServer::sendRawOnce(std::vector<std::uint8_t> record) {
  std::lock_guard lock(mutex_);
  raw_.push_back(std::move(record));
}

std::vector<std::array<double, DocHandServer::kJoints>> DocHandServer::commands() const {
  std::lock_guard lock(mutex_);
  return commands_;
}

void DocHandServer::run() {
  while (running_.load()) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    serve(fd);
    ::close(fd);
  }
}

void DocHandServer::serve(int fd) {
  std::uint8_t cycle = 0;
  auto next = std::chrono::steady_clock::now();
  while (running_.load()) {
    // Commands in: struct can_frame records, FingerCommand at 0x100 + f (§4).
    std::uint8_t record[64];
    ssize_t n = 0;
    while ((n = ::recv(fd, record, sizeof record, MSG_DONTWAIT)) > 0) {
      std::uint32_t id = 0;
      std::memcpy(&id, record, 4);
      if (n != 16 || id < 0x100 || id >= 0x100 + kFingers || record[4] != 8) continue;
      const int f = static_cast<int>(id - 0x100);
      std::lock_guard lock(mutex_);
      for (int k = 0; k < 3; ++k) {
        const auto raw = static_cast<std::int16_t>(record[8 + 2 * k] | record[9 + 2 * k] << 8);
        partial_[static_cast<std::size_t>(3 * f + k)] = raw * 1e-4;
      }
      if (f == kFingers - 1) commands_.push_back(partial_);
    }
    if (n == 0) return;  // graspd closed the link
    // Status out: one cycle per millisecond, JointPosition, MotorPosition, JointTorque per finger.
    std::vector<std::vector<std::uint8_t>> out;
    {
      std::lock_guard lock(mutex_);
      out.swap(raw_);
      for (int f = 0; f < kFingers; ++f)
        for (const auto& [base, values] : {std::pair<std::uint32_t, const std::array<double, kJoints>*>{0x200, &q_},
                                           {0x210, &theta_}, {0x220, &tau_}}) {
          std::vector<std::uint8_t> frame(16, 0);
          const std::uint32_t id = base + static_cast<std::uint32_t>(f);
          std::memcpy(frame.data(), &id, 4);
          frame[4] = 8;
          for (int k = 0; k < 3; ++k) put16(frame, 8 + 2 * static_cast<std::size_t>(k), scaled((*values)[static_cast<std::size_t>(3 * f + k)]));
          frame[14] = cycle;
          frame[15] = 0x01;  // finger ok
          out.push_back(std::move(frame));
        }
    }
    for (const auto& frame : out) (void)::send(fd, frame.data(), frame.size(), MSG_NOSIGNAL);
    ++cycle;
    cycles_.fetch_add(1);
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
}

// ---- the TCP devices ---------------------------------------------------------------------

DocStreamServer::DocStreamServer(const char (&magic)[5], double rate_hz) : rate_hz_(rate_hz) {
  std::memcpy(magic_, magic, 4);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 1) != 0 || getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0)
    throw std::runtime_error("DocStreamServer: cannot listen on loopback");
  port_ = ntohs(address.sin_port);
}

DocStreamServer::~DocStreamServer() {
  stop();
  ::close(listen_fd_);
}

void DocStreamServer::start() { thread_ = std::thread([this] { run(); }); }

void DocStreamServer::stop() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

void DocStreamServer::setFirstSequence(std::uint32_t first) {
  std::lock_guard lock(mutex_);
  first_sequence_ = first;
}

std::vector<std::vector<std::pair<std::uint8_t, std::uint32_t>>> DocStreamServer::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

void DocStreamServer::dropClient() {
  std::lock_guard lock(mutex_);
  drop_ = true;
}

void DocStreamServer::setRepeatSequence(bool repeat) {
  std::lock_guard lock(mutex_);
  repeat_ = repeat;
}

std::vector<std::uint8_t> DocStreamServer::frame(std::uint8_t type, const std::vector<std::uint8_t>& payload,
                                                 std::uint32_t sequence) const {
  std::vector<std::uint8_t> b(magic_, magic_ + 4);
  b.insert(b.end(), {1, type, 0, 0});
  append32(b, sequence);
  append32(b, static_cast<std::uint32_t>(payload.size()));
  b.insert(b.end(), payload.begin(), payload.end());
  append32(b, documentCrc32(b.data(), b.size()));
  return b;
}

void DocStreamServer::run() {
  while (running_.load()) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    {
      std::lock_guard lock(mutex_);
      next_sequence_ = first_sequence_;  // §1: 1 on a new connection (a hostile server may start elsewhere)
      received_.emplace_back();
      drop_ = false;
    }
    std::vector<std::uint8_t> inbox;
    while (running_.load()) {
      std::uint8_t bytes_in[512];
      const ssize_t got = ::recv(fd, bytes_in, sizeof bytes_in, MSG_DONTWAIT);
      if (got == 0) break;
      if (got > 0) inbox.insert(inbox.end(), bytes_in, bytes_in + got);
      // graspd's frames, header by hand (§1): type at 5, sequence at 8, length at 12; not acted on.
      while (inbox.size() >= 16) {
        std::uint32_t sequence = 0, length = 0;
        std::memcpy(&sequence, inbox.data() + 8, 4);
        std::memcpy(&length, inbox.data() + 12, 4);
        if (inbox.size() < 20 + static_cast<std::size_t>(length)) break;
        std::lock_guard lock(mutex_);
        received_.back().emplace_back(inbox[5], sequence);
        inbox.erase(inbox.begin(), inbox.begin() + 20 + static_cast<std::ptrdiff_t>(length));
      }
      {
        std::lock_guard lock(mutex_);
        if (drop_) break;
      }
      std::vector<std::uint8_t> bytes;
      {
        std::lock_guard lock(mutex_);
        std::uint8_t type = 0;
        std::vector<std::uint8_t> body;
        payload(type, body);
        bytes = frame(type, body, next_sequence_);
        if (!repeat_) ++next_sequence_;
      }
      if (::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) < 0) break;
      sleepSeconds(1.0 / rate_hz_);
    }
    ::close(fd);
  }
}

DocArmServer::DocArmServer() : DocStreamServer("PA10", 200.0) { start(); }
DocArmServer::~DocArmServer() { stop(); }

void DocArmServer::setState(const std::array<double, 3>& position, const std::array<double, 4>& orientation,
                            const std::array<double, 7>& joints, std::uint8_t mode, std::uint8_t fault_code) {
  std::lock_guard lock(mutex_);
  position_ = position;
  orientation_ = orientation;
  joints_ = joints;
  mode_ = mode;
  fault_code_ = fault_code;
}

void DocArmServer::payload(std::uint8_t& type, std::vector<std::uint8_t>& out) {
  type = 16;  // ArmState, 128 bytes (§3)
  time_ns_ += 5'000'000;
  append64(out, time_ns_);
  out.insert(out.end(), {mode_, fault_code_, 0, 0});
  append32(out, 0);  // command_sequence
  for (const double x : position_) appendDouble(out, x);
  for (const double c : orientation_) appendDouble(out, c);
  for (const double j : joints_) appendDouble(out, j);
}

DocTactileServer::DocTactileServer() : DocStreamServer("TKSC", 200.0) { start(); }
DocTactileServer::~DocTactileServer() { stop(); }

void DocTactileServer::setFrame(int rows, int cols, std::uint8_t value) {
  std::lock_guard lock(mutex_);
  rows_ = rows;
  cols_ = cols;
  value_ = value;
}

void DocTactileServer::payload(std::uint8_t& type, std::vector<std::uint8_t>& out) {
  type = 1;  // SenselFrame (§2)
  time_ns_ += 5'000'000;
  append64(out, time_ns_);
  out.insert(out.end(), {static_cast<std::uint8_t>(rows_), static_cast<std::uint8_t>(rows_ >> 8),
                         static_cast<std::uint8_t>(cols_), static_cast<std::uint8_t>(cols_ >> 8), 0, 0, 0, 0});
  out.insert(out.end(), static_cast<std::size_t>(rows_ * cols_), value_);
}

}  // namespace graspd::testing
