// graspd's DDS messages against graspd's own types: a request file sent as a goal is the same
// request graspd validates; what the IDL cannot say is refused by its field; a supplied plan is
// placed in the object frame by its own algebra and checked against the hand's kinematics; the
// force margins and the status's {W} points are the values derived by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "config/daemon_config.hpp"
#include "config/document_file.hpp"
#include "config/plan_request.hpp"
#include "dds/goal_message.hpp"
#include "dds/plan_message.hpp"
#include "dds/status_message.hpp"
#include "planner_online/hand_posture.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

namespace {

using graspd::testing::configPath;
using Catch::Matchers::Contains;

const graspd::config::DaemonConfig& daemonConfig() {
  static const graspd::config::DaemonConfig c = graspd::config::loadDaemonConfig(configPath("sim/graspd.yaml"));
  return c;
}

// The message of the InvalidInput that f throws (fails when it throws nothing).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const graspd::online::InvalidInput& e) {
    return e.what();
  }
  FAIL("nothing was refused");
  return "";
}

graspd::GraspGoal seedGoal() {
  const std::string file = configPath("scenarios/seed_cylinder_task.yaml");
  return graspd::dds::graspGoal(graspd::config::readDocumentFile(file), "seed").goal;
}

graspd::config::PlanRequest parsedGoal(const graspd::GraspGoal& goal) {
  const auto& c = daemonConfig();
  return graspd::config::parsePlanRequest(graspd::dds::requestDocument(goal, c.hand_path, c.limits), "/");
}

}  // namespace

TEST_CASE("The seed's request sent as a goal is the request graspd plans, number for number") {
  const graspd::config::PlanRequest direct = graspd::config::readPlanRequest(configPath("scenarios/seed_cylinder_task.yaml"));
  const graspd::config::PlanRequest via = parsedGoal(seedGoal());
  CHECK(via.object.shape() == "cylinder");
  CHECK(via.object.pose.matrix() == direct.object.pose.matrix());
  CHECK(graspd::config::dimensionsJson(via.object.dimensions) == graspd::config::dimensionsJson(direct.object.dimensions));
  CHECK(via.settings.problem.wrench.friction == direct.settings.problem.wrench.friction);
  CHECK(via.joint_error == direct.joint_error);
  CHECK(via.settings.problem.deviation_radius == direct.settings.problem.deviation_radius);
  CHECK(via.deviation_source == graspd::config::DeviationSource::Given);
  REQUIRE(via.task);
  CHECK(via.task->mass == direct.task->mass);
  CHECK(via.task->center_of_mass_uncertainty == direct.task->center_of_mass_uncertainty);
  CHECK(via.task->set.grasp_force == direct.task->set.grasp_force);
  CHECK(via.task->set.padding == direct.task->set.padding);
  REQUIRE(via.task->gravity.size() == 4);
  // The states, derived by hand: gravity (0, −9.81, 0) in {O} turned about z by 0°, 30°, 60°, 90°
  // has the object see it at −9.81·(−sin θ, cos θ, 0) or its inverse; either way |g| and z stay.
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(via.task->gravity[k].isApprox(direct.task->gravity[k], 1e-15));
    CHECK(via.task->gravity[k].norm() == Approx(9.81).epsilon(1e-12));
    CHECK(via.task->gravity[k].z() == Approx(0.0).margin(1e-12));
  }
  CHECK(std::abs(via.task->gravity[1].normalized().dot(via.task->gravity[0].normalized())) == Approx(std::cos(M_PI / 6)));
  CHECK(via.task->set.wrenches == direct.task->set.wrenches);  // bit for bit: the same plan
  // The goal carries graspd's workspace, not the file's: a goal cannot move the limits.
  CHECK(via.workspace_center == daemonConfig().limits.workspace_center);
}

