// The sequencer's geometry off the real-time path: each finger's pre-shape closes onto its
// planned contact (checked by a finer brute-force walk along the closing line, with the tip
// point and with the worlds' contact sphere), the object's
// position recovered from measured contacts (against a known displacement), the gravity a turn
// sweeps kept inside three wrenches, and a turn's trajectory along the object's arc.
#include <catch2/catch.hpp>

#include <cmath>
#include <span>

#include "config/document_file.hpp"
#include "config/hand_config.hpp"
#include "config/plan_file.hpp"
#include "config/plan_request.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "sequencer/approach_planner.hpp"
#include "sequencer/closing_preshape.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/object_position_fit.hpp"
#include "support/config_paths.hpp"

using graspd::sequencer::closingPreshape;
using graspd::sequencer::fitObjectPosition;

namespace {

// The seed cylinder lying along world −y, and the plan graspd made for it (posture and wrist of
// config/scenarios/seed_cylinder_task.yaml with seed 1, as a grasp record gave them).
struct SeedGrasp {
  graspd::config::HandConfig hand = graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  std::unique_ptr<graspd::planner::ObjectShape> cylinder = graspd::planner::makeCylinder(0.0225, 0.13);
  Eigen::VectorXd planned{15};
  Eigen::Isometry3d object_in_hand = Eigen::Isometry3d::Identity();
  SeedGrasp() {
    planned << -0.23272822836702886, 0.08726646259971647, 0.3118213666378393, -0.2107693669429729, 0.10866139760743451,
        0.659818859267296, -0.02933495924561877, 0.1540259195077272, 0.5986264195384392, 0.01511497976773761,
        0.6979639683024746, 0.8442793451460209, 0.015284543944383621, 0.9923993503424252, 0.10778651233282333;
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    wrist.translation() << 0.7057167765143373, -0.0838878285203451, 0.31031149174298944;
    wrist.linear() = Eigen::Quaterniond(-0.202950698069152, -0.20112450139994195, 0.8406433848777939, 0.46008547961338025)
                         .normalized().toRotationMatrix();
    Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
    object.translation() << 0.55, 0.0, 0.25;
    object.linear() = Eigen::Quaterniond(0.7071067811865476, 0.7071067811865476, 0.0, 0.0).toRotationMatrix();
    object_in_hand = wrist.inverse() * object;
  }
  Eigen::Vector3d tip(int f, const Eigen::VectorXd& q) const {
    graspd::online::FingerKinematics chain(hand.model.fingers[static_cast<std::size_t>(f)]);
    (void)chain.update(std::span<const double>(q.data() + 3 * f, 3));
    return chain.tipPosition();
  }
  double distance(const Eigen::Vector3d& p_hand) const { return cylinder->signedDistance(object_in_hand.inverse() * p_hand); }
};

// Brute force: walk finger f's closing line from `start` through the plan in steps of 10 µrad
// (largest joint) and bisect the first crossing of the surface; the tip position there.
Eigen::Vector3d firstTouch(const SeedGrasp& g, int f, const Eigen::VectorXd& start) {
  const Eigen::VectorXd travel = g.planned - start;
  const double farthest = travel.segment(3 * f, 3).cwiseAbs().maxCoeff();
  const int steps = static_cast<int>(std::ceil(1.5 * farthest / 1e-5));
  double before = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double s = 1.5 * i / steps;
    if (g.distance(g.tip(f, start + s * travel)) <= 0.0) {
      double lo = before, hi = s;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (g.distance(g.tip(f, start + mid * travel)) > 0.0 ? lo : hi) = mid;
      }
      return g.tip(f, start + hi * travel);
    }
    before = s;
  }
  return Eigen::Vector3d::Constant(1e9);
}

}  // namespace

