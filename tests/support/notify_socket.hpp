// NotifySocket: systemd's end of sd_notify for tests. A datagram socket bound at a path, which
// a graspd under test finds in $NOTIFY_SOCKET; receive() collects every line sent (READY=1,
// STATUS=…, WATCHDOG=1, STOPPING=1) with the steady-clock time it arrived. NotifyListener
// receives on one in the background for as long as it lives: sd_notify blocks its caller once
// ten datagrams wait unread (Linux's net.unix.max_dgram_qlen), so a graspd in the test's own
// process needs its notifications read all the time.
#pragma once

#include <catch2/catch.hpp>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace graspd::testing {

class NotifySocket {
 public:
  using Clock = std::chrono::steady_clock;
  using Lines = std::vector<std::pair<Clock::time_point, std::string>>;

  explicit NotifySocket(std::string path) : path_(std::move(path)) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    REQUIRE(fd_ >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    REQUIRE(path_.size() < sizeof address.sun_path);
    std::copy(path_.begin(), path_.end(), address.sun_path);
    REQUIRE(bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  }
  ~NotifySocket() { close(fd_); }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  // Every line of every message received within `seconds`, with when it came.
  Lines receive(double seconds) const {
    Lines lines;
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < until) receiveFor(20, lines);
    return lines;
  }
  // Appends the lines of one message if one comes within `timeout_ms`.
  void receiveFor(int timeout_ms, Lines& lines) const {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return;
    char buffer[4096];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n <= 0) return;
    std::istringstream text(std::string(buffer, static_cast<std::size_t>(n)));
    for (std::string line; std::getline(text, line);) lines.emplace_back(Clock::now(), line);
  }
  const std::string& path() const { return path_; }

  static int count(const Lines& lines, const std::string& line) {
    return static_cast<int>(std::count_if(lines.begin(), lines.end(), [&](const auto& l) { return l.second == line; }));
  }
  // When each line equal to `line` came.
  static std::vector<Clock::time_point> times(const Lines& lines, const std::string& line) {
    std::vector<Clock::time_point> out;
    for (const auto& [when, text] : lines)
      if (text == line) out.push_back(when);
    return out;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

// $NOTIFY_SOCKET (and $WATCHDOG_USEC, when given) for one scope: what a SystemdNotifier made in
// it reads, unset again at its end however the test leaves.
class SystemdEnvironment {
 public:
  explicit SystemdEnvironment(const std::string& socket, const char* watchdog_usec = nullptr) {
    setenv("NOTIFY_SOCKET", socket.c_str(), 1);
    if (watchdog_usec != nullptr) setenv("WATCHDOG_USEC", watchdog_usec, 1);
  }
  ~SystemdEnvironment() {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
  }
  SystemdEnvironment(const SystemdEnvironment&) = delete;
  SystemdEnvironment& operator=(const SystemdEnvironment&) = delete;
};

// Receives on a NotifySocket in a thread of its own from construction to destruction.
class NotifyListener {
 public:
  explicit NotifyListener(std::string path) : socket_(std::move(path)), thread_([this] { listen(); }) {}
  ~NotifyListener() {
    stop_ = true;
    thread_.join();
  }
  NotifyListener(const NotifyListener&) = delete;
  NotifyListener& operator=(const NotifyListener&) = delete;

  const std::string& path() const { return socket_.path(); }
  // Every line received so far, with when it came.
  NotifySocket::Lines lines() const {
    std::lock_guard lock(mutex_);
    return lines_;
  }

 private:
  void listen() {
    while (!stop_) {
      NotifySocket::Lines some;
      socket_.receiveFor(20, some);
      std::lock_guard lock(mutex_);
      lines_.insert(lines_.end(), some.begin(), some.end());
    }
  }

  NotifySocket socket_;
  mutable std::mutex mutex_;
  NotifySocket::Lines lines_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts once the rest is built
};

}  // namespace graspd::testing