TEST_CASE("A goal the IDL cannot express is refused by its IDL field before graspd sees it") {
  const auto& c = daemonConfig();
  auto document = [&](const graspd::GraspGoal& g) { return graspd::dds::requestDocument(g, c.hand_path, c.limits); };
  graspd::GraspGoal g = seedGoal();
  g.object_spec().shape(static_cast<graspd::ObjectShape>(7));
  CHECK_THAT(refusal([&] { document(g); }), Contains("object_spec.shape") && Contains("unknown shape 7"));
  g = seedGoal();
  g.object_spec().dimensions({0.02});
  CHECK_THAT(refusal([&] { document(g); }), Contains("object_spec.dimensions") && Contains("expected 2 values"));
  g = seedGoal();
  g.object_spec().pose().position().y(std::numeric_limits<double>::quiet_NaN());
  CHECK_THAT(refusal([&] { document(g); }), Contains("object_spec.pose.position.y"));
  g = seedGoal();
  g.task().form(static_cast<graspd::TaskForm>(5));
  CHECK_THAT(refusal([&] { document(g); }), Contains("task.form"));
  g = seedGoal();
  g.task().rotation_angles()[1] = std::numeric_limits<double>::infinity();
  CHECK_THAT(refusal([&] { document(g); }), Contains("task.rotation_angles[1]"));
  // What the IDL can say but the planner refuses, the planner's validation names.
  g = seedGoal();
  g.object_spec().dimensions({-0.02, 0.13});
  CHECK_THAT(refusal([&] { parsedGoal(g); }), Contains("object.dimensions.radius"));
}

TEST_CASE("graspctl goal refuses request keys a GraspGoal has no field for, unless they hold graspd's value") {
  auto goal_of = [](const std::string& yaml) {
    return graspd::dds::graspGoal(graspd::config::parseYaml(yaml, "test"), "g");
  };
  const std::string base = "object: {shape: sphere, dimensions: {radius: 0.03}}\nfriction: 0.5\n";
  CHECK(goal_of(base + "cone_edges: 8\noptimizer: {seed: 1}\n").notes.empty());
  CHECK_THAT(refusal([&] { goal_of(base + "cone_edges: 6\n"); }), Contains("cone_edges") && Contains("graspd plans with 8"));
  CHECK_THAT(refusal([&] { goal_of(base + "optimizer: {starts: 4}\n"); }), Contains("optimizer.starts"));
  CHECK_THAT(refusal([&] { goal_of(base + "weights: {fingers: {thumb: 2}}\n"); }), Contains("weights.fingers"));
  const auto noted = goal_of(base + "workspace: {center: [0, 0, 0], radius: 2}\n");
  REQUIRE(noted.notes.size() == 1);
  CHECK_THAT(noted.notes[0], Contains("limits.workspace"));
  const graspd::GraspGoal g = noted.goal;
  CHECK(g.task().form() == graspd::TASK_NONE);
  CHECK(g.object_spec().mass() == 0.0);  // left to graspd's objects library
  CHECK(g.object_spec().pose().orientation().w() == 1.0);
}