TEST_CASE("Each finger's pre-shape closes onto its planned contact, where opening every flexion would not", "[sequencer]") {
  SeedGrasp g;
  Eigen::VectorXd open(15);
  for (int j = 0; j < 15; ++j) open[j] = j % 3 == 0 ? 0.0 : 5.0 * M_PI / 180.0;
  graspd::sequencer::PreshapeSettings s;
  s.opening = 30.0 * M_PI / 180.0;
  const auto preshape = closingPreshape(g.hand.model, *g.cylinder, g.object_in_hand, g.planned, open, s);
  REQUIRE(preshape.fingers.size() == 5);
  for (int f = 0; f < 5; ++f) {
    CAPTURE(f, preshape.fingers[static_cast<std::size_t>(f)].kind);
    const Eigen::Vector3d contact = g.tip(f, g.planned);
    REQUIRE(std::abs(g.distance(contact)) < 1e-4);  // the plan's contacts are on the surface
    // Off the surface at the pre-shape, by the gap it reports…
    CHECK(g.distance(g.tip(f, preshape.posture)) == Approx(preshape.fingers[static_cast<std::size_t>(f)].gap).margin(1e-9));
    CHECK(preshape.fingers[static_cast<std::size_t>(f)].gap >= 0.002);
    // …and the first touch on the way in within the tolerance (plus the walk's coarser sampling).
    CHECK((firstTouch(g, f, preshape.posture) - contact).norm() < s.touch_tolerance + 1e-4);
  }
  // The index (curled along the axis) and the ring: opening all flexions by 30° makes them
  // meet the cylinder far from their contacts (the index on the end cap's edge).
  for (const int f : {1, 3}) {
    Eigen::VectorXd opened = g.planned;
    for (int k = 1; k < 3; ++k) opened[3 * f + k] = std::max(g.planned[3 * f + k] - s.opening, open[3 * f + k]);
    CHECK((firstTouch(g, f, opened) - g.tip(f, g.planned)).norm() > 0.02);
  }
}

