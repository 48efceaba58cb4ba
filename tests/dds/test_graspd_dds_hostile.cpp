// graspd through DDS against what the IDL allows and more (docs/dds.md, "Bounds"; docs/faults.md,
// "Reactions by state"): while a goal runs, a goal of 100 000 task angles, a 1 MB id and a burst
// of 10 000 goals are each answered on graspd/refusal or counted, the running goal's abort acts
// at once (the 50 ms target is bench_supervisor's) and its graspd/result says so, burst goals
// accepted after it are answered by theirs, graspd's memory stays bounded and the next goal
// succeeds; an aborted plan is never published, the next goal's is the only one under its
// id; SIGKILL while holding and a restart start in HELD (from the state file, or from the
// fingertips' contacts without it), refusing goals until `graspctl release` puts the object
// down; SIGTERM while holding puts it down, publishes the goal's result and exits 0; under
// systemd's watchdog graspd says READY and its state, pings at least every half interval while a
// goal plans, and says STOPPING at SIGTERM.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>

#include "dds_rig.hpp"
#include "support/notify_socket.hpp"

using namespace graspd::testing::dds_rig;
using graspd::testing::NotifySocket;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

graspd::GraspGoal heldGoal(const std::string& id) {
  graspd::GraspGoal g = seedGoal(id, true);
  g.options().hold_time(600.0);  // HOLDING until the test acts
  return g;
}

}  // namespace

