// A held object is never let go in the air nor forgotten (docs/faults.md, "Reactions by state"),
// against the sequencer's fake world (sequencer_rig.hpp): torque_limit with the object lifted
// puts it down through ABORT with the hold's least forces (turned, without verified ones, as it
// is turned, opening fully before the hand backs out), a second one holds; a shutdown puts
// it down first; HELD refuses goals until a release or confirm-empty; a reload applies in IDLE
// only and no counter starts again.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "sequencer_rig.hpp"

using graspd::control::HandMode;
using graspd::control::LoopFault;
using graspd::sequencer::ArmRequest;
using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using graspd::testing::SequencerRig;

namespace {

// The index in rig.actions of the first action after `from` matching pred, or -1.
template <class Pred>
int firstAction(const SequencerRig& rig, std::size_t from, Pred pred) {
  for (std::size_t k = from; k < rig.actions.size(); ++k)
    if (pred(rig.actions[k])) return static_cast<int>(k);
  return -1;
}

// The hand opening: a move that is not one of the synchronized moves that let go of a set-down
// object (the springs unloaded, the lift-off).
bool opens(const graspd::sequencer::SequencerActions& a) {
  return a.loop && a.loop->mode == HandMode::MoveTo && !a.loop->synchronized;
}
bool liftsOff(const graspd::sequencer::SequencerActions& a) {
  return a.loop && a.loop->mode == HandMode::MoveTo && a.loop->synchronized;
}
bool movesArm(const graspd::sequencer::SequencerActions& a) {
  return a.arm.kind == ArmRequest::Kind::MoveTo || a.arm.kind == ArmRequest::Kind::Trajectory;
}

}  // namespace

TEST_CASE("torque_limit with the object lifted puts it down with the hold's forces and never opens in the air", "[sequencer]") {
  SequencerRig rig;
  bool turned = false;
  SECTION("holding") { REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty()); REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Holding && rig.arm_targets.size() == 5; })); }
  SECTION("task") {
    turned = true;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Task && !rig.arm_trajectories.empty(); }));
  }
  rig.runUntil([] { return false; }, 0.05);
  const std::uint64_t last_task = rig.force_tasks.back()->id;
  const std::size_t at = rig.actions.size();
  rig.snap.fault = LoopFault::TorqueLimit;
  rig.step();
  // ABORT, not FAULT: the fault is recorded, the outcome says fault, and the loop is told to
  // clear it and force: with the grasp's last verified setpoint (task last_task, answered and
  // verified in this rig) until the relief's own answer is verified.
  REQUIRE(rig.seq.state() == GraspState::Abort);
  CHECK(rig.seq.outcome() == Outcome::Fault);
  CHECK(rig.seq.cause().rfind("torque_limit", 0) == 0);
  CHECK(rig.flight_dumps == 1);
  const auto& relief = rig.actions[at];
  REQUIRE(relief.loop);
  CHECK(relief.loop->mode == HandMode::Force);
  CHECK(relief.loop->clear_fault);
  CHECK_FALSE(relief.loop->watch_contacts);
  REQUIRE(relief.force_task);
  CHECK(relief.force_task->id == last_task + 1);
  CHECK(relief.loop->min_force_task <= last_task);
  CHECK(relief.loop->min_force_task == rig.force_tasks.front()->id);  // no earlier grasp's setpoint
  // The hold's problem: no task state's gravity beside the weight as it is now — and, turned by
  // the task, the way back to the lifted pose: gravity there (in {H}, turned back by the task's
  // 30°) and at the arc's apex, each of standard magnitude.
  CHECK(relief.force_task->task_state == 0);
  if (!turned) {
    CHECK(relief.force_task->extra_gravity_hand.empty());
  } else {
    REQUIRE(relief.force_task->extra_gravity_hand.size() == 2);
    const Eigen::Isometry3d wrist = graspd::sequencer::fromWristPose(rig.snap.arm.pose);
    const Eigen::Vector3d now_in_hand = wrist.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);
    // There, standard gravity; at the apex, the bound that covers the 30° arc: g / cos(15°).
    CHECK(relief.force_task->extra_gravity_hand[0].norm() == Approx(9.81).epsilon(1e-9));
    CHECK(relief.force_task->extra_gravity_hand[1].norm() == Approx(9.81 / std::cos(15.0 * M_PI / 180.0)).epsilon(1e-3));
    const double back = std::acos(std::clamp(relief.force_task->extra_gravity_hand[0].dot(now_in_hand) / (9.81 * 9.81), -1.0, 1.0));
    CHECK(back == Approx(30.0 * M_PI / 180.0).margin(0.02));
  }
  REQUIRE(rig.runUntilState(GraspState::Idle));
  CHECK(rig.seq.outcome() == Outcome::Fault);
  // The hand opens only after the arm was sent down to where the object was taken.
  const int down = firstAction(rig, at + 1, [](const auto& a) { return a.arm.kind == ArmRequest::Kind::MoveTo; });
  const int open = firstAction(rig, at, opens);
  REQUIRE(down >= 0);
  REQUIRE(open >= 0);
  CHECK(down < open);
  CHECK_FALSE(rig.seq.heldObject());
}

