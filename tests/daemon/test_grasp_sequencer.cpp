// The grasp sequencer against a fake world (sequencer_rig.hpp): every transition of the grasp
// procedure, every time-out, every failure outcome and fault, and a reset and a new goal after
// each — with a fake clock, no threads and no sockets.
#include <catch2/catch.hpp>

#include "sequencer_rig.hpp"

using graspd::control::LoopFault;
using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using graspd::testing::SequencerRig;
using graspd::testing::rigSettings;

namespace {

// After an outcome the sequencer must accept the next goal and carry it through.
void requireNewGoalSucceeds(SequencerRig& rig) {
  rig.arm_follows = rig.hand_follows = rig.fingers_touch = rig.points_valid = true;
  rig.answer_plans = rig.answer_forces = rig.forces_feasible = rig.plan_feasible = true;
  rig.missing_finger = -1;
  rig.contact_offset.setZero();
  rig.thumb_offset.setZero();
  rig.fail_force_from_task = 1 << 30;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  rig.step();
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  REQUIRE(rig.seq.outcome() == Outcome::Succeeded);
}

void failAndRecover(SequencerRig& rig, GraspState at, Outcome expected, double seconds = 120.0) {
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  rig.step();
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }, seconds));
  CHECK(rig.seq.outcome() == expected);
  CHECK(std::find(rig.visited.begin(), rig.visited.end(), at) != rig.visited.end());
  REQUIRE_FALSE(rig.records.empty());
  CHECK(rig.records.back()["outcome"] == std::string(graspd::sequencer::toString(expected)));
  requireNewGoalSucceeds(rig);
}

}  // namespace

TEST_CASE("A goal goes through every state of the grasp in order and succeeds", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  rig.step();
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  const std::vector<GraspState> expected{GraspState::Idle,    GraspState::Planning, GraspState::Reaching,
                                         GraspState::Closing, GraspState::Contact,  GraspState::Force,
                                         GraspState::Holding, GraspState::Task,     GraspState::Release,
                                         GraspState::Idle};
  CHECK(rig.visited == expected);
  REQUIRE(rig.records.size() == 1);
  CHECK(rig.records[0]["goal"] == "rig");
  CHECK(rig.records[0]["contacts"].size() == 5);
  // One force task at contact, one per task state after the first (the seed's four states) and
  // one per leg of RELEASE's way back through them.
  CHECK(rig.force_tasks.size() == 7);
}

