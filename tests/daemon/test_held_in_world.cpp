// A held object in the simulated world (docs/faults.md, "Reactions by state"): graspd with the
// real drivers against an in-process MockWorld. An overloaded finger in HOLDING and in TASK
// ends with the object on the table where it was taken, never dropped; a fault while HOLDING,
// a reset and a goal: the goal is refused naming the held object until a release puts it down;
// a stop (SIGTERM's path) while holding puts it down first; the status shows a fault within
// 20 ms of the loop's latch; a stuck control loop stops the moving arm and
// the watchdog's pings; SIGHUP's reload in every state of a goal is refused outside IDLE, and the
// next goal's forces are its own. The world's own state (object pose and velocity, the wrist) is
// the judge.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "graspd_rig.hpp"
#include "seed_goal.hpp"
#include "service/grasp_state_file.hpp"
#include "support/notify_socket.hpp"

#include <sys/syscall.h>
#include <unistd.h>

using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using graspd::service::CommandKind;
using graspd::service::ServiceEvent;
using Kind = graspd::service::ServiceEvent::Kind;

namespace {

// The seed's task with its stored plan (seed_goal.hpp): what these tests judge is what becomes of
// the object, not the planner.
graspd::service::GoalRequest seedTask(bool skip_task) {
  auto goal = graspd::testing::seedGoal(skip_task ? "held" : "task", graspd::testing::SeedPlan::Stored);
  goal.skip_task = skip_task;
  if (skip_task) goal.hold_time = 600.0;  // HOLDING until the test acts
  return goal;
}

// The object while graspd works: the fastest it fell, and what graspd was doing then.
struct ObjectWatch {
  double fastest_fall = 0.0;  // m/s, downward
  std::string during;         // when, graspd's state, the object's height and the hand's commands then
  std::chrono::steady_clock::time_point since = std::chrono::steady_clock::now();
  void look(const graspd::mocks::WorldSnapshot& w, const graspd::service::ServiceStatus& s) {
    if (-w.object_velocity.z() <= fastest_fall) return;
    fastest_fall = -w.object_velocity.z();
    std::ostringstream text;
    text << std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count() << " s after the watch began, "
         << graspd::sequencer::toString(s.state) << " at z = " << w.object_pose.translation().z() << " m, wrist z = "
         << w.wrist.translation().z() << " m, hand mode " << graspd::control::toString(s.loop.mode)
         << " (setpoint " << s.loop.force_generation << ")";
    during = text.str();
  }
};

// Steps the test until pred, watching the object meanwhile; false on time-out.
template <class Pred>
bool watchUntil(graspd::testing::GraspdRig& rig, ObjectWatch& watch, Pred pred, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    watch.look(rig.world.snapshot(), rig.daemon->status());
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

// Holding (or in the task), the object lifted; returns where it rested before.
Eigen::Isometry3d holdLifted(graspd::testing::GraspdRig& rig, bool skip_task) {
  const Eigen::Isometry3d rest = rig.world.snapshot().object_pose;
  const std::size_t from = rig.events.size();
  REQUIRE(rig.daemon->submitGoal(seedTask(skip_task)));
  REQUIRE(rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::GoalAccepted; }, 10.0, from) >= 0);
  const GraspState wanted = skip_task ? GraspState::Holding : GraspState::Task;
  const auto ended = [&] {
    return rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Finished || e.kind == Kind::Fault; }, 0.0, from) >= 0;
  };
  const bool there = rig.waitStatus([&](const auto& s) { return (s.state == wanted && (skip_task || s.task_state >= 1)) || ended(); }, 900.0);
  INFO("graspd said:\n" << rig.transitionsSince(0));
  REQUIRE(there);
  REQUIRE(rig.daemon->status().state == wanted);
  REQUIRE(rig.waitStatus([&](const auto&) { return rig.world.snapshot().object_pose.translation().z() > rest.translation().z() + 0.02; }, 300.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return rest;
}

// On the table where it was taken: at its resting height, within max_shift of where it rested (the
// seed's cylinder lies on its side and may roll a little once let go; the drop this guards
// against left it 78 cm away), at rest, lying as it lay (its axis tipped by less than 10°; a
// turn about the vertical while it is set down is no drop).
void checkOnTable(graspd::testing::GraspdRig& rig, const Eigen::Isometry3d& rest, double max_shift = 0.03) {
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto w = rig.world.snapshot();
  const Eigen::Vector3d at = w.object_pose.translation();
  CAPTURE(at.transpose(), rest.translation().transpose());
  CHECK(std::abs(at.z() - rest.translation().z()) < 0.003);
  CHECK((at - rest.translation()).head<2>().norm() < max_shift);
  CHECK(w.object_velocity.norm() < 0.01);
  const double tipped = std::asin(std::abs((w.object_pose.linear() * Eigen::Vector3d::UnitZ()).z()));
  const double tipped_at_rest = std::asin(std::abs((rest.linear() * Eigen::Vector3d::UnitZ()).z()));
  CHECK(std::abs(tipped - tipped_at_rest) < 10.0 * M_PI / 180.0);
}

// A free fall from the 3 cm lift reaches √(2 g h) = 0.77 m/s; the arm lowers at 0.05 m/s.
constexpr double kDropSpeed = 0.25;

// How far from where it rested an overloaded grasp may set the object down: the opened finger
// lets the object shift in the hand before any reaction (up to 6 cm seen), and the put-down
// returns the wrist, not the object, to where it was taken. A drop left it 78 cm away.
constexpr double kOverloadShift = 0.10;

// An overloaded finger with the object lifted (HOLDING, or the task's first turned state), for
// 4 s. −0.6 N·m on the index finger's distal link is more than its 0.5 N·m torque limit: the link
// opens past its torque window (0.9 × 0.5 N·m / 1.5 N·m/rad = 0.3 rad) and the re-solves at the
// measured contacts fail. Which reaction follows depends on how the link and the object move:
//   torque_limit      the law left its window for 20 cycles: ABORT's put-down;
//   force_infeasible  no verified re-solve for timeouts_s.force: ABORT's put-down;
//   neither           verified re-solves at the new posture came between the failed ones (about
//                     1 sanitized run in 5 of this test's earlier form, 1 in 9 of this one): the
//                     grasp holds, and an abort puts it down.
// What is judged in every case is the object: never dropped, set down on the table.
void overloadNeverDrops(bool skip_task) {
  graspd::testing::GraspdRig rig;
  const Eigen::Isometry3d rest = holdLifted(rig, skip_task);
  const std::size_t from = rig.events.size();
  ObjectWatch watch;
  REQUIRE(rig.world.inject("load 5 -0.6") == "ok");
  const auto reacted = [&] {
    const auto st = rig.daemon->status().state;
    return st == GraspState::Abort || st == GraspState::Fault || st == GraspState::Idle;
  };
  const bool relieved = watchUntil(rig, watch, reacted, 4.0);
  REQUIRE(rig.world.inject("load 5 0") == "ok");
  INFO("graspd said:\n" << rig.transitionsSince(from));
  const auto s = rig.daemon->status();
  REQUIRE(s.state != GraspState::Fault);  // the object is in the hand: never left in FAULT, lifted
  bool torque = false;
  Outcome expected = Outcome::Aborted;
  if (relieved) {
    torque = s.outcome == Outcome::Fault;
    if (torque) CHECK(s.cause.rfind("torque_limit", 0) == 0);
    else CHECK(s.outcome == Outcome::ForceInfeasible);
    expected = s.outcome;
  } else {
    REQUIRE(s.state == (skip_task ? GraspState::Holding : GraspState::Task));
    CHECK_THAT(rig.transitionsSince(from), Catch::Contains("a re-solve failed"));  // the overload was seen
    CHECK(watch.fastest_fall < kDropSpeed);  // held through the overload
    REQUIRE(rig.daemon->command(CommandKind::Abort));
  }
  REQUIRE(watchUntil(rig, watch, [&] { return rig.daemon->status().state == GraspState::Idle; }, 300.0));
  CHECK(rig.daemon->status().outcome == expected);
  INFO("the fastest fall came in " << watch.during << "; graspd said after the overload:\n" << rig.transitionsSince(from));
  CHECK(watch.fastest_fall < kDropSpeed);
  checkOnTable(rig, rest, kOverloadShift);
  if (torque) CHECK(rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Fault; }, 5.0, from) >= 0);  // its flight record
}

}  // namespace