TEST_CASE("Hostile goals while a goal runs are answered or counted, an abort behind them acts at once, memory stays bounded") {
  DdsRig rig(214);
  rig.ready();
  REQUIRE(rig.client->send(heldGoal("running")));
  rig.waitStatus([](const graspd::GraspStatus& s) { return s.goal_id() == "running" && s.state() == "REACHING"; },
              kGoalSeconds, "REACHING");
  // Planned by graspd (not carrying its plan): the memory a plan takes, which under ASan's
  // quarantine stays resident, is in the baseline the bound below is measured from.
  const std::size_t rss_before = rig.graspd->residentBytes();
  REQUIRE(rss_before > 0);
  graspd::GraspStatus s;
  REQUIRE(rig.client->nextStatus(s, 5.0));
  const std::uint32_t refusals_before = s.refusals();
  // 100 000 task angles: refused by field before anything is built.
  graspd::GraspGoal angles = seedGoal("angles", false);
  angles.task().form(graspd::TASK_ROTATION);
  graspd::Vector3 down, axis;
  down.z(-9.81);
  axis.x(1.0);
  angles.task().gravity(down);
  angles.task().rotation_axis(axis);
  angles.task().rotation_angles(std::vector<double>(100'000, 0.01));
  // A 1 MB id.
  graspd::GraspGoal long_id = seedGoal(std::string(1 << 20, 'x'), true);
  int sent = 0;
  sent += rig.client->send(angles) ? 1 : 0;
  sent += rig.client->send(long_id) ? 1 : 0;
  // Their refusals, each by its field, before the burst buries them in the reader's history.
  bool angles_refused = false, id_refused = false;
  const auto heard_by = Clock::now() + std::chrono::seconds(30);
  while (!(angles_refused && id_refused) && Clock::now() < heard_by) {
    graspd::GraspRefusal r;
    while (rig.client->takeRefusal(r)) {
      if (r.goal_id() == "angles") {
        angles_refused = true;
        CHECK(r.field() == "task.rotation_angles");
      }
      if (r.field() == "goal_id") {
        id_refused = true;
        CHECK(r.goal_id().size() < 256);  // the megabyte is not sent back: cut and escaped
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(angles_refused);
  CHECK(id_refused);
  // A burst of 10 000; a write the full history times out is the sender's to count.
  int unsent = 0;
  graspd::GraspGoal burst = seedGoal("burst", true);
  for (int k = 0; k < 10'000; ++k) {
    burst.goal_id("burst-" + std::to_string(k));
    if (rig.client->send(burst)) ++sent;
    else ++unsent;
  }
  // The running goal's abort, right behind the burst. It has acted at the first sign: a status
  // of "running" in ABORT or IDLE, a status of another goal (one of the burst, taken the moment
  // graspd is IDLE, so that the 100 Hz status may show neither), or the result of "running".
  const auto abort_sent = Clock::now();
  graspd::GraspCommand abort;
  abort.goal_id("running");
  abort.kind(graspd::COMMAND_ABORT);
  REQUIRE(rig.client->send(abort));
  double acted = -1.0;
  std::optional<graspd::GraspResult> running_result;
  std::vector<graspd::GraspResult> burst_results;
  auto take_results = [&] {
    graspd::GraspResult r;
    while (rig.client->takeResult(r)) {
      if (r.goal_id() == "running") running_result = r;
      else burst_results.push_back(r);
    }
  };
  while (!running_result && since(abort_sent) < 10.0) {
    take_results();
    graspd::GraspStatus st;
    const bool heard = rig.client->nextStatus(st, 0.002);
    const bool ended = running_result || (heard && (st.goal_id() != "running" || st.state() == "ABORT" || st.state() == "IDLE"));
    if (ended && acted < 0.0) acted = since(abort_sent);
  }
  INFO("graspd's log:\n" << rig.graspd->output());
  REQUIRE(running_result);
  // The 50 ms target is bench_supervisor's (Release: 5 ms); this sanitized build, its world and
  // 10 000 refusals on two cores are held to a bound that still tells "at once" from "behind the
  // burst" (the issue's freeze was minutes).
  CAPTURE(acted);
  CHECK(acted >= 0.0);
  CHECK(acted < 0.2);
  // Its result says so, with the record graspd wrote as it ended.
  CHECK(running_result->state() == "IDLE");
  CHECK(running_result->outcome() == "aborted");
  CHECK(running_result->cause() == "abort command");
  CHECK(running_result->flight_record().empty());
  CHECK(std::filesystem::exists(running_result->record()));
  // Every goal sent is refused (a goal runs, or its bounds), counted as lost by graspd, or — of
  // the burst still on its way when the abort left graspd IDLE — accepted, aborted here as its
  // status shows it, and answered by its result.
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  std::uint64_t answered = 0;
  std::set<std::string> accepted;
  while (Clock::now() < deadline) {
    graspd::GraspRefusal r;
    while (rig.client->takeRefusal(r)) {
    }
    take_results();
    if (!rig.client->nextStatus(s, 0.2)) continue;
    if (s.goal_id().rfind("burst-", 0) == 0 && s.state() != "IDLE" && accepted.insert(s.goal_id()).second) {
      graspd::GraspCommand stop;
      stop.kind(graspd::COMMAND_ABORT);
      REQUIRE(rig.client->send(stop));
    }
    answered = s.refusals() - refusals_before + s.goals_lost() + burst_results.size();
    if (answered >= static_cast<std::uint64_t>(sent)) break;
  }
  for (const graspd::GraspResult& r : burst_results) {
    INFO(r.goal_id() << ": " << r.outcome() << " (" << r.cause() << ")");
    CHECK(r.goal_id().rfind("burst-", 0) == 0);
    CHECK(r.outcome() == "aborted");
  }
  std::string accepted_ids;
  for (const auto& id : accepted) accepted_ids += id + " ";
  INFO("accepted after the abort: " << (accepted.empty() ? "none" : accepted_ids) << "; results " << burst_results.size());
  INFO("sent " << sent << ", unsent " << unsent << ", refused " << s.refusals() - refusals_before << ", lost "
               << s.goals_lost() << ", deferred " << s.goals_deferred());
  CHECK(answered >= static_cast<std::uint64_t>(sent));
  CHECK(answered <= static_cast<std::uint64_t>(sent));  // nothing answered twice
  // The status carries no client-chosen megabyte: its ids are the bounded ones.
  CHECK(s.refused_id().size() <= 256);
  const std::size_t rss_after = rig.graspd->residentBytes();
  CAPTURE(rss_before, rss_after);
  CHECK(rss_after < rss_before + (150u << 20));
  // graspd serves on: the next valid goal succeeds.
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "IDLE"; }, 300.0, "IDLE");
  auto goal = rig.graspctl({"goal", kSeedTask, "--plan", kSeedPlan, "--id", "after", "--skip-task"}, "after.log");
  const auto end = goal->wait(kGoalSeconds);
  INFO("graspctl goal: " << goal->output());
  REQUIRE(end);
  CHECK(*end == 0);
}

TEST_CASE("A goal aborted while planning publishes no plan, and the next goal's is the only one under its id") {
  DdsRig rig(215);
  rig.ready();
  REQUIRE(rig.client->send(seedGoal("first", true)));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.goal_id() == "first" && st.state() == "PLANNING"; }, 60.0,
              "PLANNING");
  graspd::GraspCommand abort;
  abort.kind(graspd::COMMAND_ABORT);
  REQUIRE(rig.client->send(abort));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "IDLE" && st.outcome() == "aborted"; }, 30.0,
              "IDLE after the abort");
  REQUIRE(rig.client->send(seedGoal("second", true)));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.goal_id() == "second" && st.state() == "REACHING"; },
              kGoalSeconds, "REACHING");
  int second = 0;
  graspd::GraspPlan plan;
  const auto until = Clock::now() + std::chrono::seconds(3);
  while (Clock::now() < until) {
    while (rig.client->takePlan(plan)) {
      CHECK(plan.goal_id() == "second");
      second += plan.goal_id() == "second" ? 1 : 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(second == 1);
  INFO("graspd's log:\n" << rig.graspd->output());
  CHECK_THAT(rig.graspd->output(), Contains("plan of goal first dropped") || !Contains("goal first: PLANNING → REACHING"));
  abort.goal_id("second");
  REQUIRE(rig.client->send(abort));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "IDLE"; }, 300.0, "IDLE");
}

