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

namespace {

// What a perception node saw: the rig's object 4 mm along x and −2 mm along y of {W} from its
// declared pose, turned 3° about the world's vertical.
graspd::sequencer::ObservedObject seenOff(const SequencerRig& rig) {
  graspd::sequencer::ObservedObject seen;
  seen.source = "camera-1";
  seen.dimensions = rig.request->object.dimensions;
  seen.pose = rig.request->object.pose;
  seen.pose.translation() += Eigen::Vector3d(0.004, -0.002, 0.0);
  seen.pose.linear() = Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * seen.pose.linear();
  seen.age = 0.12;
  return seen;
}

bool said(const SequencerRig& rig, const std::string& text) {
  for (const auto& a : rig.actions)
    for (const std::string& e : a.events)
      if (e.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("A goal from graspd/object_pose is taken where the perception node saw the object", "[sequencer]") {
  SequencerRig rig;
  const graspd::sequencer::ObservedObject seen = seenOff(rig);
  const Eigen::Vector3d centre = rig.request->object.pose.translation();

  SECTION("a supplied plan turns and slides with the object: the wrist about the object's centre") {
    auto goal = rig.goal(true);
    goal.pose_source = ObjectPoseSource::Topic;
    goal.observed = seen;
    REQUIRE(rig.seq.submit(goal, rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Closing));
    // The grasp, worked out as a turn of 3° about the vertical through the declared centre, then
    // the slide: c′ + R_z(3°)(w − c).
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d expected = seen.pose.translation() + turn * (rig.plan->wrist_in_world.translation() - centre);
    const Eigen::Isometry3d grasp = rig.arm_targets[3];
    CHECK((grasp.translation() - expected).norm() < 1e-9);
    CHECK(grasp.linear().isApprox(turn * rig.plan->wrist_in_world.linear(), 1e-9));
    // √(4² + 2²) = 4.47 mm and 3.0° from the goal's pose, said as the goal starts.
    CHECK(said(rig, "object pose from graspd/object_pose (\"camera-1\", 120 ms old)"));
    CHECK(said(rig, "4.5 mm and 3.0° from the goal's"));
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
    const auto& object = rig.records.back()["object"];
    CHECK(object["pose_source"] == "topic");
    CHECK(object["observed"]["source"] == "camera-1");
    CHECK(object["observed"]["age_s"].get<double>() == Approx(0.12));
    CHECK((position(object["pose"]) - seen.pose.translation()).norm() < 1e-12);
  }
  SECTION("a goal to be planned is planned where the object was seen") {
    auto goal = rig.goal();
    goal.pose_source = ObjectPoseSource::Topic;
    goal.observed = seen;
    REQUIRE(rig.seq.submit(goal, rig.now).empty());
    rig.step();
    std::shared_ptr<const graspd::config::PlanRequest> asked;
    for (const auto& a : rig.actions)
      if (a.plan_request) asked = a.plan_request;
    REQUIRE(asked);
    CHECK(asked->object.pose.isApprox(seen.pose, 1e-12));
  }
  SECTION("refused by field: no sample, another object, a tilt a supplied plan cannot follow") {
    auto goal = rig.goal(true);
    goal.pose_source = ObjectPoseSource::Topic;
    auto refused = rig.seq.submit(goal, rig.now);
    CHECK(refused.field == "options.pose_source");
    CHECK_THAT(refused.reason, Catch::Contains("carries no sample"));

    graspd::sequencer::ObservedObject bigger = seen;
    std::get<graspd::config::CylinderDimensions>(bigger.dimensions).radius += 0.0015;  // over the 1 mm
    goal.observed = bigger;
    refused = rig.seq.submit(goal, rig.now);
    CHECK(refused.field == "options.pose_source");
    CHECK_THAT(refused.reason, Catch::Contains("\"camera-1\" sees a cylinder") && Catch::Contains("not this goal's cylinder"));

    graspd::sequencer::ObservedObject tilted = seen;
    tilted.pose.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix() * tilted.pose.linear();
    goal.observed = tilted;
    refused = rig.seq.submit(goal, rig.now);
    CHECK(refused.field == "options.pose_source");
    CHECK_THAT(refused.reason, Catch::Contains("tilted by 2.9°"));
    CHECK(rig.seq.state() == GraspState::Idle);

    // 0.5 mm of difference is the same object.
    graspd::sequencer::ObservedObject close = seen;
    std::get<graspd::config::CylinderDimensions>(close.dimensions).radius += 0.0005;
    goal.observed = close;
    CHECK(rig.seq.submit(goal, rig.now).empty());
  }
}
