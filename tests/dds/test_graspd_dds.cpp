// graspd end to end through DDS: the graspd binary against an in-process MockWorld on private
// endpoints, driven by the graspctl binary and by a DaemonClient in the test, each test case on
// its own domain id (210–229) and nothing outside loopback. The seed's goal is held through its
// task and released with every applied force inside the friction cone of its measured contact; an
// abort while closing ends in the open, idle hand, its graspd/result read by graspctl goal and
// graspctl watch alike; malformed and out-of-bounds goals, and goals from hostile, stale or
// foreign graspd/object_pose samples, are refused by name while a valid goal after them, from the
// pose `graspctl object-pose` says for a cylinder 10 mm off its file's pose, succeeds at its first
// closing, and a late client gets its plan; killing graspd
// mid-grasp leaves a record directory a restarted graspd serves from.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "dds_rig.hpp"

using namespace graspd::testing::dds_rig;

TEST_CASE("The seed's goal through DDS is held through its task and released, every force inside its cone") {
  DdsRig rig(210);
  rig.ready();
  auto goal = rig.graspctl({"goal", kSeedTask, "--id", "seed", "--json", "--center-of-mass-uncertainty", "0.02",
                            "--output", rig.scratch.file("out")},
                           "goal.log");
  const auto status = goal->wait(kGoalSeconds);
  INFO("graspctl:\n" << goal->output().substr(0, 4000) << "\ngraspd:\n" << rig.graspd->output());
  REQUIRE(status);
  CHECK(*status == 0);
  const auto lines = jsonLines(goal->output());
  REQUIRE(!lines.empty());
  CHECK(lines.back()["type"] == "result");
  CHECK(lines.back()["outcome"] == "succeeded");
  // The states in order, each task state among them.
  std::vector<std::string> states;
  int applied = 0;
  for (const auto& l : lines) {
    if (l["type"] == "status") {
      std::string s = l["state"];
      if (s == "TASK") s += " " + std::to_string(l["task_state"].get<int>());
      if (states.empty() || states.back() != s) states.push_back(s);
    }
    if (l["type"] != "forces" || !l["feasible"].get<bool>()) continue;
    ++applied;
    // In the cone of the goal's μ = 0.3, from the vectors alone: f_n > 0 and ‖f − f_n n‖ ≤ μ f_n.
    for (const auto& c : l["contacts"]) {
      const Eigen::Vector3d f(c["force"][0], c["force"][1], c["force"][2]);
      const Eigen::Vector3d n(c["normal"][0], c["normal"][1], c["normal"][2]);
      const double fn = f.dot(n);
      CHECK(fn > 0.0);
      CHECK((f - fn * n).norm() <= 0.3 * fn + 1e-9);
    }
  }
  CHECK(applied > 0);
  // The seed's four states are the hold at 0° and the three turned ones (30°, 60°, 90°).
  const std::vector<std::string> expected = {"PLANNING", "REACHING", "CLOSING", "CONTACT", "FORCE", "HOLDING",
                                             "TASK 1", "TASK 2", "TASK 3", "RELEASE", "IDLE"};
  CHECK(states == expected);
  // One output folder: the plan, its figure, every message, the run's plot, the grasp record.
  const std::filesystem::path out = rig.scratch.file("out");
  for (const char* f : {"plan.json", "plan.txt", "plan.svg", "run.jsonl", "run.svg"})
    CHECK(std::filesystem::file_size(out / f) > 100);
  const std::string record = lines.back()["record"];
  REQUIRE_FALSE(record.empty());
  CHECK(std::filesystem::exists(out / std::filesystem::path(record).filename()));
  std::ifstream svg(out / "run.svg");
  const std::string drawing((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  CHECK_THAT(drawing, Contains("TASK 3") && Contains("normal force (N)") && Contains("wake latency"));
}

TEST_CASE("An abort while the fingers close ends in the open hand, idle, the goal aborted") {
  DdsRig rig(211);
  rig.ready();
  auto watch = rig.graspctl({"watch", "--json", "--interval", "1"}, "watch.log");
  REQUIRE(rig.client->waitForGraspd(graspd::dds::Topic::Status, 60.0));
  // A long hold: graspctl abort's own start takes seconds under the sanitizers, and an abort that
  // came after the hold (in RELEASE) would be moot. Within it, the abort meets the closing or the
  // grasp it made; either way the goal ends aborted, the hand at its pre-shape.
  auto goal = rig.graspctl({"goal", kSeedTask, "--plan", kSeedPlan, "--id", "aborted", "--json", "--skip-task", "--hold-time", "60"}, "goal.log");
  // Mid-closing: 0.5 s into CLOSING, the farthest-travelling joint has come ~0.2 rad from the
  // pre-shape at limits.closing_speed_deg_s = 25 (unless a contact stopped it first).
  std::int64_t closing_since = 0;
  std::vector<double> preshape;  // the commands as CLOSING began: the pre-shape
  const graspd::GraspStatus closing = rig.waitStatus(
      [&](const graspd::GraspStatus& s) {
        if (s.goal_id() != "aborted" || s.state() != "CLOSING") return false;
        if (closing_since == 0) {
          closing_since = s.stamp_ns();
          preshape = s.motor_commands();
        }
        return s.stamp_ns() - closing_since > 500'000'000;
      },
      kGoalSeconds, "0.5 s into CLOSING");
  auto abort = rig.graspctl({"abort"}, "abort.log");
  const auto aborted = abort->wait(60.0);
  INFO("graspctl abort: " << abort->output());
  REQUIRE(aborted);
  CHECK(*aborted == 0);
  const auto end = goal->wait(300.0);
  REQUIRE(end);
  CHECK(*end == 3);
  const auto lines = jsonLines(goal->output());
  REQUIRE(!lines.empty());
  CHECK(lines.back()["outcome"] == "aborted");
  CHECK(lines.back()["cause"] == "abort command");
  // The grasp record of graspd/result, on this host.
  CHECK(std::filesystem::exists(lines.back()["record"].get<std::string>()));
  CHECK(lines.back()["flight_record"] == "");
  // graspctl watch, beside it, printed the same result once.
  watch->signal(SIGINT);
  REQUIRE(watch->wait(30.0) == std::optional<int>(0));
  int results = 0;
  for (const auto& l : jsonLines(watch->output())) {
    if (l["type"] != "goal_result") continue;
    ++results;
    CHECK(l["goal_id"] == "aborted");
    CHECK(l["state"] == "IDLE");
    CHECK(l["outcome"] == "aborted");
    CHECK(l["record"] == lines.back()["record"]);
  }
  CHECK(results == 1);
  const graspd::GraspStatus idle = rig.waitStatus([](const graspd::GraspStatus& s) { return s.state() == "IDLE"; }, 120.0, "IDLE");
  CHECK(idle.outcome() == "aborted");
  // The safe state: no finger touches, and the hand is back at the pre-shape it closed from
  // (the commands as CLOSING began), which the closing had left by more than 0.05 rad.
  for (const auto& f : idle.fingers()) CHECK_FALSE(f.contact());
  REQUIRE(idle.motor_commands().size() == 15);
  REQUIRE(preshape.size() == 15);
  double moved = 0.0;
  for (std::size_t j = 0; j < 15; ++j) {
    CHECK(idle.motor_commands()[j] == Approx(preshape[j]).margin(0.01));
    moved = std::max(moved, std::abs(closing.motor_commands()[j] - preshape[j]));
  }
  CHECK(moved > 0.05);
  // Nothing left to abort: graspd says so.
  auto again = rig.graspctl({"abort"}, "abort-again.log");
  REQUIRE(again->wait(60.0) == std::optional<int>(3));
  CHECK_THAT(again->output(), Contains("nothing to abort: graspd is in IDLE"));
}

namespace {

// The world's cylinder 10 mm across its axis (world x) from where the seed's goal file declares
// it: a goal from the file's pose closes on it only after a re-plan, or not at all
// (docs/robustness.md); a goal from graspd/object_pose takes it where the perception node says.
Eigen::Isometry3d displacedObject() {
  Eigen::Isometry3d pose = graspd::testing::privateWorldConfig().object_model.pose;
  pose.translation().x() += 0.010;
  return pose;
}

// A perception node in the test: writes one sample a few times (best-effort: the newest counts).
struct PerceptionNode {
  explicit PerceptionNode(int domain) : participant({domain, {}, {}}, "perception-test") {
    (void)participant.writer(graspd::dds::Topic::ObjectPose);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (participant.matchedReaders(graspd::dds::Topic::ObjectPose) == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    REQUIRE(participant.matchedReaders(graspd::dds::Topic::ObjectPose) > 0);
  }
  void say(graspd::ObjectPoseSample sample) {
    for (int k = 0; k < 5; ++k) {
      REQUIRE(participant.writer(graspd::dds::Topic::ObjectPose).write(&sample));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  graspd::dds::DdsParticipant participant;
};

graspd::ObjectPoseSample seenAt(const Eigen::Isometry3d& pose) {
  const graspd::ObjectSpec spec = seedGoal("sample", true).object_spec();
  graspd::ObjectPoseSample s;
  s.source("perception-test");
  s.shape(spec.shape());
  s.dimensions(spec.dimensions());
  s.pose(spec.pose());
  s.pose().position().x(pose.translation().x());
  s.pose().position().y(pose.translation().y());
  s.pose().position().z(pose.translation().z());
  return s;
}

}  // namespace

TEST_CASE("Malformed goals and object poses are refused by name while graspd serves, a goal from graspd/object_pose grasps the object where it is seen, and a late client gets the plan") {
  const Eigen::Isometry3d object = displacedObject();
  DdsRig rig(212, "", object);
  std::uint32_t refusals = rig.ready().refusals();
  auto refused = [&](graspd::GraspGoal g, const std::string& field, const char* state = "IDLE") {
    INFO(field);
    REQUIRE(rig.client->send(g));
    const graspd::GraspStatus s = rig.waitStatus([&](const graspd::GraspStatus& st) { return st.refusals() > refusals; },
                                                 60.0, "with a refusal");
    refusals = s.refusals();
    CHECK(s.refused_id() == g.goal_id());
    CHECK_THAT(s.refusal(), Contains(field));
    CHECK(s.state() == state);
    // The same refusal on graspd/refusal (reliable), naming the goal's IDL field.
    graspd::GraspRefusal r;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    bool heard = false;
    while (!heard && std::chrono::steady_clock::now() < until) {
      while (!heard && rig.client->takeRefusal(r)) heard = r.goal_id() == g.goal_id();
      if (!heard) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(heard);
    CHECK(r.message() == graspd::REFUSED_GOAL);
    CHECK(r.refusals() == s.refusals());
    CHECK_THAT(r.reason(), Contains(field));
    CHECK(r.field().empty() == (std::string(state) != "IDLE"));  // a field, unless graspd's state refused it
  };
  graspd::GraspGoal g = seedGoal("shape", true);
  g.object_spec().shape(static_cast<graspd::ObjectShape>(9));
  refused(g, "object_spec.shape");
  g = seedGoal("nan", true);
  g.object_spec().dimensions({std::numeric_limits<double>::quiet_NaN(), 0.13});
  refused(g, "object_spec.dimensions[0]");
  g = seedGoal("negative", true);
  g.object_spec().dimensions({-0.0225, 0.13});
  refused(g, "object_spec.dimensions.radius");
  g = seedGoal("heavy", true);
  g.object_spec().mass(5.0);
  refused(g, "limits.object_mass");
  g = seedGoal("slippery", true);
  g.friction(3.0);
  refused(g, "limits.friction");
  g = seedGoal("weak", true);
  g.task().grasp_force(0.5);
  refused(g, "task.grasp_force");
  g = seedGoal("", true);
  refused(g, "goal_id");

  // Where the object is, from graspd/object_pose: refused by name until a fresh, valid sample
  // of this goal's object has come.
  auto from_topic = [](const std::string& id) {
    graspd::GraspGoal goal = seedGoal(id, true);
    goal.options().pose_source(graspd::POSE_FROM_TOPIC);
    return goal;
  };
  refused(from_topic("no-pose"), "options.pose_source: POSE_FROM_TOPIC: graspd has received no graspd/object_pose sample");
  {
    PerceptionNode node(rig.domain);
    graspd::ObjectPoseSample bad = seenAt(object);
    bad.pose().orientation().w(2.0);
    node.say(bad);
    refused(from_topic("bad-pose"), "(from \"perception-test\") was refused: pose.orientation");
    // The status says it too, for the node to see: the newest sample, refused, and why.
    const graspd::GraspStatus heard = rig.waitStatus([](const graspd::GraspStatus& st) { return st.object_poses_refused() > 0; },
                                                     30.0, "counting the refused pose");
    CHECK(heard.object_pose_source() == "perception-test");
    CHECK_THAT(heard.object_pose_refusal(), Contains("pose.orientation"));
    CHECK(heard.object_poses() >= heard.object_poses_refused());
    graspd::ObjectPoseSample stale = seenAt(object);
    stale.latency(1.5);
    node.say(stale);
    refused(from_topic("stale-pose"), "over dds.object_pose_max_age 1.000 s");
    graspd::ObjectPoseSample other = seenAt(object);
    other.dimensions({other.dimensions()[0] + 0.005, other.dimensions()[1]});
    node.say(other);
    refused(from_topic("other-object"), "\"perception-test\" sees a cylinder");
  }
  // graspctl object-pose as the perception node, where the object really is: the goal plans
  // there and its first closing holds the object.
  const Eigen::Vector3d at = object.translation();
  auto seen = rig.graspctl({"object-pose", kSeedTask, "--position", std::to_string(at.x()), std::to_string(at.y()),
                            std::to_string(at.z()), "--rate", "20", "--duration", "900", "--source", "graspctl-test"},
                           "object-pose.log");
  const auto heard = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (seen->output().find("Hz, for") == std::string::npos && std::chrono::steady_clock::now() < heard)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  INFO("graspctl object-pose:\n" << seen->output());
  REQUIRE(seen->output().find("Hz, for") != std::string::npos);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few samples at graspd
  const graspd::GraspStatus usable = rig.waitStatus(
      [](const graspd::GraspStatus& st) { return st.object_pose_source() == "graspctl-test"; }, 30.0, "the node's pose");
  CHECK(usable.object_pose_refusal().empty());
  CHECK(usable.object_pose_age() >= 0.0);
  CHECK(usable.object_pose_age() < 1.0);  // fresh: within dds.object_pose_max_age (written every 50 ms)
  auto told = rig.graspctl({"status"}, "status-pose.log");
  REQUIRE(told->wait(60.0) == std::optional<int>(0));
  CHECK_THAT(told->output(), Contains("object pose: newest from \"graspctl-test\"") && Contains("passed its checks"));

  REQUIRE(rig.client->send(from_topic("valid")));
  rig.waitStatus([](const graspd::GraspStatus& s) { return s.goal_id() == "valid" && s.state() == "REACHING"; },
                 kGoalSeconds, "REACHING");
  refused(seedGoal("second", true), "is running", "REACHING");
  // A client that joins now receives the plan made before it existed.
  graspd::graspctl::DaemonClient late(rig.client_options, graspd::graspctl::ClientUse::Goal);
  graspd::GraspPlan plan;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!late.takePlan(plan) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(plan.goal_id() == "valid");
  CHECK(plan.feasible());
  CHECK(plan.joint_angles().size() == 15);
  const graspd::GraspStatus end = rig.waitStatus(
      [](const graspd::GraspStatus& s) { return s.goal_id() == "valid" && (s.state() == "IDLE" || s.state() == "FAULT"); },
      kGoalSeconds, "the end of the valid goal");
  CHECK(end.outcome() == "succeeded");
  seen->signal(SIGINT);
  const auto stopped = seen->wait(30.0);
  REQUIRE(stopped);
  CHECK(*stopped == 0);
  CHECK_THAT(seen->output(), Contains("samples written"));
  // The record: the pose came from the topic; the contacts found the object there (their fit
  // moved it by less than the 5 mm of a contact region plus δp), and no closing was retried.
  graspd::GraspResult result;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  bool ended = false;
  while (!ended && std::chrono::steady_clock::now() < until) {
    while (!ended && rig.client->takeResult(result)) ended = result.goal_id() == "valid";
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(ended);
  REQUIRE_FALSE(result.record().empty());
  const graspd::config::Json record = graspd::config::readDocumentFile(result.record());
  const graspd::config::Json& taken = record["object"];
  CHECK(taken["pose_source"] == "topic");
  CHECK(taken["observed"]["source"] == "graspctl-test");
  CHECK(taken["observed"]["age_s"].get<double>() < 1.0);
  const Eigen::Vector3d planned(taken["pose"]["position"][0], taken["pose"]["position"][1], taken["pose"]["position"][2]);
  CHECK((planned - at).norm() < 1e-6);  // std::to_string's 6 decimals
  CHECK(record["attempts"].empty());
  CHECK(record["object_fit"]["shift_m"].get<double>() < 0.005);
}

TEST_CASE("Killing graspd mid-grasp leaves a record directory a restarted graspd serves from") {
  DdsRig rig(213);
  rig.ready();
  auto goal = rig.graspctl({"goal", kSeedTask, "--plan", kSeedPlan, "--id", "killed", "--skip-task"}, "goal.log");
  rig.waitStatus([](const graspd::GraspStatus& s) { return s.goal_id() == "killed" && s.state() == "CLOSING"; },
                 kGoalSeconds, "CLOSING");
  rig.graspd->signal(SIGKILL);
  REQUIRE(rig.graspd->wait(10.0) == std::optional<int>(128 + SIGKILL));
  const auto followed = goal->wait(60.0);
  REQUIRE(followed);
  CHECK(*followed == 4);
  CHECK_THAT(goal->output(), Contains("graspd stopped answering"));
  // What a write cut short by the kill leaves: a half-written temporary beside the records.
  const std::string records = rig.scratch.file("records");
  std::filesystem::create_directories(records);
  const std::string torn = records + "/grasp-killed.json.12345.tmp";
  std::ofstream(torn) << "{\"goal\": \"killed\", \"outc";
  REQUIRE(std::filesystem::exists(torn));
  rig.startGraspd();
  const graspd::GraspStatus fresh = rig.ready();
  CHECK(fresh.goal_id().empty());
  // The restarted graspd cleared the torn write; what is left is whole: the killed goal reached
  // neither its end (a grasp record) nor a fault (a flight record), so nothing at all.
  CHECK_FALSE(std::filesystem::exists(torn));
  int files = 0, whole = 0;
  for (const auto& e : std::filesystem::directory_iterator(records)) {
    ++files;
    CHECK(e.path().extension() != ".tmp");
    if (e.path().extension() == ".json") {
      CHECK_NOTHROW(graspd::config::readDocumentFile(e.path().string()));
      ++whole;
    }
  }
  CHECK(files == 0);
  CHECK(whole == files);
  auto status = rig.graspctl({"status", "--json"}, "status.log");
  REQUIRE(status->wait(60.0) == std::optional<int>(0));
  CHECK_THAT(status->output(), Contains("\"state\":\"IDLE\""));
  // The per-device block: every device of the restarted graspd delivering, its counters there.
  const auto json = jsonLines(status->output());
  REQUIRE(json.size() == 1);
  for (const char* device : {"hand", "arm", "tactile"}) {
    CAPTURE(device);
    const auto& d = json[0]["devices"][device];
    CHECK(d["state"] == "ok");
    CHECK(d["sample_age"].get<double>() >= 0.0);
    CHECK(d["sample_age"].get<double>() < 1.0);
    CHECK(d["decode_errors"].is_object());
    CHECK(d["fault"] == "");
  }
  CHECK(json[0]["devices"]["arm"]["decode_errors"].contains("bad_crc"));
  CHECK(json[0]["devices"]["hand"]["decode_errors"].contains("short_record"));
  auto table = rig.graspctl({"status"}, "status-table.log");
  REQUIRE(table->wait(60.0) == std::optional<int>(0));
  CHECK_THAT(table->output(), Contains("device   state         last sample  reconnects  decode errors / fault\nhand     ok"));
  CHECK_THAT(table->output(), Contains("\narm      ok") && Contains("\ntactile  ok"));
}
