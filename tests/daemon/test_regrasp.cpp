// A closing that finds the object off its pose, tried again (sequencer_regrasp.cpp), against the
// sequencer's fake world (sequencer_rig.hpp): a finger that misses an object 4 mm off locates it
// from the four that touch, re-opens all together, backs out, and the second closing, planned
// there, holds; a planned goal asks the worker for a plan at the located pose; a closing that
// keeps failing ends after sequence.grasp_attempts closings with the last cause and every
// earlier one in the record; with one attempt, without a contact to locate from, or aborted
// during the re-open, the goal ends the way it says.
#include <catch2/catch.hpp>

#include "sequencer_rig.hpp"

using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using graspd::testing::SequencerRig;

namespace {

// The rig's wrist is not turned ({H} axes are the world's) and its cylinder lies along y: 4 mm
// along x is across the axis, where contacts locate it, and outside no region (a shift the fit
// explains moves the contacts and the object alike).
const Eigen::Vector3d kOff(0.004, 0.0, 0.0);

Eigen::Vector3d position(const graspd::config::Json& pose) {
  return {pose["position"][0].get<double>(), pose["position"][1].get<double>(), pose["position"][2].get<double>()};
}

bool ended(const SequencerRig& rig) { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }

int count(const std::vector<GraspState>& visited, GraspState s) {
  return static_cast<int>(std::count(visited.begin(), visited.end(), s));
}

// The middle finger misses on the first closing only; the four others touch the object kOff away
// from where the goal declares it.
void missOnceOff(SequencerRig& rig) {
  rig.missing_finger = 2;
  rig.contact_offset = kOff;
  REQUIRE(rig.runUntilState(GraspState::Closing));
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Planning; }));
  rig.missing_finger = -1;
}

}  // namespace