TEST_CASE("graspd's intake bounds a goal by the configured limits and by what any force could hold") {
  graspd::config::DaemonConfig c = daemonConfig();
  const graspd::GraspGoal seed = seedGoal();
  auto intake = [&](const graspd::GraspGoal& g) { return graspd::service::parseGoal(graspd::dds::goalRequest(g, c), c); };
  CHECK(intake(seed).mass == 0.1);
  graspd::GraspGoal g = seed;
  g.object_spec().mass(1.5);
  CHECK_THAT(refusal([&] { intake(g); }), Contains("task.mass") && Contains("limits.object_mass"));
  g = seed;
  g.object_spec().dimensions({0.2, 0.5});  // bounding radius √(0.2² + 0.25²) = 0.32 m > 0.15 m
  CHECK_THAT(refusal([&] { intake(g); }), Contains("object.dimensions") && Contains("0.32 m"));
  g = seed;
  g.friction(2.0);
  CHECK_THAT(refusal([&] { intake(g); }), Contains("friction") && Contains("limits.friction"));
  // 5 fingertips × 0.1 N × √(1 + 0.3²) = 0.522 N < 0.1 kg · 9.81 m/s² = 0.981 N: no force holds it.
  c.limits.fingertip_force = 0.1;
  CHECK_THAT(refusal([&] { intake(seed); }), Contains("task.mass") && Contains("0.981 N"));
  // At 0.2 N the bound is 1.044 N ≥ 0.981 N: the intake lets the planner decide — once F_G is
  // within what the five fingertips can give together (5 × 0.2 N = 1 N; the seed asks 20 N).
  c.limits.fingertip_force = 0.2;
  CHECK_THAT(refusal([&] { intake(seed); }), Contains("task.grasp_force") && Contains("5 fingertips × 0.2 N"));
  g = seed;
  g.task().grasp_force(1.0);
  CHECK(intake(g).mass == 0.1);
  // F_G = 0.9 N: 0.9 × 1.044 = 0.940 N < 0.981 N.
  c.limits.fingertip_force = 10.0;
  g = seed;
  g.task().grasp_force(0.9);
  CHECK_THAT(refusal([&] { intake(g); }), Contains("task.grasp_force"));
}

TEST_CASE("graspd's table (limits.workspace.table_height) shapes every goal's plan, and an object below it is refused", "[table]") {
  graspd::config::DaemonConfig c = daemonConfig();
  const graspd::GraspGoal seed = seedGoal();  // the lying cylinder, centre 0.25 m, radius 2.25 cm
  auto intake = [&](const graspd::GraspGoal& g) { return graspd::service::parseGoal(graspd::dds::goalRequest(g, c), c); };
  CHECK_FALSE(intake(seed).request->settings.problem.support);  // no table configured: none
  c.limits.table_height = 0.2275;
  c.limits.table_clearance = 0.004;
  const auto goal = intake(seed);
  REQUIRE(goal.request->settings.problem.support);
  const auto& plane = *goal.request->settings.problem.support;
  // The object's own frame: its lowest point (the cylinder's side, straight down in {W}) is on
  // the table, n·x − offset = 0 there; the top of the cylinder is 4.5 cm above.
  const Eigen::Isometry3d& pose = goal.request->object.pose;
  const Eigen::Vector3d bottom = pose.inverse() * Eigen::Vector3d(0.55, 0.0, 0.2275);
  CHECK(plane.normal.dot(bottom) - plane.offset == Approx(0.0).margin(1e-9));
  CHECK(plane.clearance == 0.004);
  c.limits.table_height = 0.24;  // 12.5 mm into the cylinder
  CHECK_THAT(refusal([&] { intake(seed); }), Contains("limits.workspace.table_height") && Contains("12.5 mm below the table"));
}

TEST_CASE("graspd's pad tilt (limits.pad_tilt_max_deg) bounds every goal's plan that names none", "[pad_tilt]") {
  graspd::config::DaemonConfig c = daemonConfig();
  const graspd::GraspGoal seed = seedGoal();
  auto intake = [&](const graspd::GraspGoal& g) { return graspd::service::parseGoal(graspd::dds::goalRequest(g, c), c); };
  CHECK_FALSE(intake(seed).request->settings.problem.pad_tilt);  // none configured: any tilt
  c.limits.pad_tilt_max = M_PI / 2;
  const auto goal = intake(seed);
  REQUIRE(goal.request->settings.problem.pad_tilt);
  CHECK(goal.request->settings.problem.pad_tilt->max_tilt == M_PI / 2);
  CHECK(goal.request->settings.problem.pad_tilt->probe_depth == graspd::planner::PadTilt{}.probe_depth);
  CHECK(goal.request->settings.problem.pad_tilt->contact_radius == 0.0);  // the tip points…
  c.limits.fingertip_contact_radius = 0.003;
  CHECK(intake(seed).request->settings.problem.pad_tilt->contact_radius == 0.003);  // …or the lab's spheres
}