TEST_CASE("An overloaded finger while holding never drops the object: held on verified forces, or torque_limit or force_infeasible puts it down", "[integration]") {
  overloadNeverDrops(true);
}

// In a turned state (the task's first, 30° about the lying cylinder's axis) the relief's answer,
// solved at the contacts the overload displaced, is not verified there: the object is set down as
// it is turned, on the grasp's last verified forces. Until 2026-12-22 the motors held where they
// were instead, the index's motor where the torque clamp had dragged it open, and the object
// slipped in the air in 4 of 14 sanitized runs made two at a time (0.29–0.65 m/s, 0.4–0.9 s into
// ABORT). With the last verified forces: 18 of 18 (8 of them two at a time), the fastest fall
// 0.08–0.13 m/s, the lowering itself and the table taking the weight.
TEST_CASE("torque_limit in the task puts the object down where it was taken, never dropped", "[integration]") {
  overloadNeverDrops(false);
}

namespace {

// The thread of this process named `name` (/proc/self/task/*/comm), or -1.
pid_t threadNamed(const std::string& name) {
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string line;
    if (std::getline(comm, line) && line == name) return static_cast<pid_t>(std::stol(task.path().filename().string()));
  }
  return -1;
}

// SIGUSR2's handler: the thread it is delivered to sleeps for 1 s (nanosleep is async-signal-safe).
void stallOneSecond(int) {
  timespec t{1, 0};
  while (nanosleep(&t, &t) != 0) {}
}

}  // namespace

