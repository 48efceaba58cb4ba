// The seed's experiment (§7.3): the DLR/HIT II in the posture of Fig. 7.6 holding the 100 g,
// 2.25 cm-radius cylinder. Checks the transcribed kinematics against the seed's own posture, and
// what the robust force optimiser says about the seed's uncertainty figures.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "config/hand_config.hpp"
#include "planner_online/external_wrench_set.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/force_verification.hpp"
#include "support/config_paths.hpp"

using namespace graspd::online;

namespace {

constexpr double kRadius = 0.0225;
// Fig. 7.6, degrees: abduction, flexion 1, flexion 2 for thumb, index, middle, ring, little.
constexpr double kPostureDeg[5][3] = {
    {-12.4, 8.9, 10.9}, {-9.1, 22.8, 13}, {-4.3, 12, 35.2}, {0.3, 10.8, 33.2}, {5.2, 12.5, 21}};

struct Cylinder {
  Vector3 point, axis;
  double rms = 0.0;
};

// Least-squares cylinder of known radius through the points (Levenberg–Marquardt on the axis'
// two angles and its foot point), started from an axis along y.
Cylinder fitCylinder(const std::vector<Vector3>& p, double r) {
  auto unpack = [](const Eigen::Vector4d& x, Vector3& point, Vector3& axis) {
    axis =
        Vector3(std::sin(x[0]) * std::cos(x[1]), std::cos(x[0]) * std::cos(x[1]), std::sin(x[1]));
    const Vector3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    point = x[2] * e1 + x[3] * e2;
  };
  auto residuals = [&](const Eigen::Vector4d& x) {
    Vector3 point, axis;
    unpack(x, point, axis);
    Eigen::VectorXd res(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vector3 v = p[i] - point;
      res[i] = (v - v.dot(axis) * axis).norm() - r;
    }
    return res;
  };
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& q : p) centroid += q / static_cast<double>(p.size());
  const Vector3 y = Vector3::UnitY(), e1 = y.unitOrthogonal(), e2 = y.cross(e1);
  Eigen::Vector4d x(0, 0, centroid.dot(e1), centroid.dot(e2));
  double lambda = 1e-3, cost = residuals(x).squaredNorm();
  for (int it = 0; it < 200; ++it) {
    const Eigen::VectorXd res = residuals(x);
    Eigen::MatrixXd j(p.size(), 4);
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d xp = x, xm = x;
      xp[k] += 1e-7;
      xm[k] -= 1e-7;
      j.col(k) = (residuals(xp) - residuals(xm)) / 2e-7;
    }
    Eigen::Matrix4d h = j.transpose() * j;
    h.diagonal() *= 1 + lambda;
    const Eigen::Vector4d candidate = x + h.ldlt().solve(-j.transpose() * res);
    const double c = residuals(candidate).squaredNorm();
    if (c < cost) {
      x = candidate;
      cost = c;
      lambda *= 0.3;
    } else {
      lambda *= 10;
    }
  }
  Cylinder out;
  unpack(x, out.point, out.axis);
  out.rms = std::sqrt(cost / static_cast<double>(p.size()));
  return out;
}

struct SeedGrasp {
  std::vector<FingerKinematics> fingers;
  std::vector<Vector3> tips;
  Cylinder cylinder;
};

SeedGrasp seedGrasp() {
  const auto hand =
      graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  SeedGrasp g;
  for (int f = 0; f < 5; ++f) {
    FingerKinematics k(hand.model.fingers[f]);
    double q[3];
    for (int j = 0; j < 3; ++j) q[j] = kPostureDeg[f][j] * std::numbers::pi / 180.0;
    REQUIRE(k.update(q) == CycleStatus::Ok);
    g.tips.push_back(k.tipPosition());
    g.fingers.push_back(k);
  }
  g.cylinder = fitCylinder(g.tips, kRadius);
  return g;
}

