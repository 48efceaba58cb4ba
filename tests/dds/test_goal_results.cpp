// GoalResults (dds/goal_results.hpp): a goal's graspd/result waits for its grasp record, carries
// the flight record of a fault, goes out without a record once record_wait has passed, matches
// records to goals in order when ids repeat, and never holds more than its capacity.
#include <catch2/catch.hpp>

#include <string>

#include "dds/goal_results.hpp"
#include "dds/message_bounds.hpp"

namespace {

using graspd::dds::GoalResults;
using graspd::dds::GoalResultSettings;
using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using Kind = graspd::service::ServiceEvent::Kind;

constexpr std::int64_t kSecond = 1'000'000'000;

graspd::service::ServiceEvent ended(const std::string& id, GraspState state, Outcome outcome, const std::string& cause) {
  return {Kind::Ended, id, state, outcome, cause};
}
graspd::service::ServiceEvent written(Kind kind, const std::string& id, const std::string& path) {
  return {kind, id, GraspState::Idle, Outcome::None, path};
}

}  // namespace

TEST_CASE("A goal's result waits for its grasp record, then says how the goal ended and where the record is") {
  GoalResults results;
  graspd::GraspResult r;
  results.ended(ended("seed", GraspState::Idle, Outcome::Aborted, "abort command"), 0);
  CHECK_FALSE(results.takeReady(kSecond, r));  // 1 s: the record may still come
  results.written(written(Kind::Record, "other", "/records/other.json"));  // another goal's: no match
  CHECK_FALSE(results.takeReady(kSecond, r));
  results.written(written(Kind::Record, "seed", "/records/seed.json"));
  REQUIRE(results.takeReady(kSecond, r));
  CHECK(r.goal_id() == "seed");
  CHECK(r.state() == "IDLE");
  CHECK(r.outcome() == "aborted");
  CHECK(r.cause() == "abort command");
  CHECK(r.record() == "/records/seed.json");
  CHECK(r.flight_record().empty());
  CHECK_FALSE(results.takeReady(kSecond, r));  // once
  CHECK(results.waiting() == 0);
}

TEST_CASE("A fault's result carries the flight record written before its grasp record") {
  GoalResults results;
  graspd::GraspResult r;
  results.ended(ended("held", GraspState::Fault, Outcome::Fault, "arm_link"), 0);
  results.written(written(Kind::Fault, "held", "/records/flight.json"));
  CHECK_FALSE(results.takeReady(0, r));  // the flight record alone does not end the wait
  results.written(written(Kind::Record, "held", "/records/held.json"));
  REQUIRE(results.takeReady(0, r));
  CHECK(r.state() == "FAULT");
  CHECK(r.outcome() == "fault");
  CHECK(r.flight_record() == "/records/flight.json");
  CHECK(r.record() == "/records/held.json");
}

TEST_CASE("A result whose record never comes goes out at record_wait, without a record") {
  GoalResultSettings settings;
  settings.record_wait_ns = 2 * kSecond;
  GoalResults results(settings);
  graspd::GraspResult r;
  results.ended(ended("lost", GraspState::Idle, Outcome::Succeeded, ""), 5 * kSecond);
  CHECK_FALSE(results.takeReady(7 * kSecond - 1, r));
  REQUIRE(results.takeReady(7 * kSecond, r));
  CHECK(r.goal_id() == "lost");
  CHECK(r.outcome() == "succeeded");
  CHECK(r.record().empty());
  // A record that comes later finds no result waiting.
  results.written(written(Kind::Record, "lost", "/records/lost.json"));
  CHECK_FALSE(results.takeReady(8 * kSecond, r));
}

TEST_CASE("Records match goals in the order the goals ended when a client reuses an id") {
  GoalResults results;
  graspd::GraspResult r;
  results.ended(ended("same", GraspState::Idle, Outcome::Aborted, "first"), 0);
  results.ended(ended("same", GraspState::Idle, Outcome::Succeeded, ""), 0);
  results.written(written(Kind::Record, "same", "/records/1.json"));
  REQUIRE(results.takeReady(0, r));
  CHECK(r.cause() == "first");
  CHECK(r.record() == "/records/1.json");
  CHECK_FALSE(results.takeReady(0, r));
  results.written(written(Kind::Record, "same", "/records/2.json"));
  REQUIRE(results.takeReady(0, r));
  CHECK(r.outcome() == "succeeded");
  CHECK(r.record() == "/records/2.json");
}

TEST_CASE("Beyond its capacity the oldest waiting result goes out as it is, and a long cause is cut to the failure bound") {
  GoalResultSettings settings;
  settings.capacity = 2;
  GoalResults results(settings);
  graspd::GraspResult r;
  results.ended(ended("a", GraspState::Idle, Outcome::Aborted, std::string(5000, 'x')), 0);
  results.ended(ended("b", GraspState::Idle, Outcome::Aborted, ""), 0);
  CHECK_FALSE(results.takeReady(0, r));
  results.ended(ended("c", GraspState::Idle, Outcome::Aborted, ""), 0);
  REQUIRE(results.takeReady(0, r));
  CHECK(r.goal_id() == "a");
  CHECK(r.cause().size() <= graspd::dds::MessageBounds::kFailureBytes);
  CHECK(r.cause().size() > 100);
  CHECK_FALSE(results.takeReady(0, r));
  CHECK(results.waiting() == 2);
}
