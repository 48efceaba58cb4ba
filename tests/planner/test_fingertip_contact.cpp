// The fingertip's contact sphere (planner/fingertip_contact.hpp, PadTilt::contact_radius): where
// it touches, checked against the geometry of a flat face and of the cylinder's side worked out
// by hand; how the contact moves, against central differences of its position; the force's
// Jacobian, against central differences of the link point under the contact (found from the
// distal frame's own affine map); the posture problem's rows with the sphere (on the surface,
// the pad's tilt at the contact) against the tilt measured from the fingertip frame, with the
// Jacobians of central differences; and r = 0 as the seed's tip point, bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "config/hand_config.hpp"
#include "planner/fingertip_contact.hpp"
#include "planner/posture_problem.hpp"
#include "planner_online/degrees.hpp"
#include "support/config_paths.hpp"

using namespace graspd::planner;
using graspd::online::kDegreesPerRadian;
using graspd::testing::configPath;

namespace {

constexpr double kRadius = 0.003;  // m, the worlds' fingertip sphere (config/sim/mock_world.yaml)

HandModel seedHand() { return graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml")).model; }

int distal(const HandModel& hand, int f) { return static_cast<int>(hand.fingers[static_cast<std::size_t>(f)].rows.size()) - 1; }

// The pad's outward normal in {O}: the fingertip frame's rotation applied to it.
Vector3 padNormalInObject(const HandPosture& p, int f) {
  const FingerModel& finger = p.hand().fingers[static_cast<std::size_t>(f)];
  return (p.linkPoint(f, distal(p.hand(), f), finger.tip + finger.pad_normal) - p.linkPoint(f, distal(p.hand(), f), finger.tip)).normalized();
}

Eigen::VectorXd randomPosture(const PostureProblem& problem, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd lower, upper;
  problem.bounds(0.2, lower, upper);
  Eigen::VectorXd v(problem.variableCount());
  for (int k = 0; k < v.size(); ++k) v[k] = lower[k] + (upper[k] - lower[k]) * u(rng);
  return v;
}

// Slides the wrist of v so that finger f's sphere centre is at `want` ({O}: c moves with the
// wrist's translation one to one), and updates the posture there.
void placeSphereCentre(HandPosture& p, Eigen::VectorXd& v, int f, const Vector3& want) {
  p.update(v);
  v.segment<3>(p.wristIndex()) += want - contactSphereCentre(p, f, kRadius);
  p.update(v);
}

// ∂p/∂v of finger f's contact at v against central differences of its position, every variable.
void checkRollingJacobian(HandPosture& p, const ObjectShape& shape, int f, const Eigen::VectorXd& v) {
  p.update(v);
  const FingertipContact c = fingertipContact(p, shape, f, kRadius, true);
  constexpr double kStep = 1e-7;
  for (int k = 0; k < v.size(); ++k) {
    Eigen::VectorXd plus = v, minus = v;
    plus[k] += kStep;
    minus[k] -= kStep;
    p.update(plus);
    const Vector3 up = fingertipContact(p, shape, f, kRadius, false).point;
    p.update(minus);
    const Vector3 down = fingertipContact(p, shape, f, kRadius, false).point;
    CAPTURE(f, k);
    CHECK((c.point_jacobian.col(k) - (up - down) / (2 * kStep)).norm() < 1e-6);
  }
  p.update(v);
}

PostureProblemSettings sphereSettings(double radius) {
  PostureProblemSettings s;
  s.wrench.friction = 0.3;
  s.wrench.torque_scale = 0.1;
  s.pad_tilt = PadTilt{};
  s.pad_tilt->max_tilt = 50.0 / kDegreesPerRadian;
  s.pad_tilt->contact_radius = radius;
  return s;
}

}  // namespace

TEST_CASE("With r = 0 the fingertip contact is the seed's tip point, bit for bit", "[planner][fingertip_contact]") {
  const HandModel hand = seedHand();
  const auto cylinder = makeCylinder(0.0225, 0.13);
  PostureProblem problem(HandPosture(hand), *cylinder, sphereSettings(0.0));
  std::mt19937 rng(3);
  const Eigen::VectorXd v = randomPosture(problem, rng);
  HandPosture& p = problem.posture();
  p.update(v);
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const FingertipContact c = fingertipContact(p, *cylinder, f, 0.0, true);
    CHECK(c.point == p.tip(f));
    CHECK(c.centre == p.tip(f));
    CHECK(c.point_jacobian == p.tipJacobian(f));
    CHECK(contactFingerJacobian(p, c, f) == p.fingerJacobianInObject(f));
  }
}