// Contacts at the fingertips, normals towards the cylinder axis, Jacobians at the posture; the
// 100 g weight in four task states (gravity turned about the axis by 0°, 30°, 60°, 90°, our
// reading of Fig. 7.4) at 27 centre-of-mass samples within ±com_half_width.
RobustForceProblem seedForces(const SeedGrasp& g, double contact_uncertainty,
                              double com_half_width) {
  const auto hand =
      graspd::config::loadHandConfig(graspd::testing::configPath("hands/dlr_hit2.yaml"));
  RobustForceProblem p;
  const Vector3 axis = g.cylinder.axis;
  for (int f = 0; f < 5; ++f) {
    FingerContact c;
    c.position = g.tips[f];
    const Vector3 w = g.tips[f] - g.cylinder.point;
    c.normal = -(w - w.dot(axis) * axis).normalized();
    c.jacobian.resize(3, 3);
    g.fingers[f].tipJacobian(c.jacobian);
    c.torque_limits.resize(3);
    for (int j = 0; j < 3; ++j) c.torque_limits[j] = hand.joints[j].torque_limit;
    p.contacts.push_back(c);
  }
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& t : g.tips) centroid += t / 5.0;
  p.center_of_mass = g.cylinder.point + (centroid - g.cylinder.point).dot(axis) * axis;
  const Vector3 u = (-Vector3::UnitZ() + Vector3::UnitZ().dot(axis) * axis).normalized(),
                v = axis.cross(u);
  std::vector<Vector3> gravity;
  for (const double deg : {0.0, 30.0, 60.0, 90.0}) {
    const double a = deg * std::numbers::pi / 180.0;
    gravity.push_back(9.81 * (std::cos(a) * u + std::sin(a) * v));
  }
  p.wrenches = weightWrenches(0.1, gravity, centerOfMassSamples(com_half_width, 3));
  p.friction = 0.3;
  p.cone_edges = 8;
  p.contact_uncertainty = contact_uncertainty;
  p.curvature_radius = kRadius;
  return p;
}

}  // namespace

TEST_CASE(
    "the fingertips of Fig. 7.6 lie on a 2.25 cm cylinder through the transcribed kinematics") {
  const SeedGrasp g = seedGrasp();
  // Five fingertips, four unknowns of the axis: the fit is over-determined, so a sub-millimetre
  // residual says the DH reading and the base transforms of appendix A are right.
  REQUIRE(g.cylinder.rms < 1e-3);
  // The four fingers line up along the axis, the thumb opposes them.
  REQUIRE(std::abs(g.cylinder.axis.y()) > 0.99);
}

TEST_CASE("the seed's own delta p of 1 cm on its 2.25 cm cylinder leaves no friction cone") {
  ForceOptimizer optimizer;
  const RobustForceResult r = optimizer.solve(seedForces(seedGrasp(), 0.01, 0.03));
  REQUIRE(r.status == RobustForceResult::Status::FrictionTooLow);
  // θ_max = 2 asin(0.01 / 0.045) = 25.7° exceeds atan 0.3 = 16.7°.
  REQUIRE(r.theta_max == Approx(2 * std::asin(0.01 / 0.045)));
  REQUIRE(r.reduced_friction == 0.0);
}

TEST_CASE(
    "the Fig. 7.6 posture holds the cylinder with torques of the seed's order when the contacts "
    "are known") {
  ForceOptimizer optimizer;
  const RobustForceProblem p = seedForces(seedGrasp(), 0.0, 0.01);
  REQUIRE(p.wrenches.cols() == 108);  // 4 task states × 27 centre-of-mass samples
  const RobustForceResult r = optimizer.solve(p);
  REQUIRE(r.feasible());
  REQUIRE(verifyForces(p, r).passed(1e-9));
  double largest = 0.0;
  for (int l = 0; l < r.contact_forces.cols(); ++l)
    for (const Eigen::VectorXd& t : wrenchForces(p, r, l).torques)
      largest = std::max(largest, t.cwiseAbs().maxCoeff());
  // Fig. 7.6 tables 0–0.34 N·m; the config's limits are 1.0 / 1.0 / 0.5 N·m.
  REQUIRE(largest > 0.01);
  REQUIRE(largest < 0.5);
}

TEST_CASE(
    "with 2 mm of contact uncertainty the margins of 7.15 and 7.17 exceed the thumb's joints") {
  ForceOptimizer optimizer;
  const RobustForceResult r = optimizer.solve(seedForces(seedGrasp(), 0.002, 0.01));
  REQUIRE(r.status == RobustForceResult::Status::Infeasible);
  bool thumb_torque = false;
  for (const ForceConstraint& c : r.conflicting) {
    thumb_torque = thumb_torque || (c.contact == 0 && c.kind != ForceConstraint::Kind::Friction);
  }
  REQUIRE(thumb_torque);
  REQUIRE_THAT(r.reason, Catch::Contains("torque limit") && Catch::Contains("contact 0"));
}