// A control loop that stops publishing (here: its thread alone put to sleep for 1 s by a signal
// sent to it, as a driver stuck in a call would hold it) is seen by the supervisor within 200 ms
// and a tick: the arm, moving to the grasp, is stopped at once and the grasp goes to FAULT
// naming the silence; once the loop runs again nothing moves the arm until a reset. Under
// systemd's watchdog (WatchdogSec=0.4 here: a ping every quarter, 0.1 s) the pings stop while
// the loop is silent, so that systemd would restart graspd, and resume once it runs again.
TEST_CASE("A stuck control loop stops the moving arm at once, faults the grasp naming how long it was silent, and stops the watchdog's pings", "[integration]") {
  using Clock = std::chrono::steady_clock;
  graspd::testing::ScratchDirectory dir("notify");
  const graspd::testing::NotifyListener systemd(dir.file("notify.sock"));
  const graspd::testing::SystemdEnvironment env(systemd.path(), "400000");
  graspd::testing::GraspdRig rig(nullptr, true);
  REQUIRE(rig.daemon->submitGoal(seedTask(true)));
  REQUIRE(rig.waitStatus([](const auto& st) { return st.state == GraspState::Reaching; }, 900.0));
  // Moving: the wrist covers ground between two looks.
  const auto moved = [&](double seconds) {
    const Eigen::Vector3d a = rig.world.snapshot().wrist.translation();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    return (rig.world.snapshot().wrist.translation() - a).norm();
  };
  REQUIRE(moved(0.1) > 0.002);
  const pid_t loop = threadNamed("graspd_loop");
  REQUIRE(loop > 0);
  struct sigaction action{};
  action.sa_handler = stallOneSecond;
  REQUIRE(sigaction(SIGUSR2, &action, nullptr) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // pings before the stall
  const auto t0 = Clock::now();
  REQUIRE(syscall(SYS_tgkill, getpid(), loop, SIGUSR2) == 0);
  REQUIRE(rig.waitStatus([](const auto& st) { return st.state == GraspState::Fault; }, 0.9));
  const double seen = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto st = rig.daemon->status();
  CHECK_THAT(st.cause, Catch::StartsWith("loop_stuck: the control loop published nothing for"));
  // 200 ms of silence and one 5 ms tick; sanitized, beside the world, up to 0.2 s more.
  CHECK(seen < 0.45);
  // Still within the stall: the arm has stopped (the stop reaches the world over its link).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  CHECK(moved(0.3) < 1e-4);
  // The loop runs again after its second; the grasp stays in FAULT and the arm stays put.
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  CHECK(moved(0.5) < 1e-4);
  CHECK(rig.daemon->status().state == GraspState::Fault);
  // The watchdog: pinged before the stall; silent from the snapshot the loop published last
  // (one ping may still carry it, within a tick of t0) until the loop wakes 1 s after t0;
  // pinged again after, in FAULT, where both heartbeats are fresh.
  const auto pings = graspd::testing::NotifySocket::times(systemd.lines(), "WATCHDOG=1");
  const auto count = [&](double from, double to) {
    return std::count_if(pings.begin(), pings.end(), [&](Clock::time_point p) {
      const double at = std::chrono::duration<double>(p - t0).count();
      return at >= from && at < to;
    });
  };
  CHECK(count(-0.5, 0.0) >= 2);   // 0.5 s at one ping per 0.1 s
  CHECK(count(0.05, 0.95) == 0);  // the loop silent
  CHECK(count(1.0, 1.6) >= 2);    // the loop back
  signal(SIGUSR2, SIG_DFL);
  REQUIRE(rig.daemon->command(CommandKind::Reset));
  CHECK(rig.waitStatus([](const auto& s2) { return s2.state == GraspState::Idle; }, 10.0));
}

TEST_CASE("A fault while holding, a reset and a goal: refused naming the held object until a release puts it down", "[integration]") {
  graspd::testing::GraspdRig rig;
  const Eigen::Isometry3d rest = holdLifted(rig, true);
  ObjectWatch watch;
  // The status reports the fault within 20 ms of the loop's latch.
  REQUIRE(rig.world.inject("silence tactile on") == "ok");
  graspd::control::LoopSnapshot loop{};
  std::chrono::steady_clock::time_point latched{}, reported{};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline && reported == std::chrono::steady_clock::time_point{}) {
    if (latched == std::chrono::steady_clock::time_point{} && rig.daemon->readLoopSnapshot(loop) &&
        loop.fault != graspd::control::LoopFault::None)
      latched = std::chrono::steady_clock::now();
    if (latched != std::chrono::steady_clock::time_point{} && rig.daemon->status().state == GraspState::Fault)
      reported = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  REQUIRE(reported != std::chrono::steady_clock::time_point{});
  CHECK(std::chrono::duration<double>(reported - latched).count() < 0.020);
  REQUIRE(rig.world.inject("silence tactile off") == "ok");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(rig.daemon->command(CommandKind::Reset));
  REQUIRE(rig.waitStatus([](const auto& st) { return st.state == GraspState::Held; }, 10.0));
  // Still in the hand, up; a goal is refused and says why.
  CHECK(rig.world.snapshot().object_pose.translation().z() > rest.translation().z() + 0.01);
  const std::size_t from = rig.events.size();
  REQUIRE(rig.daemon->submitGoal(seedTask(true)));
  const int refused = rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::GoalRejected; }, 10.0, from);
  REQUIRE(refused >= 0);
  CHECK_THAT(rig.events.snapshot()[static_cast<std::size_t>(refused)].event.text,
             Catch::Contains("an object may be in the hand") && Catch::Contains("graspctl release"));
  // The state file says so too, for a restart.
  const auto saved = graspd::service::readGraspState(rig.state.path(), rig.config.hand.model.jointCount());
  REQUIRE(saved);
  REQUIRE(saved->held);
  CHECK(saved->held->poses_known);
  REQUIRE(rig.daemon->command(CommandKind::Release));
  REQUIRE(watchUntil(rig, watch, [&] { return rig.daemon->status().state == GraspState::Idle; }, 300.0));
  CHECK(watch.fastest_fall < kDropSpeed);
  checkOnTable(rig, rest);
  const auto after = graspd::service::readGraspState(rig.state.path(), rig.config.hand.model.jointCount());
  REQUIRE(after);
  CHECK_FALSE(after->held);
  // Only now does a goal run.
  const std::size_t next = rig.events.size();
  REQUIRE(rig.daemon->submitGoal(seedTask(true)));
  CHECK(rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::GoalAccepted; }, 10.0, next) >= 0);
  REQUIRE(rig.daemon->command(CommandKind::Abort));
  CHECK(rig.waitStatus([](const auto& st) { return st.state == GraspState::Idle; }, 300.0));
}