TEST_CASE("The arm turns high, comes down to the pre-grasp, grasps, lifts, turns through each task state, and backs out", "[sequencer]") {
  SequencerRig rig;
  const Eigen::Isometry3d start = graspd::sequencer::fromWristPose(rig.snap.arm.pose);
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  const Eigen::Isometry3d& grasp = rig.plan->wrist_in_world;
  const auto& cfg = graspd::testing::rigSettings().sequence;
  // turn, above, pre-grasp, grasp, lift, 3 task states, back through states 2 and 1 to the lift,
  // put down, pre-grasp, above
  REQUIRE(rig.arm_targets.size() == 14);
  REQUIRE(rig.arm_trajectories.size() == 6);  // the task's three turns and the three back
  const auto& t = rig.arm_targets;
  // The turn happens where the arm started (raised, never lowered), in the final orientation.
  CHECK((t[0].translation().head<2>() - start.translation().head<2>()).norm() < 1e-12);
  CHECK(t[0].translation().z() >= start.translation().z());
  CHECK(t[0].linear().isApprox(grasp.linear(), 1e-12));
  // Above the pre-grasp at the turn's height; the pre-grasp approach_distance from the grasp.
  CHECK((t[1].translation().head<2>() - t[2].translation().head<2>()).norm() < 1e-12);
  CHECK(t[1].translation().z() == Approx(t[0].translation().z()).margin(1e-12));
  CHECK((t[2].translation() - grasp.translation()).norm() == Approx(cfg.approach_distance).margin(1e-12));
  CHECK(t[3].isApprox(grasp, 1e-12));
  CHECK((t[4].translation() - grasp.translation()).isApprox(Eigen::Vector3d(0, 0, cfg.lift_height), 1e-12));
  // In task state k the object, carried rigidly by the hand, sees exactly the task's gravity g_k:
  // object pose = wrist_k · (wrist_lift⁻¹ · object_lifted), gravity in {O} = Rᵀ (0, 0, −9.81).
  Eigen::Isometry3d object_lifted = rig.request->object.pose;
  object_lifted.translation().z() += cfg.lift_height;
  const Eigen::Isometry3d object_in_hand = t[4].inverse() * object_lifted;
  for (int k = 1; k <= 3; ++k) {
    const Eigen::Isometry3d object_k = t[static_cast<std::size_t>(4 + k)] * object_in_hand;
    const Eigen::Vector3d g_object = object_k.linear().transpose() * Eigen::Vector3d(0, 0, -9.81);
    CHECK((g_object - rig.request->task->gravity[static_cast<std::size_t>(k)]).norm() < 1e-9);
    CHECK((object_k.translation() - object_lifted.translation()).norm() < 1e-12);  // turned about its centre
  }
  CHECK(t[8].isApprox(t[6], 1e-12));
  CHECK(t[9].isApprox(t[5], 1e-12));
  CHECK(t[10].isApprox(t[4], 1e-12));
  // Put down where the object rested (it did not move in this hand), put_down_clearance higher.
  CHECK(t[11].linear().isApprox(grasp.linear(), 1e-12));
  CHECK((t[11].translation() - grasp.translation()).isApprox(Eigen::Vector3d(0, 0, cfg.put_down_clearance), 1e-9));
  CHECK(t[12].isApprox(t[2], 1e-12));
  CHECK(t[13].isApprox(t[1], 1e-12));
  // Each task state's forces hold the object where it is, where it goes, and on the way: the
  // gravity of the pose it turns to ({H}), and the apex of the arc between (longer than g).
  int task_tasks = 0;
  for (const auto& task : rig.force_tasks) {
    if (task->extra_gravity_hand.empty() || task->task_state == 0) continue;  // the hold, the way back
    REQUIRE(task->extra_gravity_hand.size() == 2);
    const Eigen::Isometry3d& target = t[static_cast<std::size_t>(5 + task_tasks)];
    CHECK((task->extra_gravity_hand[0] - target.linear().transpose() * Eigen::Vector3d(0, 0, -9.81)).norm() < 1e-9);
    CHECK(task->extra_gravity_hand[1].norm() > 9.81);
    ++task_tasks;
  }
  CHECK(task_tasks == 3);
}

TEST_CASE("RELEASE puts the object down where it rested, located in the hand again from the contacts", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Task));
  // The object sank 3 mm in the hand during the task (soft joints): every contact 3 mm lower in {W}.
  const Eigen::Isometry3d lifted = graspd::sequencer::fromWristPose(rig.snap.arm.pose);
  REQUIRE(rig.runUntilState(GraspState::Release));
  const Eigen::Vector3d sink = lifted.linear().transpose() * Eigen::Vector3d(0, 0, -0.003);
  for (auto& f : rig.snap.fingers)
    for (int k = 0; k < 3; ++k) f.point[static_cast<std::size_t>(k)] += sink[k];
  const std::size_t before = rig.arm_targets.size();
  REQUIRE(rig.runUntil([&] { return rig.arm_targets.size() >= before + 4; }));  // back through 2 and 1 to the lift, then down
  const Eigen::Isometry3d& grasp = rig.plan->wrist_in_world;
  const double raised = rig.arm_targets[before + 3].translation().z() - grasp.translation().z();
  CHECK(raised == Approx(0.003 + graspd::testing::rigSettings().sequence.put_down_clearance).margin(1e-4));
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
}

