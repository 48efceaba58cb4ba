// The table the object rests on (workspace.table_height, config/table_plane.hpp) in the posture
// problem: the plane in {O} gives every point's world height; the table rows of the problem are
// the lowest point of each solid and fingertip (found here by sampling, not by the code's
// end-or-corner rule) and their Jacobian matches central differences; a plan on a table keeps
// every solid above it, checked by sampling the solids in the world.
#include <catch2/catch.hpp>

#include <random>

#include "config/hand_config.hpp"
#include "config/plan_request.hpp"
#include "config/table_plane.hpp"
#include "planner/posture_optimizer.hpp"
#include "planner/posture_problem.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

using namespace graspd::planner;
using graspd::testing::configPath;

namespace {

HandModel dlrHand() { return graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml")).model; }

graspd::config::ObjectRequest lyingCylinder() {
  graspd::config::ObjectRequest o;
  o.model = makeCylinder(0.0225, 0.13);
  o.pose = Eigen::Isometry3d::Identity();
  o.pose.translation() = Vector3(0.55, 0.0, 0.25);
  o.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX()).toRotationMatrix();
  return o;
}

// The lowest world height over the hand's solids (each sampled: capsules at 201 points of their
// axis less the radius, plates at their corners and 50 points along each edge less the half
// thickness) and its fingertips, for the posture v in {O} of an object at `object_in_world`.
double lowestHandPoint(const HandModel& h, const Eigen::VectorXd& v, const Eigen::Isometry3d& object_in_world) {
  HandPosture p(h);
  p.update(v);
  const auto z = [&](const Vector3& in_object) { return (object_in_world * in_object).z(); };
  double lowest = HUGE_VAL;
  for (int f = 0; f < h.fingerCount(); ++f) {
    lowest = std::min(lowest, z(p.tip(f)));
    for (const LinkCapsule& c : h.link_capsules[f])
      for (int k = 0; k <= 200; ++k)
        lowest = std::min(lowest, z(p.linkPoint(f, c.row, c.from + (c.to - c.from) * (k / 200.0))) - c.radius);
  }
  for (const PalmPlate& plate : h.palm_plates)
    for (std::size_t i = 0; i < plate.corners.size(); ++i) {
      const Vector3& a = plate.corners[i];
      const Vector3& b = plate.corners[(i + 1) % plate.corners.size()];
      for (int k = 0; k <= 50; ++k) lowest = std::min(lowest, z(p.handPoint(a + (b - a) * (k / 50.0))) - plate.half_thickness);
    }
  return lowest;
}

}  // namespace

