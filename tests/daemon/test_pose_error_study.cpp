// The pose-error study of docs/robustness.md ("The object off its declared pose"): the world's
// cylinder displaced by 5, 10 and 15 mm across its axis (both ways along world x) or along it
// (world y), or turned by ±5° about the vertical through its centre, while the goal declares the scenario's pose; the
// seed's stored plan lifted, held and set down (no task), with re-planning (three closings) and
// without (one). Each trial is a fresh world and graspd. Judged by the outcome graspd reports
// and by what the world says became of the object: a success is the object lifted and put down.
// Hidden (about 11 minutes sanitized); run it by its tag [pose_error_study].
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "graspd_rig.hpp"
#include "seed_goal.hpp"

using graspd::sequencer::GraspState;
using graspd::sequencer::Outcome;
using graspd::service::ServiceEvent;
using Kind = graspd::service::ServiceEvent::Kind;

namespace {

struct Trial {
  std::string condition;
  int attempts = 1;
  Outcome outcome = Outcome::None;
  int closings = 0;
  double lifted = 0.0;  // m, the world's object's highest rise above where it lay
  std::string cause;
  std::string retried;  // what each closing that was tried again found, "; "-separated
};

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Trial runTrial(const std::string& condition, const Eigen::Isometry3d& world_object, int attempts) {
  graspd::testing::RigOptions options;
  options.world_object = world_object;
  options.grasp_attempts = attempts;
  graspd::testing::GraspdRig rig(nullptr, false, graspd::mocks::PhysicsEngine::Penalty, options);
  auto goal = graspd::testing::seedGoal("pose-error", graspd::testing::SeedPlan::Stored);
  goal.skip_task = true;
  goal.hold_time = 0.3;
  Trial t;
  t.condition = condition;
  t.attempts = attempts;
  const double rest_z = rig.world.snapshot().object_pose.translation().z();
  REQUIRE(rig.daemon->submitGoal(goal));
  const auto ended = [](const ServiceEvent& e) { return e.kind == Kind::Finished || e.kind == Kind::Fault; };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(400);
  while (rig.events.waitFor(ended, 0.05) < 0 && std::chrono::steady_clock::now() < deadline)
    t.lifted = std::max(t.lifted, rig.world.snapshot().object_pose.translation().z() - rest_z);
  const int end = rig.events.waitFor(ended, 1.0);
  REQUIRE(end >= 0);
  t.outcome = rig.events.snapshot()[static_cast<std::size_t>(end)].event.outcome;
  // Every trial ends honestly in IDLE, no fault (the status follows the goal's last event).
  CHECK(rig.waitStatus([](const graspd::service::ServiceStatus& st) { return st.state == GraspState::Idle; }, 10.0));
  t.cause = rig.daemon->status().cause;
  const std::string said = rig.transitionsSince(0);
  t.closings = count(said, "→ CLOSING");
  std::istringstream lines(said);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("closing ", 0) == 0 && line.find("re-opening") != std::string::npos)
      t.retried += (t.retried.empty() ? "" : "; ") + line.substr(0, line.find(';'));
  if (t.outcome == Outcome::Succeeded) CHECK(t.lifted > 0.02);
  if (t.outcome != Outcome::Succeeded && attempts > 1 && t.closings < attempts)
    CHECK_THAT(t.cause, Catch::Contains("not retried") || Catch::Contains("PLANNING"));
  return t;
}

}  // namespace

TEST_CASE("The object off its declared pose: success with and without re-planning", "[.][integration][pose_error_study]") {
  const auto request = graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml"));
  const Eigen::Isometry3d declared = request.object.pose;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> conditions;
  for (const double mm : {5.0, 10.0, 15.0})
    for (const double sign : {1.0, -1.0}) {
      Eigen::Isometry3d p = declared;
      p.translation().x() += sign * mm * 1e-3;
      conditions.emplace_back((sign > 0 ? "+" : "-") + std::to_string(static_cast<int>(mm)) + " mm across", p);
    }
  for (const double mm : {5.0, 10.0, 15.0})
    for (const double sign : {1.0, -1.0}) {
      Eigen::Isometry3d p = declared;
      p.translation().y() += sign * mm * 1e-3;
      conditions.emplace_back((sign > 0 ? "+" : "-") + std::to_string(static_cast<int>(mm)) + " mm along", p);
    }
  for (const double sign : {1.0, -1.0}) {
    Eigen::Isometry3d p = declared;
    p.linear() = Eigen::AngleAxisd(sign * 5.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * declared.linear();
    conditions.emplace_back(sign > 0 ? "+5° turned" : "-5° turned", p);
  }
  std::string table = "| condition | closings allowed | outcome | closings | lifted mm | cause | closings tried again |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [name, pose] : conditions)
    for (const int attempts : {1, 3}) {
      const Trial t = runTrial(name, pose, attempts);
      char line[1024];
      std::snprintf(line, sizeof line, "| %s | %d | %s | %d | %.0f | %.200s | %.400s |\n", t.condition.c_str(), t.attempts,
                    std::string(graspd::sequencer::toString(t.outcome)).c_str(), t.closings, t.lifted * 1e3, t.cause.c_str(),
                    t.retried.c_str());
      table += line;
      WARN(line);
    }
  WARN(table);
}