// The last task state's forces were verified for its own turn only. RELEASE turns the object
// back to the lifted pose the way the task turned it, leg by leg through the task states' poses
// in reverse, each leg's forces (gravity where it ends and at the apex of its arc) solved and
// answered before the arm turns; a leg without verified forces within timeouts_s.force sets the
// object down where that leg began, as it is turned there.
TEST_CASE("RELEASE turns the object back from the task leg by leg, each leg only on forces verified for it", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Task));
  std::vector<Eigen::Isometry3d> poses{graspd::sequencer::fromWristPose(rig.snap.arm.pose)};  // lifted, then states 1–3
  REQUIRE(rig.runUntil([&] { return rig.arm_trajectories.size() == 3; }));  // state 3's forces taken: its turn
  for (int k = 0; k < 3; ++k) poses.push_back(graspd::sequencer::fromWristPose(rig.arm_trajectories[static_cast<std::size_t>(k)].back().pose));
  const int first_leg = static_cast<int>(rig.force_tasks.back()->id) + 1;
  int legs_verified = 3;  // the legs turned back: 3 → 2, 2 → 1, 1 → lifted
  bool answered = true;
  SECTION("every leg verified") {}
  SECTION("the first leg refused") {
    rig.fail_force_from_task = first_leg;
    legs_verified = 0;
  }
  SECTION("the second leg refused") {
    rig.fail_force_from_task = first_leg + 1;
    legs_verified = 1;
  }
  SECTION("the first leg never answered") {
    rig.answer_forces = false;
    legs_verified = 0;
    answered = false;
  }
  REQUIRE(rig.runUntilState(GraspState::Release));
  const std::size_t at = rig.actions.size();
  const std::int64_t released = rig.now;
  REQUIRE(rig.runUntilState(GraspState::Idle));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  std::vector<int> tasks, moves;
  bool told = false;
  for (std::size_t k = at; k < rig.actions.size(); ++k) {
    const auto& a = rig.actions[k];
    if (a.force_task) tasks.push_back(static_cast<int>(k));
    if (a.arm.kind != graspd::sequencer::ArmRequest::Kind::None) moves.push_back(static_cast<int>(k));
    for (const auto& e : a.events) told = told || e.find("RELEASE: no verified forces to turn the object back with") != std::string::npos;
  }
  CHECK(told == (legs_verified < 3));
  REQUIRE(tasks.size() == static_cast<std::size_t>(std::min(legs_verified + 1, 3)));
  REQUIRE(moves.size() >= static_cast<std::size_t>(legs_verified + 1));
  for (int leg = 0; leg < static_cast<int>(tasks.size()); ++leg) {
    // Leg `leg` turns from state 3 − leg to 2 − leg (0: lifted), an arc of 30°: its force task
    // is the hold's (no task state), with gravity where it ends ({H}) and at the arc's apex,
    // g / cos(15°) for the chord midpoint of a circular arc of 30°.
    const auto& task = *rig.actions[static_cast<std::size_t>(tasks[static_cast<std::size_t>(leg)])].force_task;
    const Eigen::Isometry3d& from = poses[static_cast<std::size_t>(3 - leg)];
    const Eigen::Isometry3d& to = poses[static_cast<std::size_t>(2 - leg)];
    const double arc = Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle();
    CHECK(arc == Approx(30.0 * M_PI / 180.0).margin(1e-6));
    CHECK(task.id == static_cast<std::uint64_t>(first_leg + leg));
    CHECK(task.task_state == 0);
    REQUIRE(task.extra_gravity_hand.size() == 2);
    CHECK((task.extra_gravity_hand[0] - to.linear().transpose() * Eigen::Vector3d(0, 0, -9.81)).norm() < 1e-9);
    CHECK(task.extra_gravity_hand[1].norm() == Approx(9.81 / std::cos(arc / 2.0)).epsilon(1e-3));
    // The arm waits for the answer (the rig answers at the step after the task is set); on
    // verified forces it turns along the arc, to where the leg ends.
    const auto& move = rig.actions[static_cast<std::size_t>(moves[static_cast<std::size_t>(leg)])].arm;
    if (answered) CHECK(moves[static_cast<std::size_t>(leg)] == tasks[static_cast<std::size_t>(leg)] + 1);
    if (leg < legs_verified) {
      CHECK(move.kind == graspd::sequencer::ArmRequest::Kind::Trajectory);
      CHECK(graspd::sequencer::fromWristPose(move.pose).isApprox(to, 1e-9));
    }
  }
  // Then down: in the grasp's orientation when turned all the way back, else as it is turned
  // where the refused leg began.
  const auto& down = rig.actions[static_cast<std::size_t>(moves[static_cast<std::size_t>(legs_verified)])].arm;
  CHECK(down.kind == graspd::sequencer::ArmRequest::Kind::MoveTo);
  const Eigen::Isometry3d& from = poses[static_cast<std::size_t>(3 - legs_verified)];
  CHECK(Eigen::AngleAxisd(graspd::sequencer::fromWristPose(down.pose).linear().transpose() * from.linear()).angle() < 1e-9);
  if (!answered) CHECK(static_cast<double>(rig.now - released) * 1e-9 >= rigSettings().timeouts.force);
  // The grasp record lists each leg answered: where it turned back to, and whether it was verified.
  REQUIRE_FALSE(rig.records.empty());
  const auto& legs = rig.records.back()["way_back"];
  REQUIRE(legs.size() == (answered ? tasks.size() : 0u));
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    CHECK(legs[leg]["to_task_state"] == static_cast<int>(2 - leg));
    CHECK(legs[leg]["applied"] == (static_cast<int>(leg) < legs_verified));
    CHECK(legs[leg].contains("reason") == (static_cast<int>(leg) >= legs_verified));
  }
}