// Turned by the task, with no verified relief forces for the way back, the object is set down as
// it is turned: the wrist keeps its orientation on the way down, the hand opens to its pre-shape
// and then to the open posture before the arm moves again (the pre-shape's standoffs were planned
// for the object where the grasp found it), and it backs out along the grasp's retreat in the
// hand's frame.
TEST_CASE("torque_limit turned in the task without verified relief forces sets the object down as it is turned, opens fully, backs out the hand's way", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Task && !rig.arm_trajectories.empty(); }));
  rig.runUntil([] { return false; }, 0.05);
  const Eigen::Isometry3d turned = graspd::sequencer::fromWristPose(rig.snap.arm.pose);
  const Eigen::Isometry3d grasp = rig.plan->wrist_in_world;
  REQUIRE(Eigen::AngleAxisd(turned.linear().transpose() * grasp.linear()).angle() > 20.0 * M_PI / 180.0);
  rig.fail_force_from_task = static_cast<int>(rig.force_tasks.back()->id) + 1;  // the relief's answers
  const std::size_t at = rig.actions.size();
  rig.snap.fault = LoopFault::TorqueLimit;
  rig.step();
  REQUIRE(rig.runUntilState(GraspState::Idle));
  CHECK(rig.seq.outcome() == Outcome::Fault);
  // Arm moves after the fault: the put-down, the back-out, then above.
  std::vector<int> moves, openings, lift_offs;
  for (std::size_t k = at; k < rig.actions.size(); ++k) {
    if (movesArm(rig.actions[k])) moves.push_back(static_cast<int>(k));
    if (opens(rig.actions[k])) openings.push_back(static_cast<int>(k));
    if (liftsOff(rig.actions[k])) lift_offs.push_back(static_cast<int>(k));
  }
  REQUIRE(moves.size() >= 2);
  // Set down, the fingers let go together: every spring unloaded (the motors to the measured
  // links), then the lift-off, then the hand opens.
  REQUIRE(lift_offs.size() == 2);
  CHECK(lift_offs[0] > moves[0]);
  for (int j = 0; j < rig.snap.joint_count; ++j)
    CHECK(rig.actions[static_cast<std::size_t>(lift_offs[0])].loop->target[static_cast<std::size_t>(j)] ==
          rig.snap.joint_position[static_cast<std::size_t>(j)]);
  const Eigen::Isometry3d down = graspd::sequencer::fromWristPose(rig.actions[static_cast<std::size_t>(moves[0])].arm.pose);
  const Eigen::Isometry3d out = graspd::sequencer::fromWristPose(rig.actions[static_cast<std::size_t>(moves[1])].arm.pose);
  CHECK(Eigen::AngleAxisd(down.linear().transpose() * turned.linear()).angle() < 1e-9);  // not turned back
  // Two openings between the put-down and the back-out: the pre-shape, then the open posture.
  REQUIRE(openings.size() == 2);
  CHECK(openings[0] > lift_offs[1]);
  CHECK(openings[1] < moves[1]);
  const Eigen::VectorXd first = Eigen::Map<const Eigen::VectorXd>(rig.actions[static_cast<std::size_t>(openings[0])].loop->target.data(), rig.snap.joint_count);
  const Eigen::VectorXd second = Eigen::Map<const Eigen::VectorXd>(rig.actions[static_cast<std::size_t>(openings[1])].loop->target.data(), rig.snap.joint_count);
  CHECK((second - graspd::testing::rigSettings().sequence.open_posture).norm() < 1e-12);
  CHECK((first - second).norm() > 0.1);  // the pre-shape is not the open posture
  // The retreat in the hand's frame: from the put-down as the pre-grasp (arm target 2 of the
  // approach) is from the grasp (target 3), each seen from its own wrist.
  const Eigen::Isometry3d pregrasp = rig.arm_targets[2], grasp_pose = rig.arm_targets[3];
  CHECK(grasp_pose.isApprox(grasp, 1e-9));
  CHECK((down.inverse() * out).isApprox(grasp_pose.inverse() * pregrasp, 1e-9));
  CHECK((out.translation() - down.translation()).norm() == Approx(graspd::testing::rigSettings().sequence.approach_distance).margin(1e-9));
}

