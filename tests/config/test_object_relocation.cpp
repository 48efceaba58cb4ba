// A goal's request and plan moved to where the object really is (config/object_relocation.hpp):
// the moved plan's fingertips, by the hand's forward kinematics at the plan's own joint angles
// and moved wrist, land where its moved contacts say, as they did before the move; the object
// frame sees the same grasp; a tilt or a change of height is refused by field, a slide is not;
// the moved request's table plane gives every point of the object its new height over the table.
#include <catch2/catch.hpp>

#include "config/object_relocation.hpp"
#include "config/table_plane.hpp"
#include "planner_online/hand_posture.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"
#include "support/reference_plan.hpp"

using graspd::config::PlannedGrasp;
using graspd::config::PlanRequest;
using graspd::testing::configPath;

namespace {

PlanRequest seedRequest() { return graspd::config::readPlanRequest(configPath("scenarios/seed_cylinder_task.yaml")); }

// The largest distance of a fingertip, by forward kinematics of the plan's joint angles from its
// wrist pose, to the plan's contact of that finger ({W}, m).
double worstTipOffset(const PlannedGrasp& plan, const graspd::online::HandModel& hand) {
  graspd::online::HandPosture posture(hand);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(posture.variableCount());  // {H} as the "object" frame
  v.head(hand.jointCount()) = plan.result.final().posture.head(hand.jointCount());
  posture.update(v);
  double worst = 0.0;
  for (int f = 0; f < hand.fingerCount(); ++f)
    worst = std::max(worst, (plan.wrist_in_world * posture.tip(f) - plan.contacts.col(f)).norm());
  return worst;
}

Eigen::Isometry3d turnedAboutVertical(const Eigen::Isometry3d& pose, double angle, const Eigen::Vector3d& slide) {
  Eigen::Isometry3d moved = pose;
  moved.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
  moved.translation() += slide;
  return moved;
}

std::string refusal(const std::function<void()>& move) {
  try {
    move();
  } catch (const graspd::online::InvalidInput& e) {
    CHECK(e.field() == "options.pose_source");
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A plan moved with its object keeps its fingertips on its contacts and its grasp in the object frame", "[config]") {
  const PlanRequest request = seedRequest();
  const auto plan = graspd::testing::readReferencePlan("seed_cylinder_task", request);
  const Eigen::Isometry3d from = request.object.pose;
  const Eigen::Isometry3d to = turnedAboutVertical(from, 10.0 * M_PI / 180.0, Eigen::Vector3d(0.007, -0.004, 0.0));
  const PlannedGrasp moved = graspd::config::relocatedPlan(*plan, from, to, "options.pose_source");
  // Forward kinematics: the stored plan's own small rounding (its file's precision) and no more.
  CHECK(worstTipOffset(moved, request.hand.model) == Approx(worstTipOffset(*plan, request.hand.model)).margin(1e-9));
  CHECK(worstTipOffset(moved, request.hand.model) < 2e-3);
  // The fingers moved with the object: 10° about the vertical carries a contact 12 cm from the
  // object's centre 2 cm, on top of the slide.
  CHECK((moved.contacts.col(0) - plan->contacts.col(0)).norm() > 0.005);
  for (int f = 0; f < plan->contacts.cols(); ++f) {
    CHECK((to.inverse() * Eigen::Vector3d(moved.contacts.col(f)) - from.inverse() * Eigen::Vector3d(plan->contacts.col(f))).norm() < 1e-12);
    CHECK((to.linear().transpose() * moved.normals.col(f) - from.linear().transpose() * plan->normals.col(f)).norm() < 1e-12);
  }
  const Eigen::Isometry3d hand_before = from.inverse() * plan->wrist_in_world, hand_after = to.inverse() * moved.wrist_in_world;
  CHECK((hand_before.matrix() - hand_after.matrix()).norm() < 1e-12);
  // The posture in {O} is the plan's.
  CHECK(moved.result.final().posture == plan->result.final().posture);
}

TEST_CASE("A plan is not moved to an object tilted or lifted from its pose: refused by field", "[config]") {
  const PlanRequest request = seedRequest();
  const auto plan = graspd::testing::readReferencePlan("seed_cylinder_task", request);
  const Eigen::Isometry3d from = request.object.pose;
  Eigen::Isometry3d tilted = from;
  tilted.linear() = Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix() * from.linear();
  CHECK_THAT(refusal([&] { graspd::config::relocatedPlan(*plan, from, tilted, "options.pose_source"); }),
             Catch::Contains("tilted by 2.0°"));
  Eigen::Isometry3d lifted = from;
  lifted.translation().z() += 0.003;
  CHECK_THAT(refusal([&] { graspd::config::relocatedPlan(*plan, from, lifted, "options.pose_source"); }),
             Catch::Contains("3.0 mm higher"));
  // Within the limits (1°, 2 mm): moved.
  Eigen::Isometry3d near = from;
  near.linear() = Eigen::AngleAxisd(0.9 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix() * from.linear();
  near.translation().z() -= 0.0015;
  CHECK(refusal([&] { graspd::config::relocatedPlan(*plan, from, near, "options.pose_source"); }).empty());
}

TEST_CASE("A request moved with its object: the table's plane gives the object its new height over the table, and the reach is checked", "[config]") {
  PlanRequest request = seedRequest();
  // The cylinder (r = 22.5 mm, lying) on a table at its lowest point.
  const double radius = std::get<graspd::config::CylinderDimensions>(request.object.dimensions).radius;
  request.table_height = request.object.pose.translation().z() - radius;
  request.settings.problem.support = graspd::config::tablePlane(request.object, *request.table_height, request.table_clearance, "t");
  Eigen::Isometry3d raised = turnedAboutVertical(request.object.pose, 0.3, Eigen::Vector3d(0.01, 0.02, 0.015));
  const PlanRequest moved = graspd::config::relocatedRequest(request, raised, "options.pose_source");
  REQUIRE(moved.settings.problem.support);
  const auto& plane = *moved.settings.problem.support;
  // A point of the object frame at world height z lies z − table_height above the table; the
  // plane says n·x − offset. The cylinder's lowest point is now 15 mm up, its centre r + 15 mm.
  for (const Eigen::Vector3d& x_object : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.01, -0.02, 0.05), Eigen::Vector3d(0.0, 0.0, -0.06)}) {
    const double above = (raised * x_object).z() - *request.table_height;
    CHECK(plane.normal.dot(x_object) - plane.offset == Approx(above).margin(1e-12));
  }
  CHECK(plane.normal.dot(Eigen::Vector3d::Zero()) - plane.offset == Approx(radius + 0.015).margin(1e-12));
  CHECK(moved.object.pose.isApprox(raised));
  // Below the table: refused by the table's own check, under the field given.
  Eigen::Isometry3d sunk = request.object.pose;
  sunk.translation().z() -= 0.01;
  CHECK_THAT(refusal([&] { graspd::config::relocatedRequest(request, sunk, "options.pose_source"); }), Catch::Contains("below"));
  // Out of the arm's reach.
  Eigen::Isometry3d far = request.object.pose;
  far.translation().x() += 5.0;
  CHECK_THAT(refusal([&] { graspd::config::relocatedRequest(request, far, "options.pose_source"); }), Catch::Contains("out of reach"));
}