TEST_CASE("With the plan's contact spheres, each pre-shape's sphere first touches the cylinder within the tolerance of its contact", "[sequencer]") {
  const auto request = graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_lift.yaml"));
  const auto plan = graspd::config::plannedGraspFromFile(
      graspd::config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/seed_cylinder_lift.plan.json"),
      request);
  REQUIRE(plan.contact_radius == 0.003);
  const auto& hand = request.hand;
  const auto& shape = *request.object.model;
  const Eigen::Isometry3d object_in_hand = plan.wrist_in_world.inverse() * request.object.pose;
  const Eigen::VectorXd planned = plan.result.final().posture.head(hand.model.jointCount());
  Eigen::VectorXd open(15);
  for (int j = 0; j < 15; ++j) open[j] = j % 3 == 0 ? 0.0 : 5.0 * M_PI / 180.0;
  graspd::sequencer::PreshapeSettings s;
  s.opening = 30.0 * M_PI / 180.0;
  s.contact_radius = plan.contact_radius;
  const auto preshape = closingPreshape(hand.model, shape, object_in_hand, planned, open, s);
  for (int f = 0; f < 5; ++f) {
    const auto& got = preshape.fingers[static_cast<std::size_t>(f)];
    CAPTURE(f, got.kind);
    REQUIRE(got.kind != "planned");  // every finger has a clean closing
    // The sphere as the worlds place it (mocks/fingertip_sphere.cpp): r inside the pad along
    // the cloud's normal at the tip.
    const graspd::online::FingerModel& finger = hand.model.fingers[static_cast<std::size_t>(f)];
    const Eigen::Vector3d centre_local = finger.tip - plan.contact_radius * graspd::online::padNormalAt(*hand.fingertip_cloud, finger.tip);
    graspd::online::FingerKinematics chain(finger);
    const auto centre = [&](const Eigen::VectorXd& q) {
      (void)chain.update(std::span<const double>(q.data() + 3 * f, 3));
      return Eigen::Vector3d(object_in_hand.inverse() * chain.point(static_cast<int>(finger.rows.size()) - 1, centre_local));
    };
    const auto gap = [&](const Eigen::VectorXd& q) { return shape.signedDistance(centre(q)) - plan.contact_radius; };
    CHECK(gap(preshape.posture) == Approx(got.gap).margin(1e-9));
    CHECK(got.gap > 0.0);
    // Brute force: walk the closing line in 10 µrad steps, bisect where the sphere first touches,
    // and take the closest surface point to its centre there.
    const Eigen::VectorXd travel = planned - preshape.posture;
    const int steps = static_cast<int>(std::ceil(1.5 * travel.segment(3 * f, 3).cwiseAbs().maxCoeff() / 1e-5));
    double before = 0.0, touched = -1.0;
    for (int i = 1; i <= steps && touched < 0.0; ++i) {
      const double at = 1.5 * i / steps;
      if (gap(preshape.posture + at * travel) <= 0.0) {
        double lo = before, hi = at;
        for (int k = 0; k < 60; ++k) (gap(preshape.posture + 0.5 * (lo + hi) * travel) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
        touched = hi;
      }
      before = at;
    }
    REQUIRE(touched > 0.0);
    const Eigen::Vector3d touch = request.object.pose * shape.project(centre(preshape.posture + touched * travel));
    CHECK((touch - plan.contacts.col(f)).norm() < s.touch_tolerance + 1e-4);
  }
}

TEST_CASE("Each finger closes on past its plan by its share of the overshoot, and at least by its own margin", "[sequencer]") {
  // Per finger (abduction, flexion 1, flexion 2) from a pre-shape with flexions at 0.5 rad: the thumb travels
  // 0.30 rad on both flexions (the largest travel), the index 0.05 on flexion 1 and 0.025 on
  // flexion 2, the middle 0.01 on flexion 1, the ring and little fingers nothing.
  // Overshoot 0.18 rad, a finger's own margin 0.14 rad (8°):
  //   thumb   0.18 (its share, 0.18·0.30/0.30, is the larger), on both flexions (flexion 2's
  //           limit, 65° = 1.134 rad, is above);
  //   index   its share 0.18·0.05/0.30 = 0.03 < 0.14 ≤ 3·0.05: 0.14 along its travel (0.14, 0.07);
  //   middle  its share 0.006, its margin capped at 3·0.01 = 0.03;
  //   ring, little: nothing to go, nothing past.
  const SeedGrasp seed;
  const auto& hand = seed.hand.model;
  Eigen::VectorXd open = Eigen::VectorXd::Constant(15, 0.5);
  for (int f = 0; f < 5; ++f) open[3 * f] = 0.1;  // abductions inside their ±15°
  Eigen::VectorXd planned = open;
  planned[1] = planned[2] = 0.80;
  planned[4] = 0.55;
  planned[5] = 0.525;
  planned[7] = 0.51;
  using graspd::sequencer::closingTarget;
  const Eigen::VectorXd t = closingTarget(hand, open, planned, 0.18, 0.14);
  CHECK(t[1] == Approx(0.98));
  CHECK(t[2] == Approx(0.98));
  CHECK(t[4] == Approx(0.69));
  CHECK(t[5] == Approx(0.595));
  CHECK(t[7] == Approx(0.54));
  CHECK(t[8] == 0.5);  // the middle's flexion 2 did not travel
  for (int j : {0, 3, 6, 9, 10, 11, 12, 13, 14}) CHECK(t[j] == planned[j]);
  // Without a margin, every joint's share alone: the index 0.03 along its travel (0.03, 0.015).
  const Eigen::VectorXd shared = closingTarget(hand, open, planned, 0.18);
  CHECK(shared[1] == Approx(0.98));
  CHECK(shared[4] == Approx(0.58));
  CHECK(shared[5] == Approx(0.54));
  CHECK(shared[7] == Approx(0.516));
}

TEST_CASE("The object's position is recovered from contacts on its displaced surface", "[sequencer]") {
  SeedGrasp g;
  // The true cylinder is displaced by d: 3 mm across its axis, 2 mm across, 5 mm along it.
  const Eigen::Matrix3d r = g.object_in_hand.linear();
  const Eigen::Vector3d across = r * Eigen::Vector3d(0.003, -0.002, 0.0), along = r * Eigen::Vector3d(0.0, 0.0, 0.005);
  Eigen::Isometry3d truth = g.object_in_hand;
  truth.translation() += across + along;
  // Five contacts on the true curved surface, spread around it and along it.
  std::vector<Eigen::Vector3d> contacts;
  for (int i = 0; i < 5; ++i) {
    const double angle = 2.0 * M_PI * i / 5.0 + 0.3;
    contacts.push_back(truth * Eigen::Vector3d(0.0225 * std::cos(angle), 0.0225 * std::sin(angle), -0.04 + 0.02 * i));
  }
  const auto fit = fitObjectPosition(*g.cylinder, g.object_in_hand, contacts);
  REQUIRE(fit.converged);
  // Across the axis the contacts fix the position; along it they cannot, and it stays.
  const Eigen::Vector3d moved = fit.object_in_hand.translation() - g.object_in_hand.translation();
  const Eigen::Vector3d axis = r.col(2);
  CHECK((moved - moved.dot(axis) * axis - across).norm() < 1e-6);
  CHECK(std::abs(moved.dot(axis)) < 1e-6);
  CHECK(fit.rms_before > 0.002);
  CHECK(fit.rms_after < 1e-7);
  CHECK(fit.worst_after < 1e-7);
  CHECK(fit.object_in_hand.linear().isApprox(r));
  // A contact 5 cm off the surface (radially out) is not believed: the fit says so and keeps
  // the given pose.
  Eigen::Vector3d off = truth.inverse() * contacts[0];
  off += 0.05 * Eigen::Vector3d(off.x(), off.y(), 0.0).normalized();
  contacts[0] = truth * off;
  const auto wild = fitObjectPosition(*g.cylinder, g.object_in_hand, contacts);
  CHECK_FALSE(wild.converged);
  CHECK(wild.object_in_hand.isApprox(g.object_in_hand));
  CHECK(wild.fitted_rms > 0.003);
  // Its worst contact is then taken at the given pose: by hand, the distance to the curved side.
  double worst = 0.0;
  for (const auto& p : contacts) {
    const Eigen::Vector3d o = g.object_in_hand.inverse() * p;
    worst = std::max(worst, std::abs(std::hypot(o.x(), o.y()) - 0.0225));
  }
  CHECK(wild.worst_after == Approx(worst).margin(1e-9));
}

TEST_CASE("Gravity on the way between two wrist orientations lies in the triangle of its ends and the arc's apex", "[sequencer]") {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const Eigen::Matrix3d from = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  // A level axis (gravity on a great circle, the seed's turn) and a tilted one (a small circle).
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0.2, -0.6, 0.77).normalized()}) {
    for (const double angle : {0.5236, 1.5708, 2.5}) {
      CAPTURE(axis.transpose(), angle);
      const Eigen::Matrix3d to = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * from;
      const Eigen::Vector3d a = from.transpose() * g, b = to.transpose() * g;
      const Eigen::Vector3d apex = graspd::sequencer::gravityArcApex(from, to, g);
      // Brute force: gravity in {H} at 2000 orientations along the turn, each written in the
      // barycentric coordinates of the triangle (a, b, apex) by least squares: on its plane, and
      // every coordinate ≥ 0.
      Eigen::Matrix3d triangle;
      triangle << a, b, apex;
      Eigen::Matrix<double, 4, 3> system;
      system.topRows<3>() = triangle;
      system.row(3).setOnes();
      double worst_coordinate = 1.0, worst_residual = 0.0;
      for (int k = 0; k <= 2000; ++k) {
        const Eigen::Matrix3d wrist = Eigen::AngleAxisd(angle * k / 2000.0, axis).toRotationMatrix() * from;
        Eigen::Vector4d rhs;
        rhs << wrist.transpose() * g, 1.0;
        const Eigen::Vector3d w = system.colPivHouseholderQr().solve(rhs);
        worst_coordinate = std::min(worst_coordinate, w.minCoeff());
        worst_residual = std::max(worst_residual, (system * w - rhs).norm());
      }
      CHECK(worst_residual < 1e-9);
      CHECK(worst_coordinate > -1e-9);
      // And the apex is tight: the arc's midpoint is on the segment from it to the chord, not inside.
      CHECK(apex.norm() > 9.81);
    }
  }
}