TEST_CASE("A second torque_limit while the object is put down holds it, and the reset leads to HELD", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Holding && rig.arm_targets.size() == 5; }));
  rig.snap.fault = LoopFault::TorqueLimit;
  rig.step();
  REQUIRE(rig.seq.state() == GraspState::Abort);
  rig.step();  // the loop took the relief and cleared the fault
  rig.snap.fault = LoopFault::TorqueLimit;
  rig.step();
  REQUIRE(rig.seq.state() == GraspState::Fault);
  CHECK_THAT(rig.seq.cause(), Catch::Contains("again, while putting the object down"));
  REQUIRE(rig.actions.back().loop);
  CHECK(rig.actions.back().loop->mode == HandMode::Hold);
  REQUIRE(rig.seq.reset(rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Held, 1.0));
  REQUIRE(rig.seq.heldObject());
  CHECK(rig.seq.heldObject()->poses_known);
}

TEST_CASE("The torque relief's own fault is not a new fault until the loop took the relief", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Holding && rig.arm_targets.size() == 5; }));
  rig.snap.fault = LoopFault::TorqueLimit;
  const std::uint64_t generation_before = rig.snap.command_generation;
  graspd::sequencer::SequencerInputs in{rig.now, &rig.snap, nullptr, nullptr};
  const auto relief = rig.seq.step(in);  // not applied: the loop has not taken it yet
  REQUIRE(relief.loop);
  REQUIRE(rig.seq.state() == GraspState::Abort);
  in.now_ns += 5'000'000;
  REQUIRE(rig.snap.command_generation == generation_before);
  (void)rig.seq.step(in);
  CHECK(rig.seq.state() == GraspState::Abort);  // still latched, but from before the relief
}

TEST_CASE("A shutdown with the object in the hand puts it down first, without one it stops at once", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  SECTION("holding") {
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Holding && rig.arm_targets.size() == 5; }));
    const std::size_t at = rig.actions.size();
    REQUIRE(rig.seq.shutdown(rig.now));
    REQUIRE(rig.runUntil([&] { return !rig.seq.heldObject(); }));
    // The hand lets go (the lift-off, then the opening) only once the arm has set it down.
    const int open = firstAction(rig, at, [](const auto& a) { return liftsOff(a) || opens(a); });
    const int down = firstAction(rig, at, movesArm);
    REQUIRE(open > down);
    REQUIRE(rig.runUntilState(GraspState::Idle));
    CHECK(rig.seq.outcome() == Outcome::Aborted);
    CHECK_THAT(rig.seq.cause(), Catch::Contains("SIGTERM"));
    CHECK_FALSE(rig.seq.shutdownRecord(rig.now));  // nothing runs any more
  }
  SECTION("reaching") {
    REQUIRE(rig.runUntilState(GraspState::Reaching));
    CHECK_FALSE(rig.seq.shutdown(rig.now));
    const auto record = rig.seq.shutdownRecord(rig.now);
    REQUIRE(record);
    CHECK((*record)["outcome"] == "aborted");
    CHECK_THAT((*record)["cause"].get<std::string>(), Catch::Contains("SIGTERM") && Catch::Contains("REACHING"));
  }
}

