// The tactile pad faces its contact (posture_problem.hpp, PadTilt; `fingertips.pad_tilt_max_deg`
// of a plan request): the pad's normal from the fingertip cloud against a cap whose normal is
// known; the constraint rows against the tilt measured another way (the pad normal turned by
// the fingertip frame, on a flat face where the probe's signed distance is d·cos(tilt)), with
// the Jacobian of central differences; a plan asked for it keeps every pad within the bound
// (the exact angle of the plan's output), where the same plan without it does not; and the
// request key refused by name.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "config/document_file.hpp"
#include "config/hand_config.hpp"
#include "config/plan_file.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "planner/posture_problem.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

using namespace graspd::planner;
using graspd::online::kDegreesPerRadian;
using graspd::testing::configPath;

namespace {

// Nodes on a sphere of radius 8 mm about `centre`, a symmetric grid of polar angles and
// azimuths about `apex_direction`: the pad normal at the apex is the apex direction itself.
graspd::online::FingertipCloud sphericalCap(const Vector3& centre, const Vector3& apex_direction) {
  const Eigen::Quaterniond to_apex = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), apex_direction);
  std::vector<Vector3> nodes{centre + 0.008 * apex_direction};
  for (int ring = 1; ring <= 10; ++ring)
    for (int k = 0; k < 12; ++k) {
      const double polar = ring * 0.08, azimuth = k * M_PI / 6;
      const Vector3 local(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
      nodes.push_back(centre + 0.008 * (to_apex * local));
    }
  graspd::online::FingertipCloud cloud;
  cloud.nodes.resize(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) cloud.nodes.col(static_cast<Eigen::Index>(k)) = nodes[k];
  return cloud;
}

// The pad normal of finger f at posture p, in {O}: the fingertip frame's rotation applied to it.
Vector3 padNormalInObject(const HandPosture& p, int f) {
  const FingerModel& finger = p.hand().fingers[static_cast<std::size_t>(f)];
  const int last = static_cast<int>(finger.rows.size()) - 1;
  return (p.linkPoint(f, last, finger.tip + finger.pad_normal) - p.linkPoint(f, last, finger.tip)).normalized();
}

// The seed's upright cylinder with a grippier pad and 2 mm deviation: at the seed's μ = 0.3 and
// 4 mm no posture with every pad within 75° keeps D′ > 0 (the best −0.048 in 60 s), within 90°
// one takes 47 s to find.
const std::string kUprightSeed = R"(
hand: HAND
object: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, pose: {position: [0.55, 0.0, 0.25]}}
friction: 0.5
uncertainty: {joint_error_deg: 1.5, deviation_radius: 0.002}
weights: {compatibility: 1.0, d_prime: 0.0}
optimizer: {seed: 1}
workspace: {center: [0, 0, 0.3], radius: 0.9}
)";

std::string request(const std::string& hand_file, const std::string& extra) {
  std::string text = kUprightSeed;
  text.replace(text.find("HAND"), 4, configPath(hand_file));
  return text + extra;
}

}  // namespace

TEST_CASE("The pad's normal is the least principal axis of the nodes about the tip, turned out of the pad", "[planner][pad_tilt]") {
  const Vector3 apex = Vector3(1.0, -2.0, 0.5).normalized();
  const Vector3 centre(0.001, 0.002, -0.003);
  const auto cloud = sphericalCap(centre, apex);
  // At the apex: the cap's own normal, whichever way the grid is turned.
  const Vector3 n = graspd::online::padNormalAt(cloud, centre + 0.008 * apex);
  CHECK((n - apex).norm() < 1e-9);
  // A tip off the pad (no 3 nodes within 3 mm): unknown.
  CHECK(graspd::online::padNormalAt(cloud, centre + 0.02 * apex).isZero());
  // The DLR/HIT II's synthetic pad: unit, and the hand file's fingers all carry it.
  const auto hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  for (const FingerModel& finger : hand.model.fingers) CHECK(finger.pad_normal.norm() == Approx(1.0).margin(1e-12));
  const auto bare = graspd::config::loadHandConfig(configPath("hands/generic_three_finger.yaml"));
  for (const FingerModel& finger : bare.model.fingers) CHECK(finger.pad_normal.isZero());
}