// The expected limits from the hand file's joints as written (1, 1 and 0.5 N·m, every finger).
TEST_CASE("graspd's force check (limits.plan_held_forces) asks every goal's plan with a task to hold it within the torque margin", "[held_forces]") {
  graspd::config::DaemonConfig c = daemonConfig();
  graspd::GraspGoal seed = seedGoal();
  auto intake = [&](const graspd::GraspGoal& g) { return graspd::service::parseGoal(graspd::dds::goalRequest(g, c), c); };
  CHECK_FALSE(intake(seed).request->settings.problem.held_forces);  // off: the seed's plan
  c.limits.plan_held_forces = true;
  c.limits.torque_margin = 0.8;
  c.uncertainty.contact_uncertainty = 0.002;
  const auto goal = intake(seed);
  REQUIRE(goal.request->settings.problem.held_forces);
  const graspd::planner::HeldForces& held = *goal.request->settings.problem.held_forces;
  REQUIRE(held.torque_limits.size() == 15);
  for (std::size_t j = 0; j < 15; ++j) CHECK(held.torque_limits[j] == Approx(0.8 * (j % 3 == 2 ? 0.5 : 1.0)).epsilon(1e-15));
  CHECK(held.contact_uncertainty == 0.002);
  CHECK(held.mass == Approx(0.1).epsilon(1e-15));
  CHECK(held.gravity.size() == 4);  // the seed's four task states
  CHECK(held.center_of_mass_uncertainty == Approx(0.03).epsilon(1e-15));  // the task's own box…
  seed.uncertainty().center_of_mass_given(true);
  seed.uncertainty().center_of_mass_uncertainty(0.02);
  CHECK(intake(seed).request->settings.problem.held_forces->center_of_mass_uncertainty == Approx(0.02).epsilon(1e-15));  // …or the goal's
}

