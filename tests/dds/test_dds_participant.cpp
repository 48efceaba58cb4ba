// graspd's participant on its own: the QoS of each topic as the interface's table says, a sample
// delivered on loopback, a late reader handed the last plan (transient-local) but not an old
// status (volatile), and the interface lookup of dds.interfaces. Each test case has its own
// domain id (201–209 here; the end-to-end tests take 210–229), so cases run side by side.
#include <catch2/catch.hpp>

#include <chrono>
#include <functional>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "dds/dds_participant.hpp"
#include "graspd.h"

namespace {

using graspd::dds::DdsParticipant;
using graspd::dds::Topic;
namespace fdds = eprosima::fastdds::dds;

bool waitUntil(const std::function<bool()>& done, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

}  // namespace

TEST_CASE("Each topic's writer and reader carry the QoS of graspd's interface table") {
  DdsParticipant p({201, {}, {}}, "qos");
  struct Row {
    Topic topic;
    const char* name;
    fdds::ReliabilityQosPolicyKind reliability;
    fdds::DurabilityQosPolicyKind durability;
    int depth;
    fdds::HistoryQosPolicyKind history;
  };
  const Row table[] = {
      {Topic::Goal, "graspd/goal", fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 64, fdds::KEEP_ALL_HISTORY_QOS},
      {Topic::Command, "graspd/command", fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 64, fdds::KEEP_ALL_HISTORY_QOS},
      {Topic::Status, "graspd/status", fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1, fdds::KEEP_LAST_HISTORY_QOS},
      {Topic::Plan, "graspd/plan", fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1, fdds::KEEP_LAST_HISTORY_QOS},
      {Topic::Forces, "graspd/forces", fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 4, fdds::KEEP_LAST_HISTORY_QOS},
      {Topic::Refusal, "graspd/refusal", fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 64, fdds::KEEP_LAST_HISTORY_QOS},
      {Topic::Result, "graspd/result", fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 64, fdds::KEEP_LAST_HISTORY_QOS},
      {Topic::ObjectPose, "graspd/object_pose", fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, 1, fdds::KEEP_LAST_HISTORY_QOS},
  };
  for (const Row& row : table) {
    INFO(row.name);
    CHECK(std::string(graspd::dds::topicName(row.topic)) == row.name);
    const fdds::DataWriterQos w = p.writer(row.topic).get_qos();
    const fdds::DataReaderQos r = p.reader(row.topic).get_qos();
    CHECK(w.reliability().kind == row.reliability);
    CHECK(r.reliability().kind == row.reliability);
    CHECK(w.durability().kind == row.durability);
    CHECK(r.durability().kind == row.durability);
    CHECK(w.history().kind == row.history);
    CHECK(r.history().kind == row.history);
    if (row.history == fdds::KEEP_LAST_HISTORY_QOS) {
      CHECK(w.history().depth == row.depth);
      CHECK(r.history().depth == row.depth);
    } else {  // keep-all: the resource limits bound it
      CHECK(w.resource_limits().max_samples == row.depth);
      CHECK(r.resource_limits().max_samples == row.depth);
    }
    CHECK(p.writer(row.topic).get_topic()->get_type_name() == graspd::dds::typeName(row.topic));
  }
}

TEST_CASE("A late reader gets the last plan, and no old status") {
  DdsParticipant server({202, {}, {}}, "server");
  graspd::GraspPlan plan;
  plan.goal_id("first");
  REQUIRE(server.writer(Topic::Plan).write(&plan));
  plan.goal_id("last");
  REQUIRE(server.writer(Topic::Plan).write(&plan));
  graspd::GraspStatus status;
  status.goal_id("old");
  REQUIRE(server.writer(Topic::Status).write(&status));

  DdsParticipant client({202, {}, {}}, "client");
  auto& plans = client.reader(Topic::Plan);
  auto& statuses = client.reader(Topic::Status);
  REQUIRE(waitUntil([&] { return client.matchedWriters(Topic::Plan) == 1 && client.matchedWriters(Topic::Status) == 1; }, 10.0));
  graspd::GraspPlan got;
  REQUIRE(waitUntil([&] { return graspd::dds::takeNext(plans, got); }, 5.0));
  CHECK(got.goal_id() == "last");  // keep-last 1: only the newest is kept for late joiners
  CHECK_FALSE(graspd::dds::takeNext(plans, got));
  graspd::GraspStatus old;
  CHECK_FALSE(graspd::dds::takeNext(statuses, old));
  // Now matched, a new status arrives.
  status.goal_id("new");
  REQUIRE(waitUntil([&] {
    (void)server.writer(Topic::Status).write(&status);
    return graspd::dds::takeNext(statuses, old);
  }, 5.0));
  CHECK(old.goal_id() == "new");
}

TEST_CASE("Participants on different domains do not see each other") {
  DdsParticipant a({203, {}, {}}, "a");
  DdsParticipant b({204, {}, {}}, "b");
  (void)a.writer(Topic::Goal);
  (void)b.reader(Topic::Goal);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(a.matchedReaders(Topic::Goal) == 0);
  DdsParticipant c({203, {}, {}}, "c");
  (void)c.reader(Topic::Goal);
  CHECK(waitUntil([&] { return a.matchedReaders(Topic::Goal) == 1; }, 10.0));
}

TEST_CASE("dds.interfaces names interfaces that exist and have an IPv4 address") {
  CHECK(graspd::dds::interfaceAddress("lo") == "127.0.0.1");
  CHECK_THROWS_WITH(graspd::dds::interfaceAddress("no-such-if0"), Catch::Contains("no network interface named \"no-such-if0\""));
  CHECK_THROWS_WITH(DdsParticipant({205, {"no-such-if0"}, {}}, "x"), Catch::Contains("dds.interfaces"));
  CHECK_THROWS_WITH(DdsParticipant({233, {}, {}}, "x"), Catch::Contains("dds.domain"));
}
