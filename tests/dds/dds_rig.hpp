// DdsRig: one graspd process on config/sim/graspd.yaml against an in-process MockWorld on
// private endpoints, with a DaemonClient and graspctl on the rig's own DDS domain — the world of
// the end-to-end DDS tests (test_graspd_dds.cpp, test_graspd_dds_hostile.cpp).
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "config/daemon_config.hpp"
#include "config/document_file.hpp"
#include "daemon/scratch_directory.hpp"
#include "daemon_client.hpp"
#include "dds/goal_message.hpp"
#include "dds/plan_message.hpp"
#include "mocks/mock_world.hpp"
#include "support/child_process.hpp"
#include "support/config_paths.hpp"
#include "support/mock_world_config.hpp"
#include "support/reference_plan.hpp"

namespace graspd::testing::dds_rig {

using graspd::testing::ChildProcess;
using graspd::testing::configPath;
using graspd::testing::ScratchDirectory;
using Catch::Matchers::Contains;

inline const std::string kSeedTask = configPath("scenarios/seed_cylinder_task.yaml");
// Its stored reference plan, as `graspctl plan` wrote it: `graspctl goal --plan` executes it
// without planning, for cases whose subject is not planning (20 s of each sanitized goal).
inline const std::string kSeedPlan = std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/seed_cylinder_task.plan.json";

inline void replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  INFO("config/sim/graspd.yaml no longer has: " << from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
}

// graspd on config/sim/graspd.yaml, pointed at the world's endpoints, with generous stale times and
// time-outs: in the sanitized build graspd and the world are separate instrumented processes,
// and a stall of the world's process of a quarter second was seen (arm and tactile stale at once).
// With `security` (a role's folder of scripts/make_dds_pki.sh), graspd runs with DDS Security
// on that identity.
inline std::string writeConfig(const ScratchDirectory& dir, graspd::mocks::MockWorld& world,
                               const std::string& security = "") {
  std::ifstream in(configPath("sim/graspd.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  replace(text, "hand: ../hands/dlr_hit2.yaml", "hand: " + configPath("hands/dlr_hit2.yaml"));
  replace(text, "endpoint: \"unix:/tmp/graspd-mock-hand.sock\", stale_after_ms: 60",
          "endpoint: \"" + world.handEndpoint() + "\", stale_after_ms: 500");
  replace(text, "endpoint: \"127.0.0.1:47010\", stale_after_ms: 100",
          "endpoint: \"" + world.armEndpoint() + "\", stale_after_ms: 500");
  replace(text, "endpoint: \"127.0.0.1:47011\", stale_after_ms: 50",
          "endpoint: \"" + world.tactileEndpoint() + "\", stale_after_ms: 500");
  const std::size_t t = text.find("timeouts_s:");
  REQUIRE(t != std::string::npos);
  text.replace(t, text.find('\n', t) - t,
               "timeouts_s: {planning: 600, reaching: 120, closing: 8, contact: 1, force: 2, holding: 120, "
               "task_state: 120, release: 120}");
  const std::size_t r = text.find("record_directory:");
  REQUIRE(r != std::string::npos);
  text.replace(r, text.find('\n', r) - r, "record_directory: " + dir.file("records"));
  const std::size_t d = text.find("state_directory:");
  REQUIRE(d != std::string::npos);
  text.replace(d, text.find('\n', d) - d, "state_directory: " + dir.file("state"));
  if (!security.empty())
    replace(text, "dds: {domain: 0, interfaces: [], status_rate_hz: 100, object_pose_max_age: 1.0}",
            "dds: {domain: 0, interfaces: [], status_rate_hz: 100, object_pose_max_age: 1.0, security: {directory: " + security + "}}");
  const std::string path = dir.file("graspd.yaml");
  std::ofstream(path) << text;
  return path;
}

// One graspd process, its world and a client, on one domain. With `pki` (a folder of
// scripts/make_dds_pki.sh), graspd is its graspd and the client its operator.
struct DdsRig {
  // world_object: {W}, the world's object there instead of where its file puts it.
  explicit DdsRig(int domain_id, const std::string& pki = "", std::optional<Eigen::Isometry3d> world_object = std::nullopt)
      : domain(domain_id), world(worldConfig(world_object)) {
    world.start();
    config = writeConfig(scratch, world, pki.empty() ? "" : pki + "/graspd");
    startGraspd();
    if (!pki.empty()) client_options.security = pki + "/operator";
    client_options.domain = domain;
    client_options.connect_timeout = 60.0;
    client = std::make_unique<graspd::graspctl::DaemonClient>(client_options, graspd::graspctl::ClientUse::Goal);
  }
  ~DdsRig() {
    graspd.reset();
    world.stop();
  }
  static graspd::mocks::WorldConfig worldConfig(const std::optional<Eigen::Isometry3d>& object) {
    graspd::mocks::WorldConfig w = graspd::testing::privateWorldConfig();
    if (object) w.object_model.pose = *object;
    return w;
  }
  void startGraspd() {
    graspd = std::make_unique<ChildProcess>(
        std::vector<std::string>{GRASPD_EXECUTABLE, "--config", config, "--domain", std::to_string(domain)},
        scratch.file("graspd-" + std::to_string(++starts) + ".log"));
  }
  // A new client, as each graspctl is a new participant. After graspd has been killed and
  // restarted, the old client still counts the dead graspd's endpoints as matched until their
  // lease ends. Once, in a clean-clone run, a goal it then wrote never reached the restarted
  // graspd, which logged nothing of it. The cause was not established; a new participant
  // reached it in every run. Returns once the new client's writers have matched graspd.
  void reconnectClient() {
    client.reset();
    client = std::make_unique<graspd::graspctl::DaemonClient>(client_options, graspd::graspctl::ClientUse::Goal);
    REQUIRE(client->waitForGraspd(graspd::dds::Topic::Goal, 60.0));
    REQUIRE(client->waitForGraspd(graspd::dds::Topic::Command, 60.0));
  }
  // graspctl with these arguments and the rig's domain, its output in the scratch folder.
  std::unique_ptr<ChildProcess> graspctl(std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), GRASPCTL_EXECUTABLE);
    args.insert(args.end(), {"--domain", std::to_string(domain), "--connect-timeout", "60"});
    return std::make_unique<ChildProcess>(args, scratch.file(log));
  }
  // The next status matching pred within `seconds` (fails the test otherwise).
  template <class Pred>
  graspd::GraspStatus waitStatus(Pred pred, double seconds, const std::string& what) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    graspd::GraspStatus s;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!client->nextStatus(s, 0.5)) continue;
      if (pred(s)) return s;
      if (s.state() == "FAULT") break;  // nothing waited for comes after a fault
    }
    INFO("graspd's log:\n" << graspd->output());
    FAIL("no status " << what << " within " << seconds << " s (last: " << s.state() << " " << s.goal_id() << ")");
    return s;
  }
  graspd::GraspStatus ready() {
    return waitStatus([](const graspd::GraspStatus& s) { return s.state() == "IDLE"; }, 120.0, "IDLE");
  }

  int domain;
  ScratchDirectory scratch{"dds"};
  graspd::mocks::MockWorld world;
  std::string config;
  std::unique_ptr<ChildProcess> graspd;
  int starts = 0;
  graspd::graspctl::ClientOptions client_options;
  std::unique_ptr<graspd::graspctl::DaemonClient> client;
};

