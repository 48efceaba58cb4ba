// DeviceLink's stale judgement, from the I/O thread's own observations (docs/faults.md, "Stale
// links"): time spent listening without a sample counts, each wait at most for what it asked plus
// 5 ms, so a machine stall (one wait overslept by 60 ms) is not a silent device, while 40 ms of
// waits that each came back empty is. And the I/O thread's scheduling: SCHED_FIFO at io_priority
// when the process may, refused under io_realtime require when it may not.
#include <catch2/catch.hpp>

#include "rt/monotonic_clock.hpp"
#include "support/realtime_privileges.hpp"
#include "transport/device_link.hpp"
#include "transport/io_thread.hpp"

using graspd::drivers::CycleStatus;
using graspd::transport::DeviceLink;
using graspd::transport::LinkSettings;

namespace {

constexpr std::int64_t kMs = 1'000'000;

LinkSettings thirtyMs() {
  LinkSettings link;
  link.stale_after_ms = 30;
  link.io_silent_after_ms = 500;
  return link;
}

}  // namespace

TEST_CASE("One wait overslept by a stalled machine is not a silent device, waits that stay empty are", "[drivers][stale]") {
  const LinkSettings link = thirtyMs();
  DeviceLink d;
  const std::int64_t t0 = graspd::rt::monotonicNowNs();
  d.sampleArrived(t0);
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Ok);
  // The machine stalls 60 ms inside one 1 ms wait: 1 + 5 ms of it count.
  d.ioLooked(t0 + 60 * kMs, 1 * kMs);
  CHECK(d.silentNs() == 6 * kMs);
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Ok);
  // Then 24 more empty 1 ms waits: 30 ms listened in vain, not yet more than 30.
  for (int k = 1; k <= 24; ++k) d.ioLooked(t0 + (60 + k) * kMs, 1 * kMs);
  CHECK(d.silentNs() == 30 * kMs);
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Ok);
  d.ioLooked(t0 + 85 * kMs, 1 * kMs);  // 31 ms
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Stale);
  // A good sample ends the silence.
  d.sampleArrived(t0 + 89 * kMs);
  CHECK(d.silentNs() == 0);
  CHECK(d.statusOf(true, t0 + 89 * kMs, link) == CycleStatus::Ok);
}

TEST_CASE("An I/O thread that stops looking is stale after io_silent_after_ms, no sample yet is stale, a fault is a fault", "[drivers][stale]") {
  LinkSettings link = thirtyMs();
  link.io_silent_after_ms = 50;
  DeviceLink d;
  CHECK(d.statusOf(true, 0, link) == CycleStatus::Stale);  // never a sample
  const std::int64_t t0 = graspd::rt::monotonicNowNs();
  d.sampleArrived(t0);
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Ok);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));  // nobody looked for 60 ms
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Stale);
  d.latchFault("hand fault frame: code 3");
  CHECK(d.statusOf(true, t0, link) == CycleStatus::Fault);
  CHECK(d.diagnostics("unix:/x").fault == "hand fault frame: code 3");
  CHECK(d.statusOf(false, t0, link) == CycleStatus::Fault);
}

using graspd::testing::fifoGrantable;
using graspd::testing::policyOfThisThread;

TEST_CASE("The I/O thread runs SCHED_FIFO at io_priority where the process may, and says so", "[drivers][realtime]") {
  graspd::transport::IoThread io;
  LinkSettings link;
  link.io_priority = 10;
  std::atomic<int> policy{-2};
  const auto started = io.start("test_io", link, [&](const std::atomic<bool>& running) {
    policy.store(policyOfThisThread());
    while (running.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  CHECK(started.ok);  // warn: it runs either way
  CHECK_THAT(started.report, Catch::StartsWith("I/O thread test_io: ") && Catch::Contains("SCHED_FIFO priority 10"));
  while (policy.load() == -2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(policy.load() == (fifoGrantable() ? SCHED_FIFO : SCHED_OTHER));
  io.stop();
  link.io_priority = 0;
  int ordinary = -2;
  CHECK(io.start("test_io", link, [&](const std::atomic<bool>&) { ordinary = policyOfThisThread(); }).report ==
        "I/O thread test_io: ordinary (io_priority 0)");
  io.stop();
  CHECK(ordinary == SCHED_OTHER);
}

TEST_CASE("io_realtime require refuses to start an I/O thread without its priority, naming what is missing", "[drivers][realtime]") {
  // Certainly refused: CAP_SYS_NICE dropped on the starting thread (a new thread inherits the
  // set) and RLIMIT_RTPRIO 0.
  const graspd::testing::NoRealtimePriorityLimit no_rtprio;
  REQUIRE(no_rtprio.ok());
  graspd::transport::IoThread::StartResult result;
  bool body_ran = false, dropped = false;
  std::thread([&] {
    dropped = graspd::testing::dropSysNiceOnThisThread();
    graspd::transport::IoThread io;
    LinkSettings link;
    link.io_priority = 10;
    link.io_realtime_required = true;
    result = io.start("test_io", link, [&](const std::atomic<bool>&) { body_ran = true; });
  }).join();
  REQUIRE(dropped);
  CHECK_FALSE(result.ok);
  CHECK_FALSE(body_ran);
  CHECK_THAT(result.report, Catch::Contains("SCHED_FIFO priority 10: no (errno 1)"));
  CHECK_THAT(result.report, Catch::Contains("LimitRTPRIO"));
}