TEST_CASE("A plan supplied with the goal skips PLANNING", "[sequencer]") {
  SequencerRig rig;
  rig.answer_plans = false;
  REQUIRE(rig.seq.submit(rig.goal(true), rig.now).empty());
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  CHECK(std::find(rig.visited.begin(), rig.visited.end(), GraspState::Planning) == rig.visited.end());
}

TEST_CASE("A second goal while one runs is refused with the running goal's state", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Closing));
  const std::string refused = rig.seq.submit(rig.goal(), rig.now).reason;
  CHECK(refused.find("is running (state CLOSING)") != std::string::npos);
}

TEST_CASE("Each waiting state times out into a reported outcome, and a new goal succeeds after", "[sequencer]") {
  SequencerRig rig;
  SECTION("planning") {
    rig.answer_plans = false;
    failAndRecover(rig, GraspState::Planning, Outcome::Timeout);
  }
  SECTION("reaching") {
    rig.arm_follows = false;
    failAndRecover(rig, GraspState::Reaching, Outcome::Timeout);
  }
  SECTION("closing") {
    rig.fingers_touch = false;
    failAndRecover(rig, GraspState::Closing, Outcome::Timeout);
  }
  SECTION("contact") {
    rig.points_valid = false;
    failAndRecover(rig, GraspState::Contact, Outcome::Timeout);
  }
  SECTION("force") {
    rig.answer_forces = false;
    failAndRecover(rig, GraspState::Force, Outcome::Timeout);
  }
}

TEST_CASE("An arm that stops following while holding or in a task state times out, and the goal backs out", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  SECTION("holding") { REQUIRE(rig.runUntilState(GraspState::Holding)); }
  SECTION("task") { REQUIRE(rig.runUntilState(GraspState::Task)); }
  rig.arm_follows = false;
  // The arm no longer moves: the waiting state times out, ABORT cannot put the object down
  // either, and its own time-out ends in FAULT with the arm stopped and the hand held (the
  // loop was forcing: a fault the sequencer raises itself sends Hold too).
  REQUIRE(rig.runUntilState(GraspState::Fault, 200.0));
  CHECK(rig.arm_stops >= 1);
  CHECK(rig.flight_dumps == 1);
  CHECK(rig.seq.cause().find("ABORT did not complete") != std::string::npos);
  REQUIRE(rig.actions.back().loop);
  CHECK(rig.actions.back().loop->mode == graspd::control::HandMode::Hold);
  // The object is still in the hand: the reset leads to HELD, which refuses goals until a
  // release puts it down where it was taken.
  rig.arm_follows = true;
  REQUIRE(rig.seq.reset(rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Held));
  CHECK_THAT(rig.seq.submit(rig.goal(), rig.now).reason, Catch::Contains("an object may be in the hand"));
  const std::size_t before = rig.arm_targets.size();
  REQUIRE(rig.seq.release(rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Idle));
  CHECK(rig.seq.outcome() == Outcome::Aborted);
  REQUIRE(rig.arm_targets.size() == before + 3);  // down to where it was taken, the pre-grasp, up
  const Eigen::Vector3d down = rig.arm_targets[before].translation() - rig.plan->wrist_in_world.translation();
  CHECK(down.head<2>().norm() < 1e-4);
  CHECK(std::abs(down.z() - rigSettings().sequence.put_down_clearance) < 1e-3);
  requireNewGoalSucceeds(rig);
}

