// Goal after goal on one world, each taking the object where the one before set it down
// (options.pose_source = last_put_down): a put-down lands the object a few millimetres from where
// it was taken, and a goal planned on the pose its file declares then closes beside it. Judged
// by what becomes of the object: each goal's grasp, and how far graspd's put-down pose is from
// where the world says the object lies.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "graspd_rig.hpp"
#include "seed_goal.hpp"

using graspd::sequencer::GraspState;
using graspd::sequencer::ObjectPoseSource;
using graspd::sequencer::Outcome;
using graspd::service::ServiceEvent;
using Kind = graspd::service::ServiceEvent::Kind;

namespace {

constexpr int kGoals = 10;

// One goal of the run, as the world and graspd saw it.
struct GoalRun {
  Outcome outcome = Outcome::None;
  std::string cause;
  std::string said;                       // graspd's transitions and events
  Eigen::Vector3d before, after;          // m, {W}: the object's centre in the world
  Eigen::Vector3d let_go = Eigen::Vector3d::Constant(NAN);  // …as the fingers began to let go
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // {W}: the cylinder's axis after it
  std::optional<Eigen::Vector3d> put_down;  // m, {W}: where graspd says it set the object down
};

Eigen::Vector3d positionOf(const graspd::config::Json& pose) {
  return {pose["position"][0].get<double>(), pose["position"][1].get<double>(), pose["position"][2].get<double>()};
}

// The seed's cylinder lifted, held for a moment and set down again, with its stored plan (the
// subject is the object's pose, not the planner): the plan moves with the object.
GoalRun runGoal(graspd::testing::GraspdRig& rig, int k, ObjectPoseSource source) {
  auto goal = graspd::testing::seedGoal("consecutive-" + std::to_string(k), graspd::testing::SeedPlan::Stored);
  goal.skip_task = true;
  goal.hold_time = 0.3;
  goal.pose_source = source;
  GoalRun run;
  run.before = rig.world.snapshot().object_pose.translation();
  const std::size_t from = rig.events.size();
  REQUIRE(rig.daemon->submitGoal(goal));
  const int answer = rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::GoalAccepted || e.kind == Kind::GoalRejected; }, 30.0, from);
  REQUIRE(answer >= 0);
  const ServiceEvent taken = rig.events.snapshot()[static_cast<std::size_t>(answer)].event;
  INFO("goal " << k << ": " << taken.text);
  REQUIRE(taken.kind == Kind::GoalAccepted);
  // The world's object when graspd says it set it down (the fingers about to let go).
  const auto set_down_or_ended = [](const ServiceEvent& e) {
    return e.text.rfind("object set down", 0) == 0 || e.kind == Kind::Finished || e.kind == Kind::Fault;
  };
  const int let_go = rig.events.waitFor(set_down_or_ended, 300.0, from);
  if (let_go >= 0 && rig.events.snapshot()[static_cast<std::size_t>(let_go)].event.kind == Kind::Transition)
    run.let_go = rig.world.snapshot().object_pose.translation();
  const int ended = rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Finished || e.kind == Kind::Fault; }, 300.0, from);
  INFO("goal " << k << ": graspd said:\n" << rig.transitionsSince(from));
  REQUIRE(ended >= 0);
  run.said = rig.transitionsSince(from);
  const ServiceEvent end = rig.events.snapshot()[static_cast<std::size_t>(ended)].event;
  run.outcome = end.outcome;
  run.cause = end.kind == Kind::Finished && end.outcome != Outcome::Succeeded ? rig.daemon->status().cause : "";
  if (rig.daemon->status().state == GraspState::Fault) return run;
  const int record = rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Record; }, 10.0, from);
  REQUIRE(record >= 0);
  std::ifstream in(rig.events.snapshot()[static_cast<std::size_t>(record)].event.text);
  const auto doc = graspd::config::Json::parse(in);
  if (doc["object"]["put_down_pose"].is_object()) run.put_down = positionOf(doc["object"]["put_down_pose"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the world comes to rest
  run.after = rig.world.snapshot().object_pose.translation();
  run.axis = rig.world.snapshot().object_pose.linear().col(2);
  return run;
}

}  // namespace