TEST_CASE("SIGKILL while holding, a restart: HELD refuses goals until graspctl release puts the object down, and SIGTERM holding puts it down and exits 0") {
  DdsRig rig(216);
  rig.ready();
  const Eigen::Vector3d rest = rig.world.snapshot().object_pose.translation();
  REQUIRE(rig.client->send(withStoredPlan(heldGoal("kept"))));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.goal_id() == "kept" && st.state() == "HOLDING"; },
              kGoalSeconds, "HOLDING");
  rig.waitStatus([&](const graspd::GraspStatus&) { return rig.world.snapshot().object_pose.translation().z() > rest.z() + 0.02; },
                 300.0, "lifted");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  rig.graspd->signal(SIGKILL);
  REQUIRE(rig.graspd->wait(10.0) == std::optional<int>(128 + SIGKILL));
  // The hand keeps its last commands: the object stays up while graspd is gone.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  CHECK(rig.world.snapshot().object_pose.translation().z() > rest.z() + 0.01);
  rig.startGraspd();
  const graspd::GraspStatus held = rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "HELD"; }, 120.0, "HELD");
  CHECK(held.goal_id() == "kept");
  // Without the state file (a new disk, a wiped StateDirectory) the fingertips still feel the
  // object: HELD again, and a release is refused, as graspd no longer knows where it was taken.
  const std::string state_file = rig.scratch.file("state/grasp-state.json");
  const std::string saved = rig.scratch.file("grasp-state.saved");
  std::filesystem::copy_file(state_file, saved);
  rig.graspd->signal(SIGKILL);
  REQUIRE(rig.graspd->wait(10.0) == std::optional<int>(128 + SIGKILL));
  std::filesystem::remove(state_file);
  rig.startGraspd();
  // The killed graspd's last status may still be read first: wait for the new one's cause.
  const graspd::GraspStatus felt = rig.waitStatus([](const graspd::GraspStatus& st) {
    return st.state() == "HELD" && st.cause().find("touch something at start-up") != std::string::npos;
  }, 120.0, "HELD by touch");
  CHECK_THAT(felt.cause(), Contains("the fingertips of"));
  auto blind = rig.graspctl({"release"}, "release-blind.log");
  REQUIRE(blind->wait(120.0) == std::optional<int>(3));
  CHECK_THAT(blind->output(), Contains("does not know where this object was taken"));
  CHECK(rig.world.snapshot().object_pose.translation().z() > rest.z() + 0.01);  // still up
  // The state file back: HELD with the poses, and the release below puts it down.
  rig.graspd->signal(SIGKILL);
  REQUIRE(rig.graspd->wait(10.0) == std::optional<int>(128 + SIGKILL));
  std::filesystem::copy_file(saved, state_file, std::filesystem::copy_options::overwrite_existing);
  rig.startGraspd();
  rig.reconnectClient();  // the client that wrote "kept" has outlived three graspd processes
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "HELD" && st.goal_id() == "kept"; }, 120.0, "HELD again");
  auto refused = rig.graspctl({"goal", kSeedTask, "--id", "refused", "--skip-task"}, "refused.log");
  REQUIRE(refused->wait(120.0) == std::optional<int>(3));
  CHECK_THAT(refused->output(), Contains("an object may be in the hand"));
  auto release = rig.graspctl({"release"}, "release.log");
  REQUIRE(release->wait(120.0) == std::optional<int>(0));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.state() == "IDLE"; }, 300.0, "IDLE after the release");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const Eigen::Vector3d down = rig.world.snapshot().object_pose.translation();
  CAPTURE(down.transpose(), rest.transpose());
  CHECK(std::abs(down.z() - rest.z()) < 0.003);
  CHECK((down - rest).head<2>().norm() < 0.03);  // the cylinder lies on its side: it may roll a little
  // A release from HELD knows where the wrist set the object down, not where the object lies:
  // a goal asking for the last put-down's pose is refused by that field.
  auto from_put_down = rig.graspctl({"goal", kSeedTask, "--id", "from-put-down", "--skip-task", "--object-pose", "last-put-down"},
                                    "from-put-down.log");
  REQUIRE(from_put_down->wait(120.0) == std::optional<int>(3));
  CHECK_THAT(from_put_down->output(), Contains("options.pose_source") && Contains("no put-down"));
  // Again to HOLDING, then SIGTERM: put down, exit 0 within the stop bound.
  REQUIRE(rig.client->send(withStoredPlan(heldGoal("stopped"))));
  rig.waitStatus([](const graspd::GraspStatus& st) { return st.goal_id() == "stopped" && st.state() == "HOLDING"; },
              kGoalSeconds, "HOLDING again");
  rig.waitStatus([&](const graspd::GraspStatus&) { return rig.world.snapshot().object_pose.translation().z() > rest.z() + 0.02; },
                 300.0, "lifted again");
  const auto stop = Clock::now();
  rig.graspd->signal(SIGTERM);
  const auto code = rig.graspd->wait(25.0);  // timeouts_s.shutdown 20 s, below TimeoutStopSec 30 s
  INFO("graspd's log:\n" << rig.graspd->output());
  REQUIRE(code == std::optional<int>(0));
  CHECK(since(stop) < 25.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // Its result went out before graspd exited: aborted by the stop, with its record.
  graspd::GraspResult result;
  std::optional<graspd::GraspResult> stopped;
  while (rig.client->takeResult(result))
    if (result.goal_id() == "stopped") stopped = result;
  REQUIRE(stopped);
  CHECK(stopped->state() == "IDLE");
  CHECK(stopped->outcome() == "aborted");
  CHECK_THAT(stopped->cause(), Contains("graspd is stopping (SIGTERM)"));
  CHECK(std::filesystem::exists(stopped->record()));
  const Eigen::Vector3d after = rig.world.snapshot().object_pose.translation();
  CHECK(std::abs(after.z() - rest.z()) < 0.003);
  CHECK((after - rest).head<2>().norm() < 0.03);
}