TEST_CASE("A failing goal names its cause, backs out, and the next goal succeeds", "[sequencer]") {
  SequencerRig rig;
  SECTION("no feasible plan") {
    rig.plan_feasible = false;
    failAndRecover(rig, GraspState::Planning, Outcome::PlanInfeasible);
    CHECK(rig.records.front()["cause"] == "rhc: fingertip 3 off the surface by 2 mm");
  }
  SECTION("a wrist pose outside the workspace") {
    rig.plan->wrist_in_world.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntil([&] { return rig.seq.outcome() != Outcome::None; }));
    CHECK(rig.seq.outcome() == Outcome::PlanRejected);
    CHECK(rig.seq.cause().find("workspace") != std::string::npos);
    CHECK(rig.arm_targets.empty());  // nothing moved
    rig.plan = graspd::testing::rigPlan(*rig.request);
    requireNewGoalSucceeds(rig);
  }
  SECTION("a finger that reaches its planned angle without contact") {
    rig.missing_finger = 2;
    failAndRecover(rig, GraspState::Closing, Outcome::FingerMissed);
    CHECK(rig.records.front()["cause"].get<std::string>().find("finger middle") != std::string::npos);
  }
  SECTION("a contact outside its region") {
    rig.thumb_offset = Eigen::Vector3d(0.0, 0.0, 0.010);  // one contact 10 mm off, the region is 4 mm
    failAndRecover(rig, GraspState::Contact, Outcome::ContactOutsideRegion);
    const std::string cause = rig.records.front()["cause"].get<std::string>();
    CHECK(cause.find("finger thumb") != std::string::npos);
    CHECK(cause.find("outside its region of 4.0 mm by more than its own uncertainty of 1.0 mm") != std::string::npos);
  }
  SECTION("no feasible forces") {
    rig.forces_feasible = false;
    failAndRecover(rig, GraspState::Force, Outcome::ForceInfeasible);
  }
  SECTION("no feasible forces for a task state") {
    rig.fail_force_from_task = 3;
    failAndRecover(rig, GraspState::Task, Outcome::ForceInfeasible);
  }
}

TEST_CASE("A contact beyond its region by less than its own uncertainty is taken and farther out the goal fails", "[sequencer]") {
  // The thumb's contact slid along the cylinder's axis: a position fit of a cylinder cannot see
  // that direction, so on the object the contact lies exactly that far from its plan. The region
  // is 4 mm and δp (uncertainty.contact_uncertainty) 1 mm.
  SequencerRig rig;
  const Eigen::Isometry3d object_in_hand = rig.plan->wrist_in_world.inverse() * rig.request->object.pose;
  const Eigen::Vector3d axis = object_in_hand.linear().col(2);
  SECTION("4.5 mm: the true contact may be inside, the grasp goes on") {
    rig.thumb_offset = 0.0045 * axis;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle && rig.seq.outcome() != Outcome::None; }));
    CHECK(rig.seq.outcome() == Outcome::Succeeded);
    REQUIRE_FALSE(rig.records.empty());
    CHECK(rig.records.back()["contacts"][0]["deviation_m"].get<double>() == Approx(0.0045).margin(1e-5));
  }
  SECTION("5.5 mm: outside by more than δp") {
    rig.thumb_offset = 0.0055 * axis;
    failAndRecover(rig, GraspState::Contact, Outcome::ContactOutsideRegion);
    CHECK(rig.records.front()["cause"].get<std::string>().find("5.5 mm from the planned one") != std::string::npos);
  }
}

TEST_CASE("The force problem takes the tactile contact uncertainty and the located object, whatever the deviation from the plan", "[sequencer]") {
  SequencerRig rig;
  {
    rig.contact_offset = Eigen::Vector3d(0.003, 0.0, 0.0);  // inside the 4 mm regions
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Holding));
    REQUIRE_FALSE(rig.force_tasks.empty());
    CHECK(rig.force_tasks[0]->contact_uncertainty == 0.001);  // config/graspd.yaml's uncertainty.contact_uncertainty
    // The object was located 3 mm over: its pose in the hand moved by the offset.
    const Eigen::Isometry3d wrist = rig.plan->wrist_in_world;  // the grasp pose, where CONTACT measured
    const Eigen::Vector3d given = (wrist.inverse() * rig.request->object.pose).translation();
    CHECK((rig.force_tasks[0]->object_in_hand.translation() - given - rig.contact_offset).norm() < 2e-4);
  }
  CHECK(rig.force_tasks[0]->mass == 0.1);
  CHECK(rig.force_tasks[0]->friction == 0.3);
}

