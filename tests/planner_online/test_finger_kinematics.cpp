// DLR/HIT II finger kinematics from config: hand-computed poses, Jacobians and gravity torques
// against finite differences.
#include <catch2/catch.hpp>

#include <cmath>

#include "config/hand_config.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

using namespace graspd::online;

namespace {
FingerModel dlrFingerAtOrigin() {
  FingerModel m = graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"))
                      .model.fingers[1];
  m.base = Eigen::Isometry3d::Identity();
  return m;
}
Vector3 planarTip(double q0, double q1, double q2) {
  // 55, 25, 25 mm links, the distal one at q1 + 2 q2 (coupled), in the x–z plane, turned by q0
  // about z.
  auto u = [](double a) { return Vector3(std::cos(a), 0.0, std::sin(a)); };
  const Vector3 p = 0.055 * u(q1) + 0.025 * u(q1 + q2) + 0.025 * u(q1 + 2 * q2);
  return Eigen::AngleAxisd(q0, Vector3::UnitZ()) * p;
}
}  // namespace

TEST_CASE("the DLR/HIT II configuration loads with the seed's five fingers and limits") {
  const auto hand =
      graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  REQUIRE(hand.model.fingers.size() == 5);
  REQUIRE(hand.model.finger_names[0] == "thumb");
  REQUIRE(hand.joints.size() == 3);
  REQUIRE(hand.joints[0].lower == Approx(-15.0 * M_PI / 180));
  REQUIRE(hand.joints[1].upper == Approx(85.0 * M_PI / 180));
  REQUIRE(hand.joints[2].lower == Approx(5.0 * M_PI / 180));
  // Middle finger base (appendix A, T_CR): finger x along hand z, 11.9 cm up.
  REQUIRE((hand.model.fingers[2].base.linear().col(0) - Vector3::UnitZ()).norm() < 1e-12);
  REQUIRE(hand.model.fingers[2].base.translation().z() == Approx(0.119043545));
}

TEST_CASE("forward kinematics matches the hand-computed planar finger") {
  FingerKinematics finger(dlrFingerAtOrigin());
  for (const auto& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.5, 0.3),
                        Eigen::Vector3d(-0.2, 1.2, 0.9)}) {
    updateChecked(finger, q);
    REQUIRE((finger.tipPosition() - planarTip(q[0], q[1], q[2])).norm() < 1e-12);
  }
}

TEST_CASE("tip Jacobian in actuated coordinates (coupling included) matches finite differences") {
  FingerKinematics finger(
      graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"))
          .model.fingers[0]);
  const Eigen::Vector3d q(0.12, 0.6, 0.4);
  updateChecked(finger, q);
  Eigen::Matrix3Xd j(3, 3);
  finger.tipJacobian(j);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d qp = q, qm = q;
    qp[k] += 1e-7;
    qm[k] -= 1e-7;
    updateChecked(finger, qp);
    const Vector3 plus = finger.tipPosition();
    updateChecked(finger, qm);
    const Vector3 minus = finger.tipPosition();
    REQUIRE((j.col(k) - (plus - minus) / 2e-7).norm() < 1e-8);
  }
}

TEST_CASE("gravity torques are the gradient of the potential energy, and hand-computed at q = 0") {
  FingerKinematics finger(dlrFingerAtOrigin());
  const Vector3 gravity(0, 0, -9.81);
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  updateChecked(finger, q);
  Eigen::VectorXd g(3);
  finger.gravityTorques(gravity, g);
  // Straight finger along x, gravity along −z: flexion 1 lifts every mass by its x distance;
  // flexion 2 (coupled) lifts the middle link about 55 mm and the distal about 55 and 80 mm.
  REQUIRE(g[0] == Approx(0.0).margin(1e-15));
  REQUIRE(g[1] == Approx(9.81 * (0.040 * 0.0275 + 0.020 * 0.0675 + 0.015 * 0.0925)).epsilon(1e-12));
  REQUIRE(g[2] == Approx(9.81 * (0.020 * 0.0125 + 0.015 * (0.0375 + 0.0125))).epsilon(1e-12));
  q << 0.1, 0.7, 0.5;
  const Vector3 tilted = Vector3(1.0, -2.0, -9.0).normalized() * 9.81;
  updateChecked(finger, q);
  finger.gravityTorques(tilted, g);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d qp = q, qm = q;
    qp[k] += 1e-6;
    qm[k] -= 1e-6;
    updateChecked(finger, qp);
    const double vp = finger.potentialEnergy(tilted);
    updateChecked(finger, qm);
    const double vm = finger.potentialEnergy(tilted);
    REQUIRE(g[k] == Approx((vp - vm) / 2e-6).epsilon(1e-7).margin(1e-12));
  }
}

TEST_CASE("bad hand files name the field") {
  REQUIRE_THROWS_WITH(graspd::config::loadHandConfig("/nonexistent/hand.json"),
                      Catch::Contains("cannot open"));
  REQUIRE_THROWS_WITH(
      graspd::config::loadFingertipCloud(graspd::testing::configPath("hands/dlr_hit2.yaml")),
      Catch::Contains("nodes: is required"));
}

TEST_CASE("fingertip frame: z along the distal link, +x the closing side the tactile pad covers") {
  FingerKinematics finger(dlrFingerAtOrigin());
  for (const auto& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.6, 0.4)}) {
    updateChecked(finger, q);
    const Eigen::Isometry3d& tip = finger.frame(4);
    const Vector3 distal = (finger.tipPosition() - finger.frame(3).translation()).normalized();
    REQUIRE((tip.linear().col(2) - distal).norm() < 1e-12);
    // Flexion turns the distal link towards +x of the fingertip frame (the pad side of
    // config/hands/dlr_hit2_fingertip.json): x = flexion axis × distal direction.
    const Vector3 flexion_axis = finger.frame(1).linear().col(2);
    const Vector3 closing = flexion_axis.cross(distal).normalized();
    REQUIRE((tip.linear().col(0) - closing).norm() < 1e-12);
  }
}