TEST_CASE("A turn of a held object is a trajectory along its arc, within its speeds", "[sequencer]") {
  const Eigen::Vector3d centre(0.55, 0.0, 0.28);
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  from.translation() << 0.7057, -0.0839, 0.34;
  from.linear() = Eigen::Quaterniond(-0.203, -0.201, 0.841, 0.460).normalized().toRotationMatrix();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d(0, -1, 0)).toRotationMatrix();
  const Eigen::Isometry3d to = graspd::sequencer::rotatedAbout(from, centre, turn);
  const double step = 5.0 * M_PI / 180.0, angular_speed = 0.5, speed = 0.05;
  const auto points = graspd::sequencer::turnTrajectory(from, to, centre, step, angular_speed, speed);
  REQUIRE(points.size() == 18);  // 90° in steps of at most 5°
  // The object's centre, fixed in the hand, stays where it is at every point, and the wrist moves
  // on a circle about the turn's axis through it: each step a chord 2ρ sin(Δ/2), ρ the wrist's
  // distance from that axis.
  const Eigen::Vector3d centre_in_hand = from.inverse() * centre;
  const Eigen::Vector3d axis(0, -1, 0), arm = from.translation() - centre;
  const double r = (arm - arm.dot(axis) * axis).norm();
  Eigen::Isometry3d previous = from;
  double previous_time = 0.0;
  for (const auto& p : points) {
    const Eigen::Isometry3d pose = graspd::sequencer::fromWristPose(p.pose);
    CHECK((pose * centre_in_hand - centre).norm() < 1e-9);
    const graspd::sequencer::PoseError e = graspd::sequencer::poseError(previous, pose);
    CHECK(e.angle <= step + 1e-9);
    const double dt = p.time_from_start - previous_time;
    REQUIRE(dt > 0.0);
    CHECK(e.angle / dt <= angular_speed * (1 + 1e-9));
    CHECK(e.position / dt <= speed * (1 + 1e-9));
    CHECK(2.0 * r * std::sin(e.angle / 2) == Approx(e.position).epsilon(1e-6));  // a chord of the arc
    previous = pose;
    previous_time = p.time_from_start;
  }
  CHECK(graspd::sequencer::poseError(previous, to).position < 1e-12);
  CHECK(graspd::sequencer::poseError(previous, to).angle < 1e-9);
}