TEST_CASE("HELD refuses goals and commands it cannot act on, and confirm-empty and release leave it", "[sequencer]") {
  SequencerRig rig;
  graspd::sequencer::HeldObject held;
  held.goal_id = "before-the-restart";
  held.since = "the state file says so";
  SECTION("poses unknown: a release is refused, confirm-empty goes to IDLE") {
    rig.seq.enterHeld(held, rig.now);
    REQUIRE(rig.seq.state() == GraspState::Held);
    CHECK_THAT(rig.seq.submit(rig.goal(), rig.now).reason, Catch::Contains("before-the-restart") && Catch::Contains("confirm-empty"));
    CHECK_THAT(rig.seq.release(rig.now), Catch::Contains("put it down by hand"));
    CHECK_THAT(rig.seq.abort(rig.now), Catch::Contains("nothing to abort"));
    CHECK_THAT(rig.seq.reset(rig.now), Catch::Contains("nothing to reset"));
    REQUIRE(rig.seq.confirmEmpty(rig.now).empty());
    CHECK(rig.seq.state() == GraspState::Idle);
    CHECK_THAT(rig.seq.confirmEmpty(rig.now), Catch::Contains("not HELD"));
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  }
  SECTION("poses known: a release puts it down there, an abort of that release holds it again") {
    held.poses_known = true;
    held.put_down = Eigen::Isometry3d(Eigen::Translation3d(0.4, 0.1, 0.2));
    held.pregrasp = Eigen::Isometry3d(Eigen::Translation3d(0.35, 0.1, 0.2));
    held.above = Eigen::Isometry3d(Eigen::Translation3d(0.35, 0.1, 0.3));
    held.opening = Eigen::VectorXd::Constant(rig.hand.model.jointCount(), 0.1);
    rig.seq.enterHeld(held, rig.now);
    REQUIRE(rig.seq.release(rig.now).empty());
    rig.step();
    REQUIRE(rig.seq.state() == GraspState::Release);
    rig.step();
    REQUIRE_FALSE(rig.arm_targets.empty());
    CHECK(rig.arm_targets.back().isApprox(held.put_down, 1e-12));
    // The hand held, not opened, on the way down.
    const int open = firstAction(rig, 0, opens);
    const int down = firstAction(rig, 0, movesArm);
    CHECK((open < 0 || open > down));
    SECTION("to the end") {
      REQUIRE(rig.runUntilState(GraspState::Idle));
      CHECK(rig.arm_targets.size() == 3);
      CHECK(rig.arm_targets[1].isApprox(held.pregrasp, 1e-12));
      CHECK(rig.arm_targets[2].isApprox(held.above, 1e-12));
      CHECK(rig.snap.motor_command[0] == Approx(0.1));
      CHECK(rig.records.size() == 1);
    }
    SECTION("aborted") {
      REQUIRE(rig.seq.abort(rig.now).empty());
      rig.step();
      CHECK(rig.seq.state() == GraspState::Held);
      CHECK(rig.arm_stops == 1);
    }
  }
}

TEST_CASE("A reload applies in IDLE only, and every counter keeps growing across it", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Holding));
  graspd::sequencer::SequencerSettings slower = graspd::testing::rigSettings();
  slower.timeouts.closing = 3.0;
  CHECK_THAT(rig.seq.reconfigure(slower), Catch::Contains("HOLDING") && Catch::Contains("IDLE only"));
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  const std::uint64_t last_task = rig.force_tasks.back()->id;
  const std::uint64_t last_generation = rig.snap.command_generation;
  REQUIRE(rig.seq.reconfigure(slower).empty());
  const std::size_t second = rig.actions.size();
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Holding));
  // The new grasp's first force task and every loop command are newer than the old grasp's, so
  // the loop (which takes only setpoints of min_force_task or later) never applies the old forces.
  CHECK(rig.force_tasks.back()->id > last_task);
  CHECK(rig.snap.command_generation > last_generation);
  int forcing = 0;
  for (std::size_t k = second; k < rig.actions.size(); ++k)
    if (rig.actions[k].loop && rig.actions[k].loop->mode == HandMode::Force) {
      ++forcing;
      CHECK(rig.actions[k].loop->min_force_task > last_task);
    }
  CHECK(forcing >= 2);  // FORCE and the lift in HOLDING
}