TEST_CASE("A stop while holding or in the task puts the object down first, leaves a grasp record and a state file that says the hand is empty", "[integration]") {
  graspd::testing::GraspdRig rig;
  bool skip_task = true;
  SECTION("holding") { skip_task = true; }
  SECTION("task") { skip_task = false; }
  const Eigen::Isometry3d rest = holdLifted(rig, skip_task);
  const auto t0 = std::chrono::steady_clock::now();
  rig.daemon->requestStop();
  rig.supervisor.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(took < rig.config.timeouts.shutdown + 2.0);
  CHECK(rig.daemon->status().outcome == Outcome::Aborted);
  CHECK_THAT(rig.daemon->status().cause, Catch::Contains("SIGTERM"));
  const auto records = rig.filesStartingWith("grasp-");
  REQUIRE(records.size() == 1);
  std::ifstream in(records.front());
  const auto doc = graspd::config::Json::parse(in);
  CHECK(doc["outcome"] == "aborted");
  const auto saved = graspd::service::readGraspState(rig.state.path(), rig.config.hand.model.jointCount());
  REQUIRE(saved);
  CHECK_FALSE(saved->held);
  checkOnTable(rig, rest);
  // Every driver closed its link; nothing is commanded after the stop.
  const auto after = rig.world.snapshot();
  CHECK_FALSE(after.hand_connected);
  CHECK_FALSE(after.arm_connected);
  CHECK_FALSE(after.tactile_connected);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto later = rig.world.snapshot();
  CHECK(later.hand_commands == after.hand_commands);
  CHECK(later.arm_commands == after.arm_commands);
  rig.world.stop();
}