TEST_CASE("The pad-tilt rows are d·(cos of the bound − cos of the tilt) on a flat face, with the Jacobian of central differences", "[planner][pad_tilt]") {
  const HandModel hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  // A slab whose top face z = 0.05 is the nearest face to every probe point used here.
  const auto slab = makeBox(Vector3(1.0, 1.0, 0.05));
  PostureProblemSettings settings;
  settings.wrench.friction = 0.3;
  settings.wrench.torque_scale = 0.1;
  settings.pad_tilt = PadTilt{};
  settings.pad_tilt->max_tilt = 50.0 / kDegreesPerRadian;
  PostureProblem problem(HandPosture(hand), *slab, settings);
  PostureProblemSettings plain = settings;
  plain.pad_tilt.reset();
  const int solids = PostureProblem(HandPosture(hand), *slab, plain).penetrationCount();
  REQUIRE(problem.penetrationCount() == solids + hand.fingerCount());
  CHECK_THAT(problem.solidName(solids + 3), Catch::StartsWith("ring pad's probe") && Catch::Contains("50°"));

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd lower, upper;
  problem.bounds(0.2, lower, upper);
  const double d = settings.pad_tilt->probe_depth;
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::VectorXd v(problem.variableCount());
    for (int k = 0; k < v.size(); ++k) v[k] = lower[k] + (upper[k] - lower[k]) * u(rng);
    const int f = trial % hand.fingerCount();
    // Slide the wrist so finger f's tip sits on the top face (the tip moves with t one to one).
    HandPosture& p = problem.posture();
    p.update(v);
    v.segment<3>(p.wristIndex()) += Vector3(0.0, 0.0, 0.05) - p.tip(f);
    p.update(v);
    REQUIRE(p.tip(f).z() == Approx(0.05).margin(1e-12));
    // The tilt another way: the pad normal against the face's inward normal −z.
    const double cos_tilt = -padNormalInObject(p, f).z();
    Eigen::VectorXd r;
    Eigen::MatrixXd jac;
    problem.penetrationResiduals(v, r, &jac);
    CAPTURE(trial, f, std::acos(cos_tilt) * kDegreesPerRadian);
    CHECK(r[solids + f] == Approx(d * (std::cos(settings.pad_tilt->max_tilt) - cos_tilt)).margin(1e-12));
    for (int k = 0; k < v.size(); ++k) {
      Eigen::VectorXd plus = v, minus = v, rp, rm;
      plus[k] += 1e-7;
      minus[k] -= 1e-7;
      problem.penetrationResiduals(plus, rp, nullptr);
      problem.penetrationResiduals(minus, rm, nullptr);
      for (int row = solids; row < r.size(); ++row) {
        CAPTURE(k, row);
        CHECK(jac(row, k) == Approx((rp[row] - rm[row]) / 2e-7).margin(1e-6));
      }
    }
  }
}

TEST_CASE("A plan asked for fingertips.pad_tilt_max_deg keeps every pad within it, and the key is refused by name", "[planner][pad_tilt]") {
  const auto free_request = graspd::config::parsePlanRequestText(request("hands/dlr_hit2.yaml", ""), "test", ".");
  const auto bound_request =
      graspd::config::parsePlanRequestText(request("hands/dlr_hit2.yaml", "fingertips: {pad_tilt_max_deg: 60}\n"), "test", ".");
  REQUIRE(bound_request.settings.problem.pad_tilt);
  CHECK(bound_request.settings.problem.pad_tilt->max_tilt == Approx(M_PI / 3).epsilon(1e-15));
  CHECK_FALSE(free_request.settings.problem.pad_tilt);
  const auto free_plan = graspd::config::planRequest(free_request);
  const auto bound_plan = graspd::config::planRequest(bound_request);
  REQUIRE(free_plan.result.feasible);
  REQUIRE(bound_plan.result.feasible);
  // The bound on the exact angle: the probe's signed distance on the cylinder (R = 22.5 mm)
  // differs from d·cos(tilt) by at most d²/(2R) = 0.022 mm for d = 1 mm, so cos(tilt) by 0.022
  // and the tilt by 0.022 / sin 60° = 1.5° at the bound.
  double free_worst = 0.0;
  REQUIRE(bound_plan.pad_tilt.size() == 5);
  for (std::size_t f = 0; f < bound_plan.pad_tilt.size(); ++f) {
    CAPTURE(f, free_plan.pad_tilt[f] * kDegreesPerRadian, bound_plan.pad_tilt[f] * kDegreesPerRadian);
    CHECK(bound_plan.pad_tilt[f] * kDegreesPerRadian <= 60.0 + 1.5);
    free_worst = std::max(free_worst, free_plan.pad_tilt[f] * kDegreesPerRadian);
  }
  // The bound shaped the plan: without it a pad is turned past 90°, the finger touching with
  // the back of its tip (121° measured).
  CHECK(free_worst > 90.0);

  using graspd::config::parsePlanRequestText;
  for (const char* bad : {"fingertips: {pad_tilt_max_deg: 0}\n", "fingertips: {pad_tilt_max_deg: -5}\n",
                          "fingertips: {pad_tilt_max_deg: 181}\n", "fingertips: {pad_tilt_max_deg: .nan}\n",
                          "fingertips: {pad_tilt_max_deg: wide}\n"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parsePlanRequestText(request("hands/dlr_hit2.yaml", bad), "test", "."),
                      Catch::Contains("fingertips.pad_tilt_max_deg"));
  }
  CHECK_THROWS_WITH(parsePlanRequestText(request("hands/dlr_hit2.yaml", "fingertips: {pad_tilt: 30}\n"), "test", "."),
                    Catch::Contains("fingertips") && Catch::Contains("pad_tilt"));
  CHECK_THROWS_WITH(parsePlanRequestText(request("hands/generic_three_finger.yaml", "fingertips: {pad_tilt_max_deg: 60}\n"), "test", "."),
                    Catch::Contains("fingertips.pad_tilt_max_deg") && Catch::Contains("fingertip_cloud"));
}