TEST_CASE("A supplied plan is placed in the object frame by its world poses and checked against the fingertips") {
  const graspd::online::HandModel& hand = daemonConfig().hand.model;
  // A posture chosen directly in {O} (joints mid-range, a wrist off the object), with the
  // object turned and moved in {W}; the message carries only its world picture.
  Eigen::VectorXd v(hand.jointCount() + 6);
  for (int f = 0; f < hand.fingerCount(); ++f)
    for (int k = 0; k < hand.lower[f].size(); ++k)
      v[hand.jointOffset(f) + k] = 0.5 * (hand.lower[f][k] + hand.upper[f][k]);
  v.tail(6) << 0.03, -0.12, 0.02, 0.4, -1.1, 0.7;
  graspd::online::HandPosture posture(hand);
  posture.update(v);
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  object.translation() << 0.5, -0.1, 0.3;
  Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
  hand_in_object.linear() = Eigen::AngleAxisd(v.tail<3>().norm(), v.tail<3>().normalized()).toRotationMatrix();
  hand_in_object.translation() = v.segment<3>(hand.jointCount());
  const Eigen::Isometry3d wrist = object * hand_in_object;

  graspd::GraspPlan m;
  m.feasible(true);
  m.joint_angles(std::vector<double>(v.data(), v.data() + hand.jointCount()));
  const Eigen::Quaterniond q(wrist.linear());
  m.wrist_pose().position().x(wrist.translation().x());
  m.wrist_pose().position().y(wrist.translation().y());
  m.wrist_pose().position().z(wrist.translation().z());
  m.wrist_pose().orientation().w(q.w());
  m.wrist_pose().orientation().x(q.x());
  m.wrist_pose().orientation().y(q.y());
  m.wrist_pose().orientation().z(q.z());
  for (int f = 0; f < hand.fingerCount(); ++f) {
    graspd::PlannedContact c;
    c.finger(hand.finger_names[f]);
    const Eigen::Vector3d p = object * posture.tip(f);
    c.position().x(p.x());
    c.position().y(p.y());
    c.position().z(p.z());
    c.normal().z(1.0);
    m.contacts().push_back(c);
  }
  const auto planned = graspd::dds::plannedGrasp(m, hand, object);
  CHECK(planned->result.feasible);
  CHECK(planned->result.final().posture.isApprox(v, 1e-12));  // the frame algebra recovers v
  CHECK(planned->wrist_in_world.isApprox(wrist, 1e-12));

  graspd::GraspPlan bad = m;
  bad.contacts()[2].position().x(bad.contacts()[2].position().x() + 3e-3);
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }),
             Contains("options.plan.contacts[2].position") && Contains("3.0"));
  // The same world picture for an object 1 cm further along x of {W}: the fingertips stay where
  // they are in {W}, and the wrist in {O} is 1 cm back along R_Oᵀ x — t' = t − R_Oᵀ (0.01, 0, 0).
  Eigen::Isometry3d moved = object;
  moved.translation().x() += 0.01;
  const auto shifted = graspd::dds::plannedGrasp(m, hand, moved);
  const Eigen::Vector3d t_expected =
      v.segment<3>(hand.jointCount()) - object.linear().transpose() * Eigen::Vector3d(0.01, 0, 0);
  CHECK(shifted->result.final().posture.segment<3>(hand.jointCount()).isApprox(t_expected, 1e-12));
  CHECK(shifted->result.final().posture.tail<3>().isApprox(v.tail<3>(), 1e-12));
  bad = m;
  bad.joint_angles()[4] = hand.upper[1][1] + 0.01;
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }), Contains("options.plan.joint_angles[4]"));
  bad = m;
  bad.wrist_pose().orientation().w(2.0);
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }), Contains("options.plan.wrist_pose.orientation"));
  bad = m;
  bad.contacts()[0].finger("index");
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }), Contains("options.plan.contacts[0].finger"));
  bad = m;
  bad.feasible(false);
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }), Contains("options.plan.feasible"));

  // A plan on 3 mm contact spheres (planner/fingertip_contact.hpp): each contact where its sphere
  // meets a surface of the message's normal, the centre r behind the tip along the pad's normal
  // (here from the hand file's pad normal turned by the fingertip frame's two points).
  constexpr double kRadius = 0.003;
  graspd::GraspPlan spheres = m;
  spheres.contact_radius(kRadius);
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const graspd::online::FingerModel& finger = hand.fingers[static_cast<std::size_t>(f)];
    REQUIRE(finger.pad_normal.norm() == Approx(1.0));
    const int last = static_cast<int>(finger.rows.size()) - 1;
    const Eigen::Vector3d pad = posture.linkPoint(f, last, finger.tip + finger.pad_normal) - posture.linkPoint(f, last, finger.tip);
    const Eigen::Vector3d contact = object * (posture.tip(f) - kRadius * pad) + kRadius * Eigen::Vector3d::UnitZ();
    spheres.contacts()[static_cast<std::size_t>(f)].position().x(contact.x());
    spheres.contacts()[static_cast<std::size_t>(f)].position().y(contact.y());
    spheres.contacts()[static_cast<std::size_t>(f)].position().z(contact.z());
  }
  CHECK(graspd::dds::plannedGrasp(spheres, hand, object)->contact_radius == kRadius);
  // A contact 3 mm off its sphere, and radii out of range: refused by name.
  bad = spheres;
  bad.contacts()[1].position().y(bad.contacts()[1].position().y() - 3e-3);
  CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }),
             Contains("options.plan.contacts[1].position") && Contains("3.0") && Contains("contact sphere"));
  for (const double radius : {-1e-4, 0.021, std::nan("")}) {
    bad = spheres;
    bad.contact_radius(radius);
    CAPTURE(radius);
    CHECK_THAT(refusal([&] { graspd::dds::plannedGrasp(bad, hand, object); }), Contains("options.plan.contact_radius"));
  }
  // The planner's answer carries its sphere.
  graspd::worker::PlanAnswer answer;
  answer.plan = *graspd::dds::plannedGrasp(spheres, hand, object);
  CHECK(graspd::dds::planMessage("g", answer, hand).contact_radius() == kRadius);
}

