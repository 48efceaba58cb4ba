// The plan's force check (planner/held_forces.hpp, task.torque_margin of a plan request) says
// what graspd's FORCE will say: at the seed task's stored plan, the same verdict, state by state,
// as graspd's own force problem (worker/held_grasp_forces.hpp) posed another way — in the hand
// frame, from the finger chains' tips and Jacobians, with the weight turned by the wrist's
// orientation in each task state and the turn's apex from the sequencer's rotation formula
// (grasp_motion.hpp). A search whose robust postures all ask for too much torque names
// joint_torques; and the request's keys are refused by name.
#include <catch2/catch.hpp>

#include <cmath>

#include "config/document_file.hpp"
#include "config/plan_file.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "planner/held_forces.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "planner_online/invalid_input.hpp"
#include "sequencer/grasp_motion.hpp"
#include "support/config_paths.hpp"
#include "worker/held_grasp_forces.hpp"

using graspd::planner::Vector3;

namespace {

constexpr double kTorqueMargin = 0.9;          // graspd's limits.torque_margin (config/sim/graspd.yaml)
constexpr double kContactUncertainty = 0.001;  // graspd's uncertainty.contact_uncertainty
const Vector3 kDown(0.0, 0.0, -9.81);

struct SeedPlan {
  graspd::config::PlanRequest request;
  graspd::config::PlannedGrasp plan;
};

SeedPlan seedTaskPlan() {
  SeedPlan s{graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml")), {}};
  s.plan = graspd::config::plannedGraspFromFile(
      graspd::config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/seed_cylinder_task.plan.json"),
      s.request);
  return s;
}

// The limits both sides solve with: graspd's, the hand file's times its torque margin.
std::vector<double> forceLimits(const SeedPlan& s) {
  std::vector<double> limits = graspd::config::jointTorqueLimits(s.request.hand);
  for (double& limit : limits) limit *= kTorqueMargin;
  return limits;
}

// graspd's force problem for task state k at the plan's contacts: the snapshot the loop would
// publish with the fingertips on their planned contacts and the wrist where state k−1 holds the
// object (state 0: the hold), as the sequencer's ForceTask asks it.
graspd::worker::ForceAnswer graspdsAnswer(const SeedPlan& s, double center_of_mass_uncertainty, int k) {
  const auto& hand = s.request.hand.model;
  graspd::worker::HeldGraspForces forces(hand, forceLimits(s));
  const Eigen::VectorXd q = s.plan.result.final().posture.head(hand.jointCount());
  const Eigen::Isometry3d object_in_hand = s.plan.wrist_in_world.inverse() * s.request.object.pose;
  // The object turned by the task's angle about its axis: R_WO(k) = R_WO(0) R_z(a_k).
  const double angles_deg[] = {0.0, 30.0, 60.0, 90.0};
  const auto wrist_in_state = [&](int state) {
    const Eigen::Matrix3d object = s.request.object.pose.linear() *
                                   Eigen::AngleAxisd(angles_deg[state] * graspd::online::kRadiansPerDegree, Vector3::UnitZ()).toRotationMatrix();
    // The task's own gravity of that state, as the request derived it.
    REQUIRE((object.transpose() * kDown - s.request.task->gravity[static_cast<std::size_t>(state)]).norm() < 1e-12);
    return Eigen::Matrix3d(object * object_in_hand.linear().transpose());
  };
  graspd::control::LoopSnapshot snapshot{};
  for (int j = 0; j < hand.jointCount(); ++j) snapshot.joint_position[static_cast<std::size_t>(j)] = q[j];
  for (int f = 0; f < hand.fingerCount(); ++f) {
    graspd::online::FingerKinematics chain(hand.fingers[static_cast<std::size_t>(f)]);
    (void)chain.update(std::span<const double>(q.data() + hand.jointOffset(f), static_cast<std::size_t>(hand.fingers[static_cast<std::size_t>(f)].actuated_count)));
    auto& finger = snapshot.fingers[static_cast<std::size_t>(f)];
    finger.point_valid = true;
    for (int i = 0; i < 3; ++i) finger.point[static_cast<std::size_t>(i)] = chain.tipPosition()[i];
  }
  const Eigen::Matrix3d from = wrist_in_state(k == 0 ? 0 : k - 1);
  const Eigen::Quaterniond wrist(from);
  snapshot.arm.pose.orientation = {wrist.w(), wrist.x(), wrist.y(), wrist.z()};
  graspd::worker::ForceTask task;
  task.shape = s.request.object.model;
  task.object_in_hand = object_in_hand;
  task.mass = s.request.task->mass;
  task.friction = s.request.settings.problem.wrench.friction;
  task.cone_edges = s.request.settings.problem.wrench.cone_edges;
  task.contact_uncertainty = kContactUncertainty;
  task.center_of_mass_uncertainty = center_of_mass_uncertainty;
  if (k > 0) {
    const Eigen::Matrix3d to = wrist_in_state(k);
    task.extra_gravity_hand.push_back(to.transpose() * kDown);
    task.extra_gravity_hand.push_back(graspd::sequencer::gravityArcApex(from, to, kDown));
  }
  return forces.solve(task, snapshot);
}

graspd::planner::HeldForcesVerdict planCheck(const SeedPlan& s, double center_of_mass_uncertainty) {
  graspd::planner::HandPosture posture(s.request.hand.model);
  posture.update(s.plan.result.final().posture);
  graspd::planner::HeldForces held;
  held.gravity = s.request.task->gravity;
  held.mass = s.request.task->mass;
  held.center_of_mass_uncertainty = center_of_mass_uncertainty;
  held.contact_uncertainty = kContactUncertainty;
  held.torque_limits = forceLimits(s);
  const auto& wrench = s.request.settings.problem.wrench;
  return graspd::planner::heldForcesAt(posture, *s.request.object.model, wrench.center, wrench.friction, wrench.cone_edges, held);
}

}  // namespace

// scripts/demo.sh: with the task's own 3 cm box graspd's FORCE names the thumb's distal torque
// limit at 30°, on the contacts the penalty world's fingers found; at the planned ones too.
TEST_CASE("The plan's force check finds, state by state, what graspd's FORCE problem finds from the hand frame", "[planner][held_forces]") {
  const SeedPlan s = seedTaskPlan();
  for (const double box : {0.0, 0.02, 0.03}) {
    CAPTURE(box);
    const auto verdict = planCheck(s, box);
    int first_failed = -1;
    double largest = 0.0;
    for (int k = 0; k < 4; ++k) {
      const auto answer = graspdsAnswer(s, box, k);
      CAPTURE(k, answer.reason);
      if (answer.status != graspd::online::RobustForceResult::Status::Feasible) {
        if (first_failed < 0) first_failed = k;
        continue;
      }
      if (first_failed < 0) largest = std::max(largest, answer.sum_normal_force);
    }
    INFO(verdict.reason);
    CHECK(verdict.held == (first_failed < 0));
    CHECK(verdict.failed_state == first_failed);
    // The same LP posed in {O} instead of {H}, but for the friction pyramids: each frame builds
    // its 8 edges from its own tangent basis, so the pyramids are turned about the normal and
    // hold between μ cos(π/8) and μ. Σ f_n can differ by that factor at most (measured: 0.02–1.5 %).
    if (verdict.held) {
      CHECK(verdict.sum_normal_force >= largest * std::cos(M_PI / 8));
      CHECK(verdict.sum_normal_force <= largest / std::cos(M_PI / 8));
    }
    if (box == 0.0) {
      CHECK(verdict.held);
      CHECK(verdict.torque_fraction > 0.0);
      CHECK(verdict.torque_fraction <= 1.0 + 1e-9);
    } else {
      // At the planned contacts the thumb's distal flexion gives out on the turn to 60° with the
      // 2 cm box, and already on the turn to 30° with the task's own 3 cm.
      CHECK(verdict.failed_state == (box == 0.02 ? 2 : 1));
      CHECK_THAT(verdict.reason, Catch::Contains("torque limit of joint 2 at contact 0"));
    }
  }
}

TEST_CASE("The great-circle apex of a turn is the apex of graspd's gravity arc", "[planner][held_forces]") {
  // A turn of 50° about a level axis: gravity in {H} sweeps a great circle.
  const Eigen::Matrix3d from = Eigen::AngleAxisd(0.3, Vector3(0.2, 1.0, 0.0).normalized()).toRotationMatrix();
  const Eigen::Matrix3d to = Eigen::AngleAxisd(50.0 * graspd::online::kRadiansPerDegree, Vector3(1.0, 0.0, 0.0)).toRotationMatrix() * from;
  const Vector3 a = from.transpose() * kDown, b = to.transpose() * kDown;
  CHECK((graspd::planner::gravityArcApex(a, b) - graspd::sequencer::gravityArcApex(from, to, kDown)).norm() < 1e-12);
  // …and for a quarter turn the apex lies at |g| / cos 45° along the bisector.
  const Vector3 apex = graspd::planner::gravityArcApex(Vector3(9.81, 0, 0), Vector3(0, 9.81, 0));
  CHECK((apex - Vector3(1, 1, 0).normalized() * 9.81 / std::cos(M_PI / 4)).norm() < 1e-12);
}

TEST_CASE("A search whose robust postures all need more torque than the margin allows names joint_torques", "[planner][held_forces]") {
  std::string text = R"(
hand: HAND
object: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, pose: {position: [0.55, 0.0, 0.25], orientation: [0.7071067811865476, 0.7071067811865476, 0, 0]}}
friction: 0.3
uncertainty: {joint_error_deg: 1.5, deviation_radius: 0.002}
task: {mass: 0.1, gravity: [0, -9.81, 0], rotation_axis: [0, 0, 1], rotation_deg: [0], center_of_mass_uncertainty: 0.01, grasp_force: 20, torque_margin: 0.02}
optimizer: {seed: 1, rounds: 1}
workspace: {center: [0, 0, 0.3], radius: 0.9}
)";
  text.replace(text.find("HAND"), 4, graspd::testing::configPath("hands/dlr_hit2.yaml"));
  const auto request = graspd::config::parsePlanRequestText(text, "test", ".");
  REQUIRE(request.settings.problem.held_forces);
  // 2 % of each limit: 0.01 N·m at a distal flexion, which a 1 N squeeze 10 mm from it needs.
  CHECK(request.settings.problem.held_forces->torque_limits[2] == Approx(0.02 * 0.5).epsilon(1e-15));
  const auto plan = graspd::config::planRequest(request);
  INFO(plan.result.failure);
  CHECK_FALSE(plan.result.feasible);
  REQUIRE(plan.result.failed);
  CHECK(*plan.result.failed == graspd::planner::ConstraintFamily::JointTorques);
  CHECK_THAT(plan.result.failure, Catch::StartsWith("no robust posture holds the task within the joint torque limits") &&
                                      Catch::Contains("in the hold"));
  // What was reached is robust: only the torques fail.
  CHECK(plan.result.robust);
  REQUIRE(plan.result.final().held);
  CHECK_FALSE(plan.result.final().held->held);
}