// Collects the force solutions graspd publishes, by goal, and the first goal's plan.
class ForceLog : public graspd::service::GraspListener {
 public:
  void onEvent(const ServiceEvent& e) override { (void)e; }
  void onPlan(const std::string& goal_id, const graspd::worker::PlanAnswer& answer) override {
    std::lock_guard lock(mutex_);
    if (!plan_ && answer.plan.result.feasible) plan_ = std::make_shared<const graspd::config::PlannedGrasp>(answer.plan);
    (void)goal_id;
  }
  std::shared_ptr<const graspd::config::PlannedGrasp> plan() const {
    std::lock_guard lock(mutex_);
    return plan_;
  }
  void onForces(const std::string& goal_id, int task_state, const graspd::worker::ForceAnswer& forces) override {
    (void)task_state;
    std::lock_guard lock(mutex_);
    tasks_.emplace_back(goal_id, forces.task_id);
  }
  std::vector<std::pair<std::string, std::uint64_t>> tasks() const {
    std::lock_guard lock(mutex_);
    return tasks_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::string, std::uint64_t>> tasks_;
  std::shared_ptr<const graspd::config::PlannedGrasp> plan_;
};

TEST_CASE("SIGHUP's reload in every state of a goal is refused outside IDLE, and the next goal's forces are its own", "[integration]") {
  // Planned by graspd, so that a reload meets PLANNING too (under ThreadSanitizer the plan comes
  // with the goal: seed_goal.hpp).
  auto goal = graspd::testing::seedGoal("first", graspd::testing::SeedPlan::Planned);
  goal.skip_task = true;
  goal.hold_time = 0.5;
#if GRASPD_THREAD_SANITIZED
  const std::vector<const char*> states{"REACHING", "HOLDING", "RELEASE"};
#else
  const std::vector<const char*> states{"PLANNING", "REACHING", "HOLDING", "RELEASE"};
#endif
  ForceLog forces;
  graspd::testing::GraspdRig rig([&](graspd::service::GraspService&, const graspd::config::DaemonConfig&) { return &forces; });
  REQUIRE(rig.daemon->submitGoal(goal));
  // A reload every 50 ms through the whole goal, as a SIGHUP storm would ask.
  std::atomic<bool> done{false};
  int asked = 0;
  std::thread hup([&] {
    while (!done.load()) {
      if (rig.daemon->requestReload().empty()) ++asked;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  const int finished = rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Finished && e.goal_id == "first"; }, 900.0);
  done.store(true);
  hup.join();
  INFO("graspd said:\n" << rig.transitionsSince(0));
  REQUIRE(finished >= 0);
  CHECK(rig.events.snapshot()[static_cast<std::size_t>(finished)].event.outcome == Outcome::Succeeded);
  std::set<std::string> refused_in;
  for (const auto& e : rig.events.snapshot()) {
    if (e.event.kind != Kind::Reload) continue;
    if (e.event.text.empty()) {
      CHECK(e.event.state == GraspState::Idle);  // applied: only in IDLE
    } else {
      // Refused outside IDLE, or in the step between a goal's acceptance and its start.
      CHECK((e.event.state != GraspState::Idle || e.event.text.find("a goal is starting") != std::string::npos));
      CHECK_THAT(e.event.text, Catch::Contains("IDLE only"));
      refused_in.insert(std::string(graspd::sequencer::toString(e.event.state)));
    }
  }
  CHECK(asked > 20);
  // Refused in the states the goal went through (at 50 ms apart, at least these).
  for (const char* state : states) CHECK(refused_in.count(state) == 1);
  // One in IDLE now, then a second goal: its forces are solved for force tasks of its own only.
  REQUIRE(rig.daemon->requestReload().empty());
  REQUIRE(rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Reload && e.text.empty(); }, 5.0) >= 0);
  std::uint64_t first_max = 0;
  for (const auto& [id, task] : forces.tasks()) first_max = std::max(first_max, id == "first" ? task : 0);
  REQUIRE(first_max > 0);
  goal.id = "second";
  if (!goal.plan) goal.plan = forces.plan();  // the first goal's: the object is placed where it was planned for
  REQUIRE(goal.plan);
  // The first goal put the cylinder down where it lay, give or take a roll: set it up again
  // where the goal says it is (the arm has backed out above it).
  REQUIRE(rig.world.inject("place") == "ok");
  const std::size_t from = rig.events.size();
  REQUIRE(rig.daemon->submitGoal(goal));
  const int second_finished =
      rig.events.waitFor([](const ServiceEvent& e) { return e.kind == Kind::Finished && e.goal_id == "second"; }, 900.0, from);
  INFO("the second goal:\n" << rig.transitionsSince(from));
  REQUIRE(second_finished >= 0);
  // The event, not status(): the status is written at the end of the step that published it.
  CHECK(rig.events.snapshot()[static_cast<std::size_t>(second_finished)].event.outcome == Outcome::Succeeded);
  int second = 0;
  for (const auto& [id, task] : forces.tasks())
    if (id == "second") {
      ++second;
      CHECK(task > first_max);
    }
  CHECK(second > 0);
}