inline std::vector<graspd::config::Json> jsonLines(const std::string& text) {
  std::vector<graspd::config::Json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') lines.push_back(graspd::config::Json::parse(line));
  return lines;
}

inline graspd::GraspGoal seedGoal(const std::string& id, bool skip_task) {
  graspd::GraspGoal g = graspd::dds::graspGoal(graspd::config::readDocumentFile(kSeedTask), id).goal;
  g.options().skip_task(skip_task);
  g.uncertainty().center_of_mass_given(true);
  g.uncertainty().center_of_mass_uncertainty(0.02);  // the held grasp's δc (README)
  return g;
}

// The goal carrying the seed task's stored reference plan, as a client sends a plan it made
// before: for cases whose subject is not planning (tests/daemon/seed_goal.hpp says why).
inline graspd::GraspGoal withStoredPlan(graspd::GraspGoal g) {
  const graspd::config::PlanRequest request = graspd::config::readPlanRequest(kSeedTask);
  graspd::worker::PlanAnswer answer;
  answer.goal_name = g.goal_id();
  answer.plan = *graspd::testing::readReferencePlan("seed_cylinder_task", request);
  g.options().use_plan(true);
  g.options().plan(graspd::dds::planMessage(g.goal_id(), answer, request.hand.model));
  return g;
}

inline constexpr double kGoalSeconds = 900.0;  // a whole goal in the sanitized build, beside other tests

}  // namespace graspd::testing::dds_rig