TEST_CASE("The contact sphere touches a flat face at its foot, and the problem's rows are sd(c) − r and r·(cos of the bound − cos of the tilt)", "[planner][fingertip_contact]") {
  const HandModel hand = seedHand();
  const auto slab = makeBox(Vector3(1.0, 1.0, 0.05));  // its top face z = 0.05 is nearest to every centre used
  const PostureProblemSettings settings = sphereSettings(kRadius);
  PostureProblem problem(HandPosture(hand), *slab, settings);
  const int pads = problem.penetrationCount() - hand.fingerCount();
  CHECK_THAT(problem.solidName(pads + 2), Catch::StartsWith("middle pad (its contact sphere") && Catch::Contains("50°"));
  std::mt19937 rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::VectorXd v = randomPosture(problem, rng);
    const int f = trial % hand.fingerCount();
    HandPosture& p = problem.posture();
    // Slide the wrist so finger f's sphere rests on the face: its centre r above z = 0.05.
    placeSphereCentre(p, v, f, Vector3(0.0, 0.0, 0.05 + kRadius));
    const Vector3 c = contactSphereCentre(p, f, kRadius);
    REQUIRE(c.z() == Approx(0.05 + kRadius).margin(1e-12));
    // By hand: a sphere on a plane touches straight below its centre.
    const Matrix3X contacts = problem.contactPoints(v);
    CHECK((contacts.col(f) - Vector3(c.x(), c.y(), 0.05)).norm() < 1e-12);
    // The centre is r behind the tip along the pad's normal (fingertip_sphere.hpp).
    CHECK((p.tip(f) - kRadius * padNormalInObject(p, f) - c).norm() < 1e-12);
    Eigen::VectorXd r;
    problem.surfaceResiduals(v, r, nullptr);
    CHECK(r[f] == Approx(0.0).margin(1e-12));
    // The tilt another way: the pad normal against the face's inward normal −z.
    const double cos_tilt = -padNormalInObject(p, f).z();
    problem.penetrationResiduals(v, r, nullptr);
    CAPTURE(trial, f, std::acos(cos_tilt) * kDegreesPerRadian);
    CHECK(r[pads + f] == Approx(kRadius * (std::cos(settings.pad_tilt->max_tilt) - cos_tilt)).margin(1e-12));
  }
}

TEST_CASE("On the cylinder's side the sphere's contact, its motion and the rows' Jacobians agree with central differences", "[planner][fingertip_contact]") {
  const HandModel hand = seedHand();
  const double big_r = 0.0225;
  const auto cylinder = makeCylinder(big_r, 0.13);
  PostureProblem problem(HandPosture(hand), *cylinder, sphereSettings(kRadius));
  const int pads = problem.penetrationCount() - hand.fingerCount();
  std::mt19937 rng(29);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd v = randomPosture(problem, rng);
    const int f = trial % hand.fingerCount();
    HandPosture& p = problem.posture();
    // Put finger f's sphere on the side: its centre R + r from the axis at a height within it.
    const double azimuth = 0.7 * trial;
    const Vector3 want((big_r + kRadius) * std::cos(azimuth), (big_r + kRadius) * std::sin(azimuth), 0.01 * trial - 0.02);
    placeSphereCentre(p, v, f, want);
    const FingertipContact c = fingertipContact(p, *cylinder, f, kRadius, false);
    // By hand: the side's contact is the centre's foot on the axis' circle of radius R.
    CHECK((c.point - Vector3(big_r * std::cos(azimuth), big_r * std::sin(azimuth), want.z())).norm() < 1e-12);
    // How the contact rolls.
    CAPTURE(trial);
    checkRollingJacobian(p, *cylinder, f, v);
    constexpr double kStep = 1e-7;

    // The surface and pad rows' Jacobians.
    Eigen::VectorXd rs, rp;
    Eigen::MatrixXd js, jp;
    problem.surfaceResiduals(v, rs, &js);
    problem.penetrationResiduals(v, rp, &jp);
    CHECK(rs[f] == Approx(0.0).margin(1e-12));
    for (int k = 0; k < v.size(); ++k) {
      Eigen::VectorXd plus = v, minus = v, sp, sm, pp, pm;
      plus[k] += kStep;
      minus[k] -= kStep;
      problem.surfaceResiduals(plus, sp, nullptr);
      problem.surfaceResiduals(minus, sm, nullptr);
      problem.penetrationResiduals(plus, pp, nullptr);
      problem.penetrationResiduals(minus, pm, nullptr);
      CAPTURE(trial, f, k);
      CHECK(js(f, k) == Approx((sp[f] - sm[f]) / (2 * kStep)).margin(1e-6));
      CHECK(jp(pads + f, k) == Approx((pp[pads + f] - pm[pads + f]) / (2 * kStep)).margin(1e-6));
    }
  }
}