TEST_CASE("Under systemd's watchdog graspd says READY with its state, pings at least every half interval while it serves a goal, and says STOPPING at SIGTERM") {
  ScratchDirectory dir("notify");
  const NotifySocket systemd(dir.file("notify.sock"));
  // WatchdogSec=2: graspd pings every quarter interval (0.5 s) while its loop and supervisor are fresh.
  setenv("NOTIFY_SOCKET", systemd.path().c_str(), 1);
  setenv("WATCHDOG_USEC", "2000000", 1);
  DdsRig rig(217);
  unsetenv("NOTIFY_SOCKET");  // only graspd is under "systemd"; graspctl and the test are not
  unsetenv("WATCHDOG_USEC");
  rig.ready();
  REQUIRE(rig.client->send(heldGoal("watched")));
  const auto lines = systemd.receive(6.0);
  INFO("graspd's log:\n" << rig.graspd->output());
  CHECK(NotifySocket::count(lines, "READY=1") == 1);
  CHECK(std::any_of(lines.begin(), lines.end(), [](const auto& l) { return l.second.rfind("STATUS=IDLE", 0) == 0; }));
  CHECK(std::any_of(lines.begin(), lines.end(), [](const auto& l) { return l.second == "STATUS=PLANNING watched"; }));
  const auto pings = NotifySocket::times(lines, "WATCHDOG=1");
  REQUIRE(pings.size() >= 8);  // 6 s at one ping per 0.5 s, the first after READY
  double widest = 0.0;
  for (std::size_t k = 1; k < pings.size(); ++k)
    widest = std::max(widest, std::chrono::duration<double>(pings[k] - pings[k - 1]).count());
  CHECK(widest < 1.0);  // systemd kills at 2 s; a planning goal never holds the pings up
  rig.graspd->signal(SIGTERM);
  const auto stopping = systemd.receive(3.0);
  CHECK(NotifySocket::count(stopping, "STOPPING=1") == 1);
  CHECK(rig.graspd->wait(25.0) == std::optional<int>(0));
}