TEST_CASE("Every loop fault but torque_limit ends in FAULT naming it, holding, and a reset leads to HELD", "[sequencer]") {
  for (const LoopFault fault : {LoopFault::HandLink, LoopFault::TactileLink, LoopFault::ArmLink, LoopFault::Overrun,
                                LoopFault::ContactLost, LoopFault::Slip, LoopFault::BadSample, LoopFault::Tracking}) {
    CAPTURE(graspd::control::toString(fault));
    SequencerRig rig;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Holding));
    rig.snap.fault = fault;
    rig.snap.fault_finger = 1;
    rig.step();
    REQUIRE(rig.seq.state() == GraspState::Fault);
    CHECK(rig.seq.outcome() == Outcome::Fault);
    CHECK(rig.seq.cause().rfind(std::string(graspd::control::toString(fault)), 0) == 0);
    CHECK(rig.actions.back().arm.kind == graspd::sequencer::ArmRequest::Kind::Stop);
    REQUIRE(rig.actions.back().loop);
    CHECK(rig.actions.back().loop->mode == graspd::control::HandMode::Hold);
    CHECK(rig.flight_dumps == 1);
    CHECK(rig.records.size() == 1);
    if (fault == LoopFault::ContactLost || fault == LoopFault::Slip) CHECK(rig.seq.cause().find("(index)") != std::string::npos);
    CHECK_FALSE(rig.seq.submit(rig.goal(), rig.now).empty());  // a goal waits for the reset
    REQUIRE(rig.seq.heldObject());
    REQUIRE(rig.seq.reset(rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Held, 1.0));
    CHECK(rig.seq.submit(rig.goal(), rig.now).reason.find(std::string(graspd::control::toString(fault))) != std::string::npos);
    REQUIRE(rig.seq.release(rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Idle, 60.0));
    CHECK_FALSE(rig.seq.heldObject());
    requireNewGoalSucceeds(rig);
  }
}

TEST_CASE("A fault with nothing in the hand resets to IDLE, and torque_limit there opens slowly", "[sequencer]") {
  for (const LoopFault fault : {LoopFault::HandLink, LoopFault::TorqueLimit}) {
    CAPTURE(graspd::control::toString(fault));
    SequencerRig rig;
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Closing));
    rig.snap.fault = fault;
    rig.step();
    REQUIRE(rig.seq.state() == GraspState::Fault);
    REQUIRE(rig.actions.back().loop);
    CHECK((rig.actions.back().loop->mode == graspd::control::HandMode::MoveTo) == (fault == LoopFault::TorqueLimit));
    CHECK_FALSE(rig.seq.heldObject());
    REQUIRE(rig.seq.reset(rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Idle, 1.0));
    requireNewGoalSucceeds(rig);
  }
}

TEST_CASE("A reset is refused while the fault persists, and taken once it clears", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Closing));
  rig.snap.fault = LoopFault::TactileLink;
  rig.persistent_fault = LoopFault::TactileLink;
  rig.step();
  REQUIRE(rig.seq.state() == GraspState::Fault);
  CHECK(rig.seq.reset(rig.now).empty());  // taken; the loop's persisting fault refuses it below
  rig.runUntil([] { return false; }, 1.0);
  CHECK(rig.seq.state() == GraspState::Fault);
  // The refusal is a refusal (graspd publishes it on graspd/refusal), not a transition line.
  int refusals = 0;
  for (const auto& a : rig.actions)
    for (const auto& r : a.refusals) refusals += r == "reset refused: tactile_link persists" ? 1 : 0;
  CHECK(refusals == 1);
  rig.persistent_fault = LoopFault::None;
  REQUIRE(rig.seq.reset(rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Idle, 1.0));
  CHECK(rig.seq.reset(rig.now).find("nothing to reset") != std::string::npos);
}