TEST_CASE("The table in the object frame gives every point's world height, and an object below it is refused", "[planner][table]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  graspd::config::ObjectRequest object = lyingCylinder();
  const double table = 0.2275;  // the lying cylinder's bottom
  for (int trial = 0; trial < 20; ++trial) {
    // The same object turned about the world vertical and moved in the plane: still resting.
    object.pose.linear() = Eigen::AngleAxisd(M_PI * u(rng), Vector3::UnitZ()) * lyingCylinder().pose.linear();
    object.pose.translation() = Vector3(0.5 + 0.1 * u(rng), 0.1 * u(rng), 0.25);
    const SupportPlane plane = graspd::config::tablePlane(object, table, 0.003, "workspace.table_height");
    for (int k = 0; k < 5; ++k) {
      const Vector3 x(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
      // n·x − offset is the height above the table: (T_WO x).z − table.
      CHECK(plane.normal.dot(x) - plane.offset == Approx((object.pose * x).z() - table).margin(1e-12));
    }
    CHECK(plane.clearance == 0.003);
  }
  // Resting within 1 mm is accepted (a sampled surface, a rounded height); deeper is refused.
  CHECK(graspd::config::depthBelowTable(lyingCylinder(), table) == Approx(0.0).margin(1e-5));
  CHECK_NOTHROW(graspd::config::tablePlane(lyingCylinder(), table + 0.0009, 0.003, "workspace.table_height"));
  CHECK_THROWS_WITH(graspd::config::tablePlane(lyingCylinder(), table + 0.002, 0.003, "workspace.table_height"),
                    Catch::Contains("workspace.table_height") && Catch::Contains("2.0 mm below the table"));
  CHECK_THROWS_WITH(graspd::config::tablePlane(lyingCylinder(), std::nan(""), 0.003, "workspace.table_height"),
                    Catch::Contains("workspace.table_height"));
  CHECK_THROWS_WITH(graspd::config::tablePlane(lyingCylinder(), table, 0.2, "workspace.table_height"),
                    Catch::Contains("clearance"));
}

TEST_CASE("The posture problem's table rows are each solid's lowest point, with the Jacobian of central differences", "[planner][table]") {
  const HandModel h = dlrHand();
  const graspd::config::ObjectRequest object = lyingCylinder();
  PostureProblemSettings settings;
  settings.wrench.friction = 0.3;
  settings.wrench.torque_scale = object.model->boundingRadius();
  const SupportPlane plane = graspd::config::tablePlane(object, 0.2275, 0.003, "workspace.table_height");
  settings.support = plane;
  PostureProblem with_table(HandPosture(h), *object.model, settings);
  settings.support.reset();
  PostureProblem without(HandPosture(h), *object.model, settings);
  int solids = without.penetrationCount();
  REQUIRE(with_table.penetrationCount() == 2 * solids + h.fingerCount());
  CHECK(with_table.solidName(solids) == without.solidName(0) + " below the table");
  CHECK(with_table.solidName(2 * solids + 1) == "index fingertip below the table");

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    // A posture within the joint limits, the wrist somewhere about the object.
    Eigen::VectorXd lower, upper;
    with_table.bounds(0.2, lower, upper);
    Eigen::VectorXd v(with_table.variableCount());
    for (int k = 0; k < v.size(); ++k) v[k] = lower[k] + (upper[k] - lower[k]) * u(rng);
    v.segment(with_table.posture().wristIndex() + 3, 3) *= 0.3;
    Eigen::VectorXd r, r0;
    Eigen::MatrixXd jac;
    with_table.penetrationResiduals(v, r, &jac);
    without.penetrationResiduals(v, r0, nullptr);
    CHECK((r.head(solids) - r0).norm() < 1e-12);  // the object's rows are unchanged
    // The table rows against the sampled lowest heights, solid by solid: the highest row is
    // clearance + (table − the lowest point of the hand).
    const double sampled = lowestHandPoint(h, v, object.pose);
    const double worst = r.tail(r.size() - solids).maxCoeff();
    CHECK(worst == Approx(plane.clearance + 0.2275 - sampled).margin(1e-9));
    // Central differences of every row.
    for (int k = 0; k < v.size(); ++k) {
      Eigen::VectorXd plus = v, minus = v, rp, rm;
      plus[k] += 1e-7;
      minus[k] -= 1e-7;
      with_table.penetrationResiduals(plus, rp, nullptr);
      with_table.penetrationResiduals(minus, rm, nullptr);
      const Eigen::VectorXd fd = (rp - rm) / 2e-7;
      for (int row = solids; row < r.size(); ++row) {
        CAPTURE(trial, k, row, with_table.solidName(row));
        CHECK(jac(row, k) == Approx(fd[row]).margin(1e-6));
      }
    }
  }
}

TEST_CASE("A plan on a table keeps every solid and fingertip its clearance above it", "[planner][table]") {
  // The seed's stable grasp (config/scenarios/seed_cylinder.yaml): the cylinder upright, its
  // bottom on a table at z = 0.185.
  const std::string text = R"(
hand: )" + configPath("hands/dlr_hit2.yaml") + R"(
object: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, pose: {position: [0.55, 0.0, 0.25]}}
friction: 0.3
uncertainty: {joint_error_deg: 1.5, deviation_radius: 0.004}
weights: {compatibility: 1.0, d_prime: 0.0}
optimizer: {seed: 1}
workspace: {center: [0, 0, 0.3], radius: 0.9, table_height: 0.185, table_clearance: 0.005}
)";
  const auto request = graspd::config::parsePlanRequestText(text, "test", ".");
  REQUIRE(request.settings.problem.support);
  CHECK(request.table_clearance == 0.005);
  const PlanResult plan = planGrasp(request.hand.model, *request.object.model, request.settings);
  REQUIRE(plan.feasible);
  const double lowest = lowestHandPoint(request.hand.model, plan.final().posture, request.object.pose);
  CHECK(lowest >= 0.185 + 0.005 - 1e-6);
  // The table shaped the plan: the same request without it reaches under the table (3 cm
  // below, seen), and with it the optimum sits on the clearance.
  PlannerSettings untabled = request.settings;
  untabled.problem.support.reset();
  const PlanResult free = planGrasp(request.hand.model, *request.object.model, untabled);
  REQUIRE(free.feasible);
  CHECK(lowestHandPoint(request.hand.model, free.final().posture, request.object.pose) < 0.185);
  CHECK(lowest == Approx(0.185 + 0.005).margin(1e-4));
  // The request's keys: a clearance needs a height; a table above the object's bottom is refused.
  CHECK_THROWS_WITH(graspd::config::parsePlanRequestText(
                        text.substr(0, text.find("workspace")) + "workspace: {table_clearance: 0.003}\n", "test", "."),
                    Catch::Contains("workspace.table_clearance"));
  CHECK_THROWS_WITH(graspd::config::parsePlanRequestText(
                        text.substr(0, text.find("workspace")) + "workspace: {table_height: 0.2}\n", "test", "."),
                    Catch::Contains("workspace.table_height") && Catch::Contains("below the table"));
}
