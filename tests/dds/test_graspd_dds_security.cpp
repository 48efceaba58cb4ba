// graspd with DDS Security (docs/dds.md, "Security"), end to end: a throw-away PKI made by
// scripts/make_dds_pki.sh, graspd on its graspd identity. An operator's graspctl sends the seed's
// goal and it succeeds; an observer's graspctl watches, and its goal, abort and reset are not
// sent (graspctl says why) and never reach graspd; a perception node's graspctl says where the
// object is, and its goal is not sent, nor an observer's object pose; a participant without certificates, and one
// whose certificates come from another CA, discover nothing of graspd and their goals never
// arrive. What graspd saw is judged by its own status (its refusal count, the goal it runs).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <tuple>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "dds_rig.hpp"

using namespace graspd::testing::dds_rig;

namespace {

// A development PKI in `folder` (its graspd, operator, observer and perception folders), as the
// README shows.
std::string makePki(const ScratchDirectory& scratch, const std::string& folder) {
  const std::string out = scratch.file(folder);
  const std::string command = "bash " GRASPD_SOURCE_DIR "/scripts/make_dds_pki.sh '" + out + "' > '" + out + ".log' 2>&1";
  INFO(command);
  REQUIRE(std::system(command.c_str()) == 0);
  return out;
}

// Whether any of Fast DDS's shared-memory segments (/dev/shm/fastrtps_*, mode 0644: every local
// user may read them) holds the text.
bool sharedMemoryHolds(const std::string& text) {
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    if (entry.path().filename().string().rfind("fastrtps_", 0) != 0 || !entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.find(text) != std::string::npos) return true;
  }
  return false;
}

// graspd's own account of what reached it: no refusal, no goal.
void requireUntouched(DdsRig& rig, const std::string& what) {
  const graspd::GraspStatus s = rig.waitStatus([](const graspd::GraspStatus&) { return true; }, 30.0, "any");
  INFO(what << "; graspd's log:\n" << rig.graspd->output());
  CHECK(s.state() == "IDLE");
  CHECK(s.refusals() == 0);
  CHECK(s.goal_id().empty());
}

}  // namespace