TEST_CASE("The force on a sphere's contact turns the joints through the link point under it", "[planner][fingertip_contact]") {
  const HandModel hand = seedHand();
  const auto cylinder = makeCylinder(0.0225, 0.13);
  PostureProblem problem(HandPosture(hand), *cylinder, sphereSettings(kRadius));
  std::mt19937 rng(5);
  const Eigen::VectorXd v = randomPosture(problem, rng);
  HandPosture& p = problem.posture();
  p.update(v);
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const FingertipContact c = fingertipContact(p, *cylinder, f, kRadius, false);
    const Eigen::Matrix3Xd j = contactFingerJacobian(p, c, f);
    // The contact in the distal frame, from the frame's affine map x ↦ linkPoint(x).
    const int row = distal(hand, f);
    const Vector3 origin = p.linkPoint(f, row, Vector3::Zero());
    Matrix3 axes;
    for (int a = 0; a < 3; ++a) axes.col(a) = p.linkPoint(f, row, Vector3::Unit(a)) - origin;
    const Vector3 local = axes.inverse() * (c.point - origin);
    REQUIRE((p.linkPoint(f, row, local) - c.point).norm() < 1e-12);
    // Central differences of that material point over the finger's own joints.
    const int offset = hand.jointOffset(f);
    for (int k = 0; k < j.cols(); ++k) {
      Eigen::VectorXd plus = v, minus = v;
      plus[offset + k] += 1e-7;
      minus[offset + k] -= 1e-7;
      p.update(plus);
      const Vector3 up = p.linkPoint(f, row, local);
      p.update(minus);
      const Vector3 down = p.linkPoint(f, row, local);
      CAPTURE(f, k);
      CHECK((j.col(k) - (up - down) / 2e-7).norm() < 1e-7);
    }
    p.update(v);
    // Not the tip's: r·sin(tilt) apart, the two differ.
    CHECK((c.point - p.tip(f)).norm() > 0.0);
  }
}

TEST_CASE("A sphere on an end cap's rim touches the rim's circle, along its own radius", "[planner][fingertip_contact]") {
  const HandModel hand = seedHand();
  const double big_r = 0.0225, half = 0.065;
  const auto cylinder = makeCylinder(big_r, 2 * half);
  PostureProblem problem(HandPosture(hand), *cylinder, sphereSettings(kRadius));
  std::mt19937 rng(41);
  Eigen::VectorXd v = randomPosture(problem, rng);
  HandPosture& p = problem.posture();
  const int f = 1;
  // By hand: a centre r from the rim's circle, 40° up from the side, at azimuth 1 rad.
  const double alpha = 40.0 / kDegreesPerRadian;
  const Vector3 radial(std::cos(1.0), std::sin(1.0), 0.0);
  const Vector3 want = (big_r + kRadius * std::cos(alpha)) * radial + Vector3(0.0, 0.0, half + kRadius * std::sin(alpha));
  placeSphereCentre(p, v, f, want);
  const FingertipContact c = fingertipContact(p, *cylinder, f, kRadius, false);
  CHECK((c.point - (big_r * radial + Vector3(0.0, 0.0, half))).norm() < 1e-12);
  CHECK((c.normal - (std::cos(alpha) * radial + std::sin(alpha) * Vector3::UnitZ())).norm() < 1e-12);
  Eigen::VectorXd r;
  problem.surfaceResiduals(v, r, nullptr);
  CHECK(r[f] == Approx(0.0).margin(1e-12));
  // The rim's circle turns the normal too: the contact's motion against central differences.
  checkRollingJacobian(p, *cylinder, f, v);
}