// Set down turned, an object's lowest point goes where it rested: against the support function
// of each shape in −z, derived by hand. A cylinder with unit axis a: (h/2)|a_z| + r √(1 − a_z²)
// (the rim's lowest point); a sphere: r. The 64 × 32 grid of the surface map finds the side's
// lowest line within r(1 − cos(π/64)) = 2.7e-5 m, and a tilted cylinder's rim, which the grid
// passes between samples, within 1 mm.
TEST_CASE("The depth of an object's lowest point below its centre, turned, is its support in −z", "[sequencer]") {
  using graspd::sequencer::depthBelowCentre;
  const double r = 0.0225, h = 0.13;
  const auto cylinder = graspd::planner::makeCylinder(r, h);
  const auto support = [&](const Eigen::Matrix3d& rotation) {
    const double az = (rotation * Eigen::Vector3d::UnitZ()).z();
    return 0.5 * h * std::abs(az) + r * std::sqrt(std::max(0.0, 1.0 - az * az));
  };
  // On its side (axis along world −y) and turned about its own axis: the radius.
  const Eigen::Matrix3d on_side = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const double turn : {0.0, 30.0, 60.0, 90.0}) {
    const Eigen::Matrix3d turned = Eigen::AngleAxisd(turn * M_PI / 180, on_side * Eigen::Vector3d::UnitZ()) * on_side;
    CAPTURE(turn);
    CHECK(depthBelowCentre(*cylinder, turned) == Approx(r).margin(3e-5));
  }
  CHECK(depthBelowCentre(*cylinder, Eigen::Matrix3d::Identity()) == Approx(h / 2).margin(1e-9));  // upright: its cap
  for (const double tilt : {10.0, 30.0, 60.0}) {
    const Eigen::Matrix3d tilted = Eigen::AngleAxisd(tilt * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    CAPTURE(tilt);
    CHECK(depthBelowCentre(*cylinder, tilted) == Approx(support(tilted)).margin(1e-3));
    CHECK(depthBelowCentre(*cylinder, tilted) <= support(tilted) + 1e-12);  // samples of the surface never lie below it
  }
  const auto sphere = graspd::planner::makeSphere(0.04);
  CHECK(depthBelowCentre(*sphere, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix()) ==
        Approx(0.04).margin(0.04 * (1 - std::cos(M_PI / 32))));
}