TEST_CASE("A force solution's margin is how far inside its reduced cone, its torques in joint order") {
  const graspd::online::HandModel& hand = daemonConfig().hand.model;
  graspd::worker::ForceAnswer a;
  a.applied = true;
  a.reduced_friction = 0.3;
  const Eigen::Vector3d n(0, 0, 1);
  // On the cone (|f_t| = μ′ f_n), along the normal, and outside by 0.2 N (|f_t| = 0.5, μ′ f_n = 0.3).
  a.forces = {{0.3, 0.0, 1.0}, {0.0, 0.0, 2.0}, {0.4, 0.3, 1.0}};
  a.normals = {n, n, n};
  a.points = {{0.01, 0, 0}, {0.02, 0, 0}, {0.03, 0, 0}};
  a.torques = {Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9)};
  a.contact_time_ns = 123;
  const graspd::GraspForces m = graspd::dds::forcesMessage("g", 2, a, hand);
  REQUIRE(m.contacts().size() == 3);
  CHECK(m.contacts()[0].margin() == Approx(0.0).margin(1e-15));
  CHECK(m.contacts()[1].margin() == Approx(0.6));
  CHECK(m.contacts()[2].margin() == Approx(-0.2));
  CHECK(m.contacts()[1].finger() == "index");
  CHECK(m.joint_torques() == std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9});
  CHECK(m.task_state() == 2);
  CHECK(m.contact_stamp_ns() == 123);
  CHECK(graspd::dds::normalForces(a, 5) == std::vector<double>{1.0, 2.0, 1.0, 0.0, 0.0});
  a.applied = false;
  CHECK(graspd::dds::normalForces(a, 5) == std::vector<double>(5, 0.0));
}

TEST_CASE("The status places each tactile point in the world by the arm's measured pose") {
  const graspd::online::HandModel& hand = daemonConfig().hand.model;
  graspd::control::LoopSnapshot loop{};
  loop.finger_count = hand.fingerCount();
  loop.joint_count = hand.jointCount();
  loop.time_ns = 42;
  // {H} at (1, 2, 3) turned 90° about z: x_H maps to y_W.
  loop.arm.pose.position = {1.0, 2.0, 3.0};
  loop.arm.pose.orientation = {std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  loop.fingers[1].contact = true;
  loop.fingers[1].point_valid = true;
  loop.fingers[1].point = {0.1, 0.0, 0.0};
  loop.joint_position[14] = 0.7;
  graspd::service::ServiceStatus s;
  s.state = graspd::sequencer::GraspState::Holding;
  s.goal_id = "g";
  s.wake_latency.p99_ns = 1500;
  const graspd::GraspStatus m = graspd::dds::statusMessage(s, loop, hand, {0.0, 2.5}, {"bad", "friction: …", 3});
  REQUIRE(m.fingers().size() == 5);
  CHECK(m.fingers()[1].contact());
  CHECK(m.fingers()[1].contact_point().x() == Approx(1.0));
  CHECK(m.fingers()[1].contact_point().y() == Approx(2.1));
  CHECK(m.fingers()[1].contact_point().z() == Approx(3.0));
  CHECK(m.fingers()[1].normal_force() == 2.5);
  CHECK_FALSE(m.fingers()[0].point_valid());
  CHECK(m.joint_angles().size() == 15);
  CHECK(m.joint_angles()[14] == 0.7);
  CHECK(m.state() == "HOLDING");
  CHECK(m.outcome() == "none");
  CHECK(m.refused_id() == "bad");
  CHECK(m.refusals() == 3);
  CHECK(m.loop().wake_latency_p99() == Approx(1.5e-6));
  CHECK(m.stamp_ns() == 42);
}
