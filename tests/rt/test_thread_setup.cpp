// Real-time thread set-up: settings validated with the field named; the report says what was
// granted; Require refuses exactly when something was not; Warn's warnings carry errno and fix.
#include <pthread.h>
#include <sched.h>

#include <cerrno>

#include <algorithm>
#include <cstring>
#include <thread>

#include <catch2/catch.hpp>

#include "rt/thread_setup.hpp"
#include "support/realtime_privileges.hpp"

using namespace graspd::rt;

using graspd::testing::fifoGrantable;

TEST_CASE("Real-time settings are validated, naming the field", "[rt]") {
  RealtimeSettings s;
  s.priority = 99;
  CHECK_THROWS_WITH(validateRealtimeSettings(s), Catch::Contains("priority must be in 1..98"));
  s.priority = 80;
  s.cpu = 4096;
  CHECK_THROWS_WITH(validateRealtimeSettings(s), Catch::Contains("cpu must be -1"));
  s.cpu = -1;
  s.thread_name = "a-name-longer-than-15";
  CHECK_THROWS_WITH(validateRealtimeSettings(s), Catch::Contains("thread_name must be at most 15"));
}

TEST_CASE("Set-up reports each privilege, and the thread gets what the report says", "[rt]") {
  // On a thread of its own, so the test runner's thread keeps its scheduling.
  RealtimeReport report;
  int policy_seen = -1, priority_seen = -1;
  char name_seen[16] = {};
  std::thread([&] {
    RealtimeSettings s;
    s.policy = RealtimePolicy::Require;
    s.priority = 10;
    s.cpu = 0;
    s.lock_memory = false;  // mlockall is process-wide: not in a unit test
    s.thread_name = "rt_test";
    report = setUpRealtimeThread(s);
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy_seen, &param);
    priority_seen = param.sched_priority;
    pthread_getname_np(pthread_self(), name_seen, sizeof name_seen);
  }).join();
  REQUIRE(report.results.size() == 5);  // name, affinity, prefault, timer slack, priority
  CHECK(std::string(name_seen) == "rt_test");
  const auto& priority = report.results.back();
  CHECK(priority.what == "SCHED_FIFO priority 10");
  CHECK(priority.granted == fifoGrantable());
  if (priority.granted) {
    CHECK(policy_seen == SCHED_FIFO);
    CHECK(priority_seen == 10);
  } else {
    CHECK(policy_seen != SCHED_FIFO);
    CHECK(priority.error != 0);
    CHECK_THAT(priority.message, Catch::Contains("LimitRTPRIO") && Catch::Contains("CAP_SYS_NICE") &&
                                     Catch::Contains("CONFIG_RT_GROUP_SCHED"));
    CHECK_THAT(priority.message, Catch::Contains(std::strerror(priority.error)));
  }
  CHECK(report.refused == !priority.granted);  // the other four are granted to any thread (cpu 0 exists)
  INFO(report.summary());
  CHECK_THAT(report.summary(), Catch::StartsWith("policy require"));
}

TEST_CASE("Warn runs without privileges it could not get", "[rt]") {
  // A priority this thread is certainly refused: no CAP_SYS_NICE on it, and RLIMIT_RTPRIO 0.
  const graspd::testing::NoRealtimePriorityLimit no_rtprio;
  REQUIRE(no_rtprio.ok());
  RealtimeReport report;
  int policy_seen = -1;
  bool dropped = false;
  std::thread([&] {
    dropped = graspd::testing::dropSysNiceOnThisThread();
    RealtimeSettings s;
    s.policy = RealtimePolicy::Warn;
    s.priority = 10;
    s.lock_memory = false;
    s.stack_prefault_bytes = 64 * 1024;
    report = setUpRealtimeThread(s);
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy_seen, &param);
  }).join();
  REQUIRE(dropped);
  CHECK_FALSE(report.refused);  // Warn: it runs …
  CHECK(policy_seen == SCHED_OTHER);  // … as an ordinary thread …
  const auto& priority = report.results.back();
  CHECK(priority.what == "SCHED_FIFO priority 10");
  CHECK_FALSE(priority.granted);
  CHECK(priority.error == EPERM);
  // … and says so: exactly one warning, the priority's, with errno's text and the fix.
  REQUIRE(report.warnings().size() == 1);
  CHECK_THAT(report.warnings()[0], Catch::Contains("SCHED_FIFO priority 10") && Catch::Contains(std::strerror(EPERM)) &&
                                       Catch::Contains("LimitRTPRIO"));
}