TEST_CASE("An abort while closing opens the hand and retreats and while holding it puts the object down first", "[sequencer]") {
  SequencerRig rig;
  SECTION("closing") {
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntilState(GraspState::Closing));
    rig.seq.abort(rig.now);
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
    CHECK(rig.seq.outcome() == Outcome::Aborted);
    // Arm: turn, above, pre-grasp, grasp, then back to the pre-grasp and up.
    REQUIRE(rig.arm_targets.size() == 6);
    CHECK(rig.arm_targets[4].isApprox(rig.arm_targets[2], 1e-12));
    CHECK(rig.arm_targets[5].isApprox(rig.arm_targets[1], 1e-12));
  }
  SECTION("holding") {
    REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Holding && rig.arm_targets.size() == 5; }));
    rig.step();
    rig.seq.abort(rig.now);
    const std::size_t aborted_at = rig.actions.size();
    REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
    CHECK(rig.seq.outcome() == Outcome::Aborted);
    // … lift, then down to where the object was taken (as RELEASE puts it down: the grasp pose
    // raised by the put-down clearance), the pre-grasp, up.
    REQUIRE(rig.arm_targets.size() == 8);
    const Eigen::Vector3d down = rig.arm_targets[5].translation() - rig.plan->wrist_in_world.translation();
    CHECK(down.head<2>().norm() < 1e-4);
    CHECK(std::abs(down.z() - rigSettings().sequence.put_down_clearance) < 1e-3);
    // After the abort: contact watching off as it comes down, and the hand opens only after the
    // arm was sent to the put-down pose (the first arm target after the abort).
    bool watched = false, sent_down = false, opened_in_air = false;
    for (std::size_t k = aborted_at; k < rig.actions.size(); ++k) {
      const auto& a = rig.actions[k];
      if (a.loop && a.loop->watch_contacts) watched = true;
      if (a.loop && a.loop->mode == graspd::control::HandMode::MoveTo && !sent_down) opened_in_air = true;
      if (a.arm.kind == graspd::sequencer::ArmRequest::Kind::MoveTo) sent_down = true;
    }
    CHECK_FALSE(watched);
    CHECK_FALSE(opened_in_air);
  }
  requireNewGoalSucceeds(rig);
}

TEST_CASE("A release command while holding skips the task and releases", "[sequencer]") {
  SequencerRig rig;
  REQUIRE(rig.seq.submit(rig.goal(), rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Holding));
  rig.seq.release(rig.now);
  REQUIRE(rig.runUntil([&] { return rig.seq.state() == GraspState::Idle; }));
  CHECK(rig.seq.outcome() == Outcome::Succeeded);
  CHECK(std::find(rig.visited.begin(), rig.visited.end(), GraspState::Task) == rig.visited.end());
}

TEST_CASE("A failed re-solve while holding keeps the verified forces until the force time-out", "[sequencer]") {
  SequencerRig rig;
  auto goal = rig.goal();
  goal.skip_task = true;
  goal.hold_time = 10.0;  // s: HOLDING outlasts the force time-out of 2 s
  REQUIRE(rig.seq.submit(goal, rig.now).empty());
  REQUIRE(rig.runUntilState(GraspState::Holding));
  graspd::worker::ForceAnswer bad;
  bad.task_id = rig.force_tasks.back()->id;
  bad.reason = "infeasible: friction face 2 of contact 4";
  rig.pending_force = bad;
  const std::int64_t failed_at = rig.now;
  rig.step();
  REQUIRE(rig.seq.state() == GraspState::Holding);
  bool told = false;
  for (const auto& e : rig.actions.back().events) told = told || e.find("a re-solve failed, the last verified forces hold") != std::string::npos;
  CHECK(told);
  SECTION("a feasible re-solve in time clears it") {
    REQUIRE_FALSE(rig.runUntil([&] { return rig.seq.state() != GraspState::Holding; }, 1.5));
    graspd::worker::ForceAnswer good = bad;
    good.applied = true;
    good.reason.clear();
    rig.pending_force = good;
    rig.step();
    CHECK_FALSE(rig.runUntil([&] { return rig.seq.state() != GraspState::Holding; }, 3.0));
  }
  SECTION("none within the time-out fails the grasp and names the last reason") {
    REQUIRE(rig.runUntil([&] { return rig.seq.state() != GraspState::Holding; }, 3.0));
    CHECK(rig.seq.state() == GraspState::Abort);
    CHECK(rig.seq.outcome() == Outcome::ForceInfeasible);
    CHECK(rig.seq.cause() == "HOLDING: no feasible forces for the measured contacts for 2.0 s: infeasible: friction face 2 of contact 4");
    const double after = static_cast<double>(rig.now - failed_at) * 1e-9;
    CHECK(after > 2.0);
    CHECK(after < 2.0 + 0.011);  // two 5 ms steps
  }
}