TEST_CASE("The force check's, the links' and the fingertip sphere's request keys are refused by name", "[planner][held_forces][config]") {
  const std::string base = "hand: " + graspd::testing::configPath("hands/dlr_hit2.yaml") + R"(
object: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, pose: {position: [0.55, 0.0, 0.25]}}
friction: 0.3
workspace: {center: [0, 0, 0.3], radius: 0.9}
)";
  const std::string task = "task: {mass: 0.1, gravity: [0, -9.81, 0], rotation_axis: [0, 0, 1], rotation_deg: [0], grasp_force: 20";
  const struct {
    std::string extra;
    const char* key;
  } bad[] = {
      {task + ", torque_margin: 0}\n", "task.torque_margin"},
      {task + ", torque_margin: 1.5}\n", "task.torque_margin"},
      {task + ", torque_margin: .nan}\n", "task.torque_margin"},
      {task + ", torque_margin: much}\n", "task.torque_margin"},
      {task + ", contact_uncertainty: 0.001}\n", "task.contact_uncertainty"},  // without torque_margin
      {task + ", torque_margin: 0.9, contact_uncertainty: -0.001}\n", "task.contact_uncertainty"},
      {task + ", torque_margin: 0.9, contact_uncertainty: 0.5}\n", "task.contact_uncertainty"},
      {"links: {clearance: -0.001}\n", "links.clearance"},
      {"links: {clearance: 0.05}\n", "links.clearance"},
      {"links: {gap: 0.001}\n", "links"},
      {"fingertips: {contact_radius: 0.003}\n", "fingertips.contact_radius"},  // without the pad's bound
      {"fingertips: {pad_tilt_max_deg: 60, contact_radius: -0.003}\n", "fingertips.contact_radius"},
      {"fingertips: {pad_tilt_max_deg: 60, contact_radius: 0.1}\n", "fingertips.contact_radius"},
  };
  for (const auto& b : bad) {
    CAPTURE(b.extra);
    CHECK_THROWS_WITH(graspd::config::parsePlanRequestText(base + b.extra, "test", "."), Catch::Contains(b.key));
  }
  const auto good = graspd::config::parsePlanRequestText(
      base + task + ", torque_margin: 0.9, contact_uncertainty: 0.001}\nlinks: {clearance: 0.002}\n"
                    "fingertips: {pad_tilt_max_deg: 60, contact_radius: 0.003}\n", "test", ".");
  REQUIRE(good.settings.problem.held_forces);
  CHECK(good.settings.problem.held_forces->contact_uncertainty == 0.001);
  CHECK(good.settings.problem.held_forces->torque_limits.size() == 15);
  CHECK(good.settings.problem.solid_clearance == 0.002);
  REQUIRE(good.settings.problem.pad_tilt);
  CHECK(good.settings.problem.pad_tilt->contact_radius == 0.003);
}