TEST_CASE("A finger that misses an object 4 mm off: located from the four that touch, re-opened, the second closing holds", "[sequencer]") {
  SequencerRig rig;
  const Eigen::Vector3d declared = rig.request->object.pose.translation();
  REQUIRE(rig.seq.submit(rig.goal(true), rig.now).empty());
  const std::size_t targets_before = rig.arm_targets.size();
  missOnceOff(rig);
  // The re-open: every finger back to the pre-shape in one synchronized move, the arm held.
  const auto& reopen = rig.actions.back();
  REQUIRE(reopen.loop.has_value());
  CHECK(reopen.loop->mode == graspd::control::HandMode::MoveTo);
  CHECK(reopen.loop->synchronized);
  CHECK(reopen.arm.kind == graspd::sequencer::ArmRequest::Kind::Hold);
  CHECK_FALSE(reopen.plan_request);  // a supplied plan is moved, not planned
  REQUIRE(rig.runUntil([&] { return ended(rig); }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  CHECK(count(rig.visited, GraspState::Closing) == 2);
  CHECK(count(rig.visited, GraspState::Abort) == 0);
  // Arm targets: turn, above, pre-grasp, grasp; then back out to the same pre-grasp; then the
  // new approach's turn, above, pre-grasp and grasp, 4 mm over with the object.
  REQUIRE(rig.arm_targets.size() >= targets_before + 9);
  const auto& t = rig.arm_targets;
  CHECK((t[targets_before + 4].translation() - t[targets_before + 2].translation()).norm() < 1e-12);
  const Eigen::Isometry3d regrasp = t[targets_before + 8];
  CHECK((regrasp.translation() - (rig.plan->wrist_in_world.translation() + kOff)).norm() < 2e-4);
  CHECK(regrasp.linear().isApprox(rig.plan->wrist_in_world.linear(), 1e-9));
  // The record: the failed closing, where the object was thought to be and where it was found.
  const auto& record = rig.records.back();
  REQUIRE(record["attempts"].size() == 1);
  const auto& first = record["attempts"][0];
  CHECK(first["outcome"] == "finger_missed");
  CHECK(first["located_from_contacts"] == 4);
  CHECK(first["shift_m"].get<double>() == Approx(0.004).margin(2e-4));
  CHECK((position(first["object_pose"]) - declared).norm() < 1e-12);
  CHECK((position(first["located_pose"]) - (declared + kOff)).norm() < 2e-4);
  CHECK((position(record["object"]["pose"]) - (declared + kOff)).norm() < 2e-4);
}

TEST_CASE("A goal to be planned is re-planned by the worker for the object where the contacts found it", "[sequencer]") {
  SequencerRig rig;
  const Eigen::Vector3d declared = rig.request->object.pose.translation();
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  rig.step();
  missOnceOff(rig);
  const auto& reopen = rig.actions.back();
  REQUIRE(reopen.plan_request);
  CHECK((reopen.plan_request->object.pose.translation() - (declared + kOff)).norm() < 2e-4);
  CHECK(reopen.plan_request->object.pose.linear().isApprox(rig.request->object.pose.linear(), 1e-12));
  // The re-plan's answer waits for the hand to be out: the new approach starts from the pre-grasp.
  REQUIRE(rig.runUntil([&] { return ended(rig); }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  int plan_requests = 0;
  for (const auto& a : rig.actions) plan_requests += a.plan_request ? 1 : 0;
  CHECK(plan_requests == 2);
}

TEST_CASE("A closing that keeps failing ends after grasp_attempts closings, naming each", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.hand.model.fingerCount() == 5);
  SECTION("a finger that always misses: three closings, then the hand backs out") {
    rig.missing_finger = 2;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    rig.step();
    REQUIRE(rig.runUntil([&] { return ended(rig); }));
    CHECK(rig.seq.outcome() == Outcome::FingerMissed);
    CHECK_THAT(rig.seq.cause(), Catch::StartsWith("closing 3 of 3: finger middle reached its planned angle"));
    CHECK(count(rig.visited, GraspState::Closing) == 3);
    CHECK(rig.visited[rig.visited.size() - 2] == GraspState::Abort);
    const auto& attempts = rig.records.back()["attempts"];
    REQUIRE(attempts.size() == 2);
    CHECK(attempts[0]["closing"] == 1);
    CHECK(attempts[1]["closing"] == 2);
    CHECK(attempts[1]["outcome"] == "finger_missed");
  }
  SECTION("a contact slid along the cylinder's axis, where no fit can see it: three closings") {
    const Eigen::Isometry3d object_in_hand = rig.plan->wrist_in_world.inverse() * rig.request->object.pose;
    rig.thumb_offset = 0.0055 * object_in_hand.linear().col(2);  // region 4 mm + δp 1 mm
    REQUIRE(rig.seq.submit(rig.goal(true), rig.now).empty());
    REQUIRE(rig.runUntil([&] { return ended(rig); }));
    CHECK(rig.seq.outcome() == Outcome::ContactOutsideRegion);
    CHECK_THAT(rig.seq.cause(), Catch::StartsWith("closing 3 of 3: finger thumb"));
    CHECK(count(rig.visited, GraspState::Contact) == 3);
    const auto& attempts = rig.records.back()["attempts"];
    REQUIRE(attempts.size() == 2);
    CHECK(attempts[0]["outcome"] == "contact_outside_region");
    CHECK(attempts[0]["shift_m"].get<double>() < 1e-4);  // along the axis: not located
  }
}

TEST_CASE("Without closings left, without a contact to locate from, or aborted while re-opening, the goal ends as it says", "[sequencer]") {
  SequencerRig rig;
  SECTION("grasp_attempts 1: the first miss ends the goal") {
    auto settings = graspd::testing::rigSettings();
    settings.sequence.grasp_attempts = 1;
    REQUIRE(rig.seq.reconfigure(settings).empty());
    rig.missing_finger = 2;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    rig.step();
    REQUIRE(rig.runUntil([&] { return ended(rig); }));
    CHECK(rig.seq.outcome() == Outcome::FingerMissed);
    CHECK_THAT(rig.seq.cause(), Catch::StartsWith("finger middle"));
    CHECK(count(rig.visited, GraspState::Closing) == 1);
    CHECK(rig.records.back()["attempts"].empty());
  }
  SECTION("no finger touches: nothing to locate the object from") {
    rig.fingers_touch = false;
    rig.missing_finger = 0;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    rig.step();
    REQUIRE(rig.runUntil([&] { return ended(rig); }));
    CHECK(rig.seq.outcome() == Outcome::FingerMissed);
    CHECK_THAT(rig.seq.cause(), Catch::EndsWith("not retried: no finger touches the object to locate it from"));
    CHECK(count(rig.visited, GraspState::Closing) == 1);
  }
  SECTION("an abort while the hand re-opens backs out to above the object") {
    REQUIRE(rig.seq.submit(rig.goal(true), rig.now).empty());
    const std::size_t targets_before = rig.arm_targets.size();
    missOnceOff(rig);
    REQUIRE(rig.seq.abort(rig.now).empty());
    REQUIRE(rig.runUntil([&] { return ended(rig); }));
    CHECK(rig.seq.outcome() == Outcome::Aborted);
    CHECK(rig.visited[rig.visited.size() - 2] == GraspState::Abort);
    // turn, above, pre-grasp, grasp; then pre-grasp and above on the way out.
    REQUIRE(rig.arm_targets.size() == targets_before + 6);
    CHECK((rig.arm_targets.back().translation() - rig.arm_targets[targets_before + 1].translation()).norm() < 1e-12);
  }
}