// Hidden from the default run and from CI for its time alone (2 min 37 s sanitized): CI's 30
// minutes are spent. Run it by its tag [consecutive] (README, "Building by hand").
// Measured 2026-12-24 in the penalty world (sanitized build, two runs): 10 of 10 succeeded in
// each; in the first, one goal needed a second closing (its first found a contact 6.6 mm from
// its plan and was re-planned where the contacts put the object), in the second none did. Before the re-plan and the fingers' own overshoot margin
// (grasp_motion.hpp, closingTarget) 2 of 10 succeeded: the index, pre-shaped 3 mm off at its
// flexion limit, could close only 2 mm past its plan and missed an object a put-down left
// 2–2.5 mm off, and the fingers that did touch rolled the cylinder on by up to 10 mm.
// graspd's put-down pose is 2.3–2.5 mm off the world's across the axis, where the contacts see
// the cylinder; along its axis they cannot, and the object's creep of ~0.45 mm per goal adds up
// (4.6 mm after ten): the closing that finds it too far is the one that re-plans.
TEST_CASE("Ten goals in a row on one world, each from the last put-down: nine or more succeed, and graspd knows where it set the object down", "[.][integration][consecutive]") {
  graspd::testing::GraspdRig rig;
  // The next grasp takes its contacts on the object where graspd says it lies: an error of the
  // put-down pose moves every contact by as much on the object, and CONTACT re-plans (or, its
  // closings spent, refuses) one farther from its plan than its region plus the tactile
  // uncertainty.
  const auto request = graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml"));
  const double region = std::max(request.settings.problem.deviation_radius, graspd::sequencer::SequencerSettings{}.contact_region_floor) +
                        rig.config.uncertainty.contact_uncertainty;
  CAPTURE(region);
  int succeeded = 0;
  bool succeeded_last = false;
  std::string report;
  for (int k = 0; k < kGoals; ++k) {
    INFO(report);
    // From the last put-down; after a goal that set nothing down (it failed), from the goal's
    // declared pose, as a client would: graspd knows no better then.
    const bool put_down = rig.daemon->status().state == GraspState::Idle && k > 0 && succeeded_last;
    const GoalRun run = runGoal(rig, k, put_down ? ObjectPoseSource::LastPutDown : ObjectPoseSource::Goal);
    succeeded_last = run.outcome == Outcome::Succeeded;
    std::ostringstream line;
    line << "goal " << k << ": " << graspd::sequencer::toString(run.outcome) << (run.cause.empty() ? "" : " (" + run.cause + ")")
         << ", the world's object moved "
         << (run.after - run.before).head<2>().norm() * 1e3 << " mm (" << (run.after - run.let_go).norm() * 1e3
         << " mm of it as the hand let go)";
    if (run.put_down) {
      const Eigen::Vector3d off = *run.put_down - run.after;
      const double along = off.dot(run.axis);
      line << ", graspd's put-down pose is " << (off - along * run.axis).norm() * 1e3 << " mm off across the axis, "
           << along * 1e3 << " mm along it [before " << run.before.transpose() << ", let go " << run.let_go.transpose()
           << ", after " << run.after.transpose() << ", graspd " << run.put_down->transpose() << ", axis "
           << run.axis.transpose() << "]";
    }
    report += line.str() + "\n";
    INFO("goal " << k << ": graspd said:\n" << run.said);
    REQUIRE(rig.daemon->status().state == GraspState::Idle);
    if (run.outcome != Outcome::Succeeded) continue;
    ++succeeded;
    REQUIRE(run.put_down.has_value());
    // Across the axis, where the contacts locate a cylinder, graspd knows where it set it down.
    const Eigen::Vector3d off = *run.put_down - run.after;
    CHECK((off - off.dot(run.axis) * run.axis).norm() < region);
  }
  INFO(report);
  CHECK(succeeded >= kGoals - 1);
  WARN(report);
}
