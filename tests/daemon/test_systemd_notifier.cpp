// graspd's end of sd_notify (service/systemd_notifier.hpp) against a socket bound where
// $NOTIFY_SOCKET says, as systemd binds its own: each message arrives as sd_notify(3) words it;
// a systemd that reads nothing never blocks the caller (libsystemd's sd_notify would block at the
// queue's limit, net.unix.max_dgram_qlen): what did not fit is counted, and once the socket is
// read again the next message arrives; an abstract-namespace socket ('@') works; without a usable
// $NOTIFY_SOCKET nothing is sent; $WATCHDOG_USEC is the watchdog's interval.
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "scratch_directory.hpp"
#include "service/systemd_notifier.hpp"
#include "support/notify_socket.hpp"

using graspd::service::SystemdNotifier;
using graspd::testing::NotifySocket;
using graspd::testing::SystemdEnvironment;
using graspd::testing::ScratchDirectory;

namespace {

std::vector<std::string> texts(const NotifySocket::Lines& lines) {
  std::vector<std::string> out;
  for (const auto& line : lines) out.push_back(line.second);
  return out;
}

}  // namespace

TEST_CASE("Each notification arrives as sd_notify words it, and the watchdog's interval is WATCHDOG_USEC") {
  ScratchDirectory dir("notifier");
  const NotifySocket systemd(dir.file("notify.sock"));
  const SystemdEnvironment env(systemd.path(), "400000");
  SystemdNotifier notifier;
  CHECK(notifier.underSystemd());
  CHECK(notifier.watchdogInterval() == std::chrono::microseconds(400000));
  CHECK(notifier.ready("IDLE"));
  CHECK(notifier.status("PLANNING seed"));
  CHECK(notifier.watchdog());
  CHECK(notifier.stopping());
  CHECK(texts(systemd.receive(0.3)) ==
        std::vector<std::string>{"READY=1", "STATUS=IDLE", "STATUS=PLANNING seed", "WATCHDOG=1", "STOPPING=1"});
  CHECK(notifier.dropped() == 0);
}

TEST_CASE("A systemd that reads nothing never blocks the notifier: what does not fit is counted, and the next after a read arrives") {
  ScratchDirectory dir("notifier");
  const NotifySocket systemd(dir.file("notify.sock"));
  const SystemdEnvironment env(systemd.path(), "2000000");
  SystemdNotifier notifier;
  constexpr int kSent = 200;
  std::atomic<int> done{0};
  int delivered = 0;
  std::thread supervisor([&] {
    for (int k = 0; k < kSent; ++k) {
      delivered += notifier.watchdog() ? 1 : 0;
      ++done;
    }
  });
  // A blocking send stops at the queue's limit; then reading everything frees it to finish.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (done < kSent && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const int done_unread = done;
  NotifySocket::Lines heard;
  while (done < kSent) systemd.receiveFor(20, heard);
  supervisor.join();
  CHECK(done_unread == kSent);
  heard = systemd.receive(0.2);
  // The queue holds what Linux allows unread, a few more than max_dgram_qlen; the rest is dropped.
  int qlen = 0;
  std::ifstream("/proc/sys/net/unix/max_dgram_qlen") >> qlen;
  REQUIRE(qlen > 0);
  CHECK(NotifySocket::count(heard, "WATCHDOG=1") == delivered);
  CHECK(delivered >= qlen);
  CHECK(delivered <= qlen + 2);
  CHECK(notifier.dropped() == static_cast<std::uint64_t>(kSent - delivered));
  // Read, the queue has room again.
  CHECK(notifier.status("HOLDING seed"));
  CHECK(texts(systemd.receive(0.2)) == std::vector<std::string>{"STATUS=HOLDING seed"});
  CHECK(notifier.dropped() == static_cast<std::uint64_t>(kSent - delivered));
}

TEST_CASE("An abstract socket ('@' in NOTIFY_SOCKET) is reached, and without a usable NOTIFY_SOCKET nothing is sent") {
  const std::string name = "graspd-notifier-test-" + std::to_string(getpid());
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  REQUIRE(fd >= 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::copy(name.begin(), name.end(), address.sun_path + 1);  // sun_path[0] == '\0': abstract
  REQUIRE(bind(fd, reinterpret_cast<const sockaddr*>(&address), static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size())) == 0);
  {
    const SystemdEnvironment env("@" + name);
    SystemdNotifier notifier;
    CHECK(notifier.watchdogInterval() == std::chrono::microseconds(0));
    CHECK(notifier.watchdog());
    char buffer[64] = {};
    const ssize_t n = recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    CHECK(std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0) == "WATCHDOG=1");
  }
  close(fd);
  for (const std::string& bad : std::vector<std::string>{"relative/notify.sock", "", "/", std::string(200, '/')}) {
    INFO("NOTIFY_SOCKET=" << bad);
    const SystemdEnvironment env(bad);
    SystemdNotifier notifier;
    CHECK(notifier.underSystemd());  // systemd meant to be told; the socket it named is not usable
    CHECK_FALSE(notifier.ready("IDLE"));
    CHECK_FALSE(notifier.watchdog());
  }
  SystemdNotifier unset;
  CHECK_FALSE(unset.underSystemd());
  CHECK_FALSE(unset.watchdog());
  CHECK(unset.dropped() == 0);
}