TEST_CASE("With DDS Security an observer only watches, and an operator's seed goal succeeds") {
  ScratchDirectory keys("pki");
  const std::string pki = makePki(keys, "lab");
  DdsRig rig(220, pki);
  rig.ready();
  CHECK_THAT(rig.graspd->output(), Contains("DDS Security on (certificate " + pki + "/graspd/cert.pem)"));

  const std::vector<std::string> observer{"--security", pki + "/observer"};
  const auto with = [](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  // The observer watches: graspd's state lines come, and the watch ends cleanly.
  auto watch = rig.graspctl(with({"watch", "--duration", "3", "--interval", "0.5"}, observer), "observer-watch.log");
  const auto watched = watch->wait(120.0);
  INFO("observer's watch:\n" << watch->output());
  REQUIRE(watched);
  CHECK(*watched == 0);
  CHECK_THAT(watch->output(), Contains("IDLE |"));
  CHECK_THAT(watch->output(), !Contains("Fast DDS error"));  // its refused result reader is not an error to it

  // Its goal, abort and reset: not sent, and graspctl says which grant is missing.
  const std::vector<std::pair<std::vector<std::string>, std::string>> refused{
      {{"goal", kSeedTask, "--id", "observer-goal", "--skip-task"}, "may not write graspd/goal"},
      {{"abort"}, "may not write graspd/command"},
      {{"reset"}, "may not write graspd/command"}};
  for (const auto& [args, says] : refused) {
    auto sent = rig.graspctl(with(args, observer), "observer-" + args.front() + ".log");
    const auto status = sent->wait(120.0);
    INFO("observer's graspctl " << args.front() << ":\n" << sent->output());
    REQUIRE(status);
    CHECK(*status == 1);
    CHECK_THAT(sent->output(), Contains("DDS Security: this participant may not") && Contains(says) &&
                                   Contains("is not an operator's"));
  }
  // A perception node says where the object is, and nothing else; an observer may not say it.
  const std::vector<std::string> perception{"--security", pki + "/perception"};
  auto seen = rig.graspctl(with({"object-pose", kSeedTask, "--duration", "1", "--rate", "20"}, perception), "perception-pose.log");
  const auto said = seen->wait(120.0);
  INFO("perception's object-pose:\n" << seen->output());
  REQUIRE(said);
  CHECK(*said == 0);
  CHECK_THAT(seen->output(), Contains("samples written") && !Contains(" 0 samples"));
  const std::vector<std::tuple<std::vector<std::string>, std::vector<std::string>, std::string>> not_theirs{
      {{"goal", kSeedTask, "--id", "perception-goal", "--skip-task"}, perception, "may not read graspd/status"},
      {{"object-pose", kSeedTask, "--duration", "1"}, observer, "may not write graspd/object_pose"}};
  for (const auto& [args, who, says] : not_theirs) {
    auto sent = rig.graspctl(with(args, who), "not-theirs-" + args.front() + ".log");
    const auto status = sent->wait(120.0);
    INFO("graspctl " << args.front() << " as " << who.back() << ":\n" << sent->output());
    REQUIRE(status);
    CHECK(*status == 1);
    CHECK_THAT(sent->output(), Contains("DDS Security: this participant may not") && Contains(says));
  }
  // An abort or reset that reached graspd in IDLE would have been refused (and counted).
  requireUntouched(rig, "after the observer's goal, abort and reset, and the perception node's goal");

  // The operator's goal: the seed's task, held and put back.
  auto goal = rig.graspctl({"goal", kSeedTask, "--plan", kSeedPlan, "--id", "operator-seed", "--skip-task", "--hold-time", "1", "--json",
                            "--security", pki + "/operator"},
                           "operator-goal.log");
  const auto done = goal->wait(kGoalSeconds);
  INFO("operator's goal:\n" << goal->output().substr(0, 4000) << "\ngraspd:\n" << rig.graspd->output());
  REQUIRE(done);
  CHECK(*done == 0);
  const auto lines = jsonLines(goal->output());
  REQUIRE(!lines.empty());
  CHECK(lines.back()["type"] == "result");
  CHECK(lines.back()["outcome"] == "succeeded");
  CHECK(lines.back()["goal_id"] == "operator-seed");
  // Its id went to graspd and back in every status over shared memory: encrypted, it is in no
  // segment (without security it is: the last case of this file).
  CHECK_FALSE(sharedMemoryHolds("operator-seed"));
}

TEST_CASE("Without DDS Security what graspd says is readable in shared memory by every local user", "[.]") {
  // The control of the check above, hidden from the default run (it only shows the check can fail).
  DdsRig rig(222);
  rig.ready();
  graspd::GraspCommand abort;
  abort.kind(graspd::COMMAND_ABORT);
  abort.goal_id("plain-text-marker");
  REQUIRE(rig.client->send(abort));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  CHECK(sharedMemoryHolds("plain-text-marker"));
}

TEST_CASE("With DDS Security a participant without certificates, or with another CA's, discovers nothing and its goals never arrive") {
  ScratchDirectory keys("pki");
  const std::string pki = makePki(keys, "lab");
  const std::string other = makePki(keys, "elsewhere");  // a CA graspd does not trust, same roles and documents
  DdsRig rig(221, pki);
  rig.ready();

  graspd::config::DdsSecurityFiles none;
  const graspd::config::DdsSecurityFiles foreign = graspd::config::securityFilesIn(other + "/operator");
  for (const auto& [who, files] : {std::pair<const char*, const graspd::config::DdsSecurityFiles*>{"no certificates", &none},
                                   {"another CA's operator", &foreign}}) {
    INFO(who);
    graspd::dds::DdsParticipant stranger({rig.domain, {}, *files}, "stranger");
    auto& goals = stranger.writer(graspd::dds::Topic::Goal);
    auto& commands = stranger.writer(graspd::dds::Topic::Command);
    auto& status = stranger.reader(graspd::dds::Topic::Status);
    // For 5 s (graspd's status comes at 100 Hz, discovery on loopback takes well under 1 s in
    // this rig): goals and resets written, and nothing of graspd seen.
    graspd::GraspGoal goal = withStoredPlan(seedGoal("stranger", true));
    graspd::GraspCommand reset;
    reset.kind(graspd::COMMAND_RESET);
    graspd::GraspStatus heard;
    bool heard_any = false;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < until) {
      (void)goals.write(&goal);
      (void)commands.write(&reset);
      heard_any = heard_any || graspd::dds::takeNext(status, heard);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    CHECK_FALSE(heard_any);
    CHECK(stranger.matchedReaders(graspd::dds::Topic::Goal) == 0);
    CHECK(stranger.matchedReaders(graspd::dds::Topic::Command) == 0);
    CHECK(stranger.matchedWriters(graspd::dds::Topic::Status) == 0);
    requireUntouched(rig, std::string("after goals and resets from a participant with ") + who);
  }
  // graspctl with the other CA's operator folder says it found no graspd, and why that may be.
  auto status = std::make_unique<ChildProcess>(
      std::vector<std::string>{GRASPCTL_EXECUTABLE, "status", "--domain", std::to_string(rig.domain), "--security",
                               other + "/operator", "--connect-timeout", "5"},
      rig.scratch.file("foreign-status.log"));
  const auto code = status->wait(120.0);
  INFO(status->output());
  REQUIRE(code);
  CHECK(*code == 4);
  CHECK_THAT(status->output(), Contains("no graspd answers") && Contains("is graspd's identity of the same CA?"));
}