// config/scenarios/seed_cylinder_lift.yaml: the seed's lying cylinder planned as both worlds'
// fingertips can make it. Its stored plan (test_reference_plans.cpp checks the planner makes it
// again, bit for bit), checked at its posture from the forward kinematics, not from the plan's
// own report: every pad within 70° of the inward normal (+1.4°, the probe's d²/(2R) at 70°:
// 0.022 / sin 70°); every fingertip's contact sphere (mock_world.yaml's physics.contact_radius,
// 3 mm, centred behind the pad as fingertip_sphere.hpp puts it) 2 mm above the table; every link
// capsule 2 mm off the cylinder, sampled every 0.3 mm or less along it (a sample is never nearer
// than the capsule's nearest point; between samples that point can be nearer by at most
// (0.15 mm)²/(2 · 22.5 mm) < 1e-6 m on this cylinder); the contacts away from the end caps' rims.
TEST_CASE("The seed's cylinder plans off its table with its contact spheres on faces, its pads facing and its links clear", "[planner][pad_tilt]") {
  const auto request = graspd::config::readPlanRequest(configPath("scenarios/seed_cylinder_lift.yaml"));
  REQUIRE(request.settings.problem.pad_tilt);
  REQUIRE(request.settings.problem.support);
  const auto plan = graspd::config::plannedGraspFromFile(
      graspd::config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/seed_cylinder_lift.plan.json"),
      request);
  CHECK(plan.contact_radius == 0.003);
  HandPosture posture(request.hand.model);
  posture.update(plan.result.final().posture);
  const auto& shape = *request.object.model;
  // m: the worlds' sphere (config/sim/mock_world.yaml), the scenario's table and clearance, the
  // cylinder's radius and half height.
  const double contact_radius = 0.003, table_height = 0.2275, clearance = 0.002, big_r = 0.0225, half = 0.065;
  for (int f = 0; f < posture.hand().fingerCount(); ++f) {
    // The sphere from the fingertip frame: r behind the tip along the pad's normal.
    const Vector3 pad = padNormalInObject(posture, f);
    const Vector3 centre = posture.tip(f) - contact_radius * pad;
    // By hand on the cylinder: the centre r off the side (its foot on the side) or the cap.
    const double rho = std::hypot(centre.x(), centre.y());
    const bool on_side = std::abs(centre.z()) <= half;
    const Vector3 foot = on_side ? Vector3(big_r * centre.x() / rho, big_r * centre.y() / rho, centre.z())
                                 : Vector3(centre.x(), centre.y(), std::copysign(half, centre.z()));
    const double gap = on_side ? rho - big_r : std::abs(centre.z()) - half;
    const Vector3 inward = (foot - centre).normalized();
    const double tilt = std::acos(std::clamp(pad.dot(inward), -1.0, 1.0)) * kDegreesPerRadian;
    const double rim = on_side ? half - std::abs(foot.z()) : big_r - std::hypot(foot.x(), foot.y());
    const Vector3 centre_w = request.object.pose * centre;
    CAPTURE(f, on_side, gap, tilt, rim, centre_w.z() - contact_radius - table_height);
    CHECK(gap == Approx(contact_radius).margin(1e-6));                                // the sphere touches
    CHECK((request.object.pose * foot - plan.contacts.col(f)).norm() < 1e-6);         // where the plan says
    CHECK(tilt <= 70.0 + 0.05);                                                       // exact at the contact
    CHECK(rim >= 0.0015);                                                             // on a face, off the rim
    CHECK(centre_w.z() - contact_radius >= table_height + clearance - 1e-6);
    for (const LinkCapsule& c : posture.hand().link_capsules[static_cast<std::size_t>(f)]) {
      double nearest = 1e9;
      for (int k = 0; k <= 200; ++k)
        nearest = std::min(nearest, shape.signedDistance(posture.linkPoint(f, c.row, c.from + (c.to - c.from) * (k / 200.0))) - c.radius);
      CAPTURE(c.row, nearest);
      CHECK(nearest >= clearance - 2e-6);
    }
  }
}