TEST_CASE("The approach keeps the pre-shaped hand off the table when one is known: the seed's plan reaches under it", "[sequencer]") {
  SeedGrasp g;
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  object.translation() << 0.55, 0.0, 0.25;
  object.linear() = Eigen::Quaterniond(0.7071067811865476, 0.7071067811865476, 0.0, 0.0).toRotationMatrix();
  const Eigen::Isometry3d grasp = object * g.object_in_hand.inverse();
  Eigen::VectorXd open(15);
  for (int j = 0; j < 15; ++j) open[j] = j % 3 == 0 ? 0.0 : 5.0 * M_PI / 180.0;
  graspd::sequencer::ApproachSettings s;  // as config/sim/graspd.yaml's sequence
  s.preshape.opening = 30.0 * M_PI / 180.0;
  s.preshape.standoff = 0.02;
  s.clearance = 0.002;
  const auto without = graspd::sequencer::planApproach(g.hand.model, *g.cylinder, object, grasp, g.planned, open, s);
  INFO(without.description);
  REQUIRE(without.found);
  // The lowest point of the pre-shaped hand at the grasp pose, from the chains (links sampled).
  const auto preshaped_lowest = [&] {
    double lowest = 1e9;
    for (int f = 0; f < 5; ++f) {
      graspd::online::FingerKinematics chain(g.hand.model.fingers[static_cast<std::size_t>(f)]);
      (void)chain.update(std::span<const double>(without.preshape.data() + 3 * f, 3));
      for (const auto& c : g.hand.model.link_capsules[static_cast<std::size_t>(f)])
        for (int k = 0; k <= 20; ++k)
          lowest = std::min(lowest, (grasp * chain.point(c.row, c.from + (c.to - c.from) * (k / 20.0))).z() - c.radius);
    }
    return lowest;
  }();
  // The lying cylinder's table is at 0.2275 m: the plan made without it puts a link under it.
  REQUIRE(preshaped_lowest < 0.2275);
  s.table_height = 0.2275;
  const auto on_table = graspd::sequencer::planApproach(g.hand.model, *g.cylinder, object, grasp, g.planned, open, s);
  CHECK_FALSE(on_table.found);
  CHECK_THAT(on_table.description, Catch::Contains("off the object and the table"));
  // A table below everything the hand passes changes nothing.
  s.table_height = preshaped_lowest - 0.05;
  const auto low_table = graspd::sequencer::planApproach(g.hand.model, *g.cylinder, object, grasp, g.planned, open, s);
  REQUIRE(low_table.found);
  CHECK(low_table.description == without.description);
  CHECK((low_table.pregrasp.translation() - without.pregrasp.translation()).norm() < 1e-12);
}
