// Where a goal's object is (sequencer/object_pose_source.hpp), against the sequencer's fake
// world (sequencer_rig.hpp): without a put-down a goal asking for the last one is refused by
// field; a grasp that found the object 3 mm off its declared pose sets it down there, and says
// so; the next goal is planned there, or its supplied plan moves there with it; a grasp that
// closes the hand forgets the put-down; another object's put-down is refused by field.
#include <catch2/catch.hpp>

#include "sequencer_rig.hpp"

using graspd::sequencer::GraspState;
using graspd::sequencer::ObjectPoseSource;
using graspd::sequencer::Outcome;
using graspd::testing::SequencerRig;

namespace {

void runToEnd(SequencerRig& rig) {
  rig.step();
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  REQUIRE(rig.seq.outcome() == Outcome::Succeeded);
}

Eigen::Vector3d position(const graspd::config::Json& pose) {
  return {pose["position"][0].get<double>(), pose["position"][1].get<double>(), pose["position"][2].get<double>()};
}

// A grasp whose fingers meet the object 3 mm along the hand's x from where the plan put them
// (the rig's wrist is not turned: {H} axes are the world's; the rig's cylinder lies along y, so
// x is across its axis, where the contacts locate it).
const Eigen::Vector3d kFoundOff(0.003, 0.0, 0.0);

}  // namespace

TEST_CASE("A goal from the last put-down is refused by field until graspd has set an object down", "[sequencer]") {
  SequencerRig rig;
  auto goal = rig.goal(true);
  goal.pose_source = ObjectPoseSource::LastPutDown;
  const auto refused = rig.seq.submit(goal, rig.now);
  CHECK(refused.field == "options.pose_source");
  CHECK_THAT(refused.reason, Catch::Contains("no put-down"));
  CHECK(rig.seq.state() == GraspState::Idle);
}

TEST_CASE("Where a grasp found the object is where it sets it down, and the next goal takes it from there", "[sequencer]") {
  SequencerRig rig;
  rig.contact_offset = kFoundOff;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  runToEnd(rig);
  const Eigen::Vector3d declared = rig.request->object.pose.translation();
  REQUIRE(rig.seq.lastPutDown().has_value());
  CHECK((rig.seq.lastPutDown()->pose.translation() - (declared + kFoundOff)).norm() < 2e-4);
  CHECK(rig.seq.lastPutDown()->goal_id == "rig");
  CHECK((position(rig.records.back()["object"]["put_down_pose"]) - (declared + kFoundOff)).norm() < 2e-4);
  CHECK(rig.records.back()["object"]["pose_source"] == "goal");
  const Eigen::Isometry3d rest = rig.seq.lastPutDown()->pose;
  rig.contact_offset.setZero();

  SECTION("a supplied plan moves with the object: the arm reaches for the grasp 3 mm over") {
    auto goal = rig.goal(true);
    goal.pose_source = ObjectPoseSource::LastPutDown;
    const std::size_t targets = rig.arm_targets.size();
    REQUIRE(rig.seq.submit(goal, rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Closing));
    // The fourth arm target of a goal is its grasp pose (turn, above, pre-grasp, grasp).
    const Eigen::Isometry3d grasp = rig.arm_targets[targets + 3];
    CHECK((grasp.translation() - (rig.plan->wrist_in_world.translation() + kFoundOff)).norm() < 2e-4);
    CHECK(grasp.linear().isApprox(rig.plan->wrist_in_world.linear(), 1e-9));
    // Closing, the fingers may move the object: the put-down is past.
    CHECK_FALSE(rig.seq.lastPutDown().has_value());
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
    CHECK(rig.records.back()["object"]["pose_source"] == "last_put_down");
    CHECK((position(rig.records.back()["object"]["pose"]) - rest.translation()).norm() < 1e-12);
  }
  SECTION("a goal to be planned is planned for the object where it was set down") {
    auto goal = rig.goal();
    goal.pose_source = ObjectPoseSource::LastPutDown;
    const std::size_t from = rig.actions.size();
    REQUIRE(rig.seq.submit(goal, rig.now).empty());
    rig.step();
    std::shared_ptr<const graspd::config::PlanRequest> asked;
    for (std::size_t k = from; k < rig.actions.size(); ++k)
      if (rig.actions[k].plan_request) asked = rig.actions[k].plan_request;
    REQUIRE(asked);
    CHECK(asked->object.pose.isApprox(rest, 1e-12));
    CHECK(rig.request->object.pose.translation() == declared);  // the goal's own request is left as it was
  }
  SECTION("another object's put-down is not this one's pose") {
    auto other = std::make_shared<graspd::config::PlanRequest>(*rig.request);
    std::get<graspd::config::CylinderDimensions>(other->object.dimensions).radius += 0.005;
    auto goal = rig.goal();
    goal.request = other;
    goal.pose_source = ObjectPoseSource::LastPutDown;
    const auto refused = rig.seq.submit(goal, rig.now);
    CHECK(refused.field == "options.pose_source");
    CHECK_THAT(refused.reason, Catch::Contains("is not this goal's cylinder"));
    CHECK(rig.seq.lastPutDown().has_value());
  }
}
