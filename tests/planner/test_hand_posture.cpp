// Derivatives the planner relies on, each against central finite differences: SO(3) right
// Jacobian, posture point Jacobians (joints and wrist), shape normal Jacobians and signed-
// distance gradients, surface-contact wrench derivatives, the RHC residual Jacobians, and the
// Q-distance gradient through the whole chain.
#include <catch2/catch.hpp>

#include <random>

#include "config/hand_config.hpp"
#include "planner/closing_posture.hpp"
#include "planner/posture_problem.hpp"
#include "planner/surface_contact_wrenches.hpp"
#include "support/config_paths.hpp"

using namespace graspd::planner;
using graspd::testing::configPath;

namespace {

constexpr double kStep = 1e-6;

HandModel dlr() {
  return graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
}
HandModel threeFinger() {
  return graspd::config::loadHandConfig(configPath("hands/generic_three_finger.yaml")).model;
}

// A posture with joints inside their limits and a generic wrist pose (rotation angle ~2 rad, so
// the right Jacobian is far from the identity).
Eigen::VectorXd randomPosture(const HandPosture& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const HandModel& h = p.hand();
  Eigen::VectorXd v(p.variableCount());
  for (int f = 0; f < h.fingerCount(); ++f)
    for (int k = 0; k < h.fingers[f].actuated_count; ++k)
      v[h.jointOffset(f) + k] = h.lower[f][k] + unit(rng) * (h.upper[f][k] - h.lower[f][k]);
  v.segment<3>(p.wristIndex()) = Vector3(0.03, -0.05, 0.02);
  v.segment<3>(p.wristIndex() + 3) = Vector3(1.1, -0.9, 1.4);
  return v;
}

template <class PointFn>
Eigen::MatrixXd numericJacobian(HandPosture& p, const Eigen::VectorXd& v, PointFn point) {
  Eigen::MatrixXd j(3, v.size());
  Eigen::VectorXd x = v;
  for (int k = 0; k < v.size(); ++k) {
    x[k] = v[k] + kStep;
    p.update(x);
    const Vector3 up = point();
    x[k] = v[k] - kStep;
    p.update(x);
    j.col(k) = (up - point()) / (2 * kStep);
    x[k] = v[k];
  }
  p.update(v);
  return j;
}

}  // namespace

TEST_CASE("the SO(3) right Jacobian and the rotation vector round trip") {
  const Vector3 r(0.7, -1.9, 0.4), x(0.1, 0.2, -0.3);
  Eigen::Matrix3d numeric;
  for (int k = 0; k < 3; ++k) {
    Vector3 d = Vector3::Zero();
    d[k] = kStep;
    numeric.col(k) = (rotationFromVector(r + d) * x - rotationFromVector(r - d) * x) / (2 * kStep);
  }
  const Matrix3 analytic = -rotationFromVector(r) * crossMatrix(x) * rightJacobianSO3(r);
  CHECK((analytic - numeric).norm() < 1e-8);
  CHECK((rotationVectorFrom(rotationFromVector(r)) - r).norm() < 1e-12);  // |r| < π
  CHECK((rightJacobianSO3(Vector3(1e-6, 0, 0)) - Matrix3::Identity()).norm() < 1e-6);
}

TEST_CASE("posture Jacobians of fingertips, link points and hand points match differences") {
  std::mt19937_64 rng(11);
  for (const HandModel& hand : {dlr(), threeFinger()}) {
    HandPosture p(hand);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd v = randomPosture(p, rng);
      p.update(v);
      for (int f = 0; f < hand.fingerCount(); ++f) {
        const Eigen::MatrixXd num = numericJacobian(p, v, [&] { return p.tip(f); });
        CHECK((p.tipJacobian(f) - num).norm() < 1e-8);
        const LinkCapsule& c = hand.link_capsules[f].back();
        const Vector3 local = 0.3 * c.from + 0.7 * c.to;
        const Eigen::MatrixXd num_link =
            numericJacobian(p, v, [&] { return p.linkPoint(f, c.row, local); });
        CHECK((p.linkPointJacobian(f, c.row, local) - num_link).norm() < 1e-8);
        // The finger's own Jacobian in {O} is the joint block of its tip Jacobian.
        CHECK((p.fingerJacobianInObject(f) -
               p.tipJacobian(f).middleCols(hand.jointOffset(f), hand.fingers[f].actuated_count))
                  .norm() < 1e-14);
      }
      const Vector3 on_palm = hand.palm_plates[0].corners[1];
      const Eigen::MatrixXd num_palm = numericJacobian(p, v, [&] { return p.handPoint(on_palm); });
      CHECK((p.handPointJacobian(on_palm) - num_palm).norm() < 1e-8);
      CHECK((p.toHand(p.handPoint(on_palm)) - on_palm).norm() < 1e-15);
    }
  }
}

TEST_CASE("normal Jacobians and signed-distance gradients of every shape match differences") {
  std::vector<std::unique_ptr<ObjectShape>> shapes;
  shapes.push_back(makeSphere(0.04));
  shapes.push_back(makeCylinder(0.0225, 0.13));
  shapes.push_back(makeBox(Vector3(0.03, 0.02, 0.05)));
  shapes.push_back(makeEllipsoid(Vector3(0.03, 0.04, 0.06)));
  const Vector3 points[] = {Vector3(0.031, 0.012, 0.021), Vector3(-0.01, 0.05, -0.02),
                            Vector3(0.002, -0.011, 0.004)};  // outside, outside, inside
  for (const auto& shape : shapes) {
    for (const Vector3& p : points) {
      Matrix3 num_n;
      Vector3 num_g;
      for (int k = 0; k < 3; ++k) {
        Vector3 d = Vector3::Zero();
        d[k] = kStep;
        num_n.col(k) = (shape->outwardNormal(p + d) - shape->outwardNormal(p - d)) / (2 * kStep);
        num_g[k] = (shape->signedDistance(p + d) - shape->signedDistance(p - d)) / (2 * kStep);
      }
      INFO(shape->kind() << " at " << p.transpose());
      CHECK((shape->outwardNormalJacobian(p) - num_n).norm() < 1e-5 * (1 + num_n.norm()));
      CHECK((signedDistanceGradient(*shape, p) - num_g).norm() < 1e-6);
    }
  }
}

TEST_CASE("surface-contact wrench derivatives match differences, normals turning included") {
  const auto shape = makeEllipsoid(Vector3(0.03, 0.04, 0.06));
  Matrix3X p(3, 3);
  p.col(0) = shape->project(Vector3(0.1, 0.02, 0.03));
  p.col(1) = shape->project(Vector3(-0.05, 0.08, -0.02));
  p.col(2) = shape->project(Vector3(0.01, -0.09, 0.04));
  WrenchSpaceOptions o;
  o.friction = 0.4;
  o.cone_edges = 6;
  o.torque_scale = 0.05;
  o.center = Vector3(0.002, -0.001, 0.003);
  for (const auto norm : {EdgeNormalization::UnitNormal, EdgeNormalization::UnitLength}) {
    o.normalization = norm;
    const SurfaceContactWrenches w = surfaceContactWrenches(*shape, p, o);
    for (int j = 0; j < w.wrenches.size(); ++j) {
      const int i = w.wrenches.contact_of[j];
      Eigen::Matrix<double, 6, 3> num;
      for (int a = 0; a < 3; ++a) {
        Matrix3X up = p, down = p;
        up(a, i) += kStep;
        down(a, i) -= kStep;
        num.col(a) = (surfaceContactWrenches(*shape, up, o).wrenches.wrenches.col(j) -
                      surfaceContactWrenches(*shape, down, o).wrenches.wrenches.col(j)) /
                     (2 * kStep);
      }
      CHECK((w.jacobians[j] - num).norm() < 1e-6);
    }
    // The values are buildPrimitiveWrenches' with the surface normals.
    std::vector<Contact> contacts;
    for (int i = 0; i < 3; ++i) contacts.push_back({p.col(i), -shape->outwardNormal(p.col(i))});
    CHECK((w.wrenches.wrenches - buildPrimitiveWrenches(contacts, o).wrenches).norm() == 0.0);
  }
}

TEST_CASE("RHC residual Jacobians and the d_Q gradient through the posture match differences") {
  const auto shape = makeEllipsoid(Vector3(0.035, 0.045, 0.05));
  PostureProblemSettings s;
  s.wrench.friction = 0.5;
  s.wrench.cone_edges = 6;
  s.wrench.torque_scale = shape->boundingRadius();
  PostureProblem problem(HandPosture(threeFinger()), *shape, s);
  // The closing posture from a start: fingertips on the ellipsoid, a generic grasp.
  const auto poses = startWristPoses(problem.posture().hand(), 4, 5);
  std::mt19937_64 rng(3);
  int differentiable = 0, compared_depths = 0;
  for (const auto& pose : poses) {
    const Eigen::VectorXd v = closingPosture(problem.posture(), *shape, pose);
    const int n = problem.variableCount();
    auto numeric = [&](auto residuals) {
      Eigen::VectorXd r0, up, down;
      residuals(v, r0, nullptr);
      Eigen::MatrixXd j(r0.size(), n);
      Eigen::VectorXd x = v;
      for (int k = 0; k < n; ++k) {
        x[k] = v[k] + kStep;
        residuals(x, up, nullptr);
        x[k] = v[k] - kStep;
        residuals(x, down, nullptr);
        x[k] = v[k];
        j.col(k) = (up - down) / (2 * kStep);
      }
      return j;
    };
    Eigen::VectorXd r;
    Eigen::MatrixXd jac;
    problem.surfaceResiduals(v, r, &jac);
    CHECK((jac - numeric([&](auto&&... a) { problem.surfaceResiduals(a...); })).norm() < 1e-6);
    // The solids' depth: compared where the solid is within 1 cm of the surface, which is where
    // the constraint acts; deeper inside, the models' signed distance has the medial axis's
    // kinks (and an ellipsoid's interior projection its degenerate roots near the centre).
    problem.penetrationResiduals(v, r, &jac);
    const Eigen::MatrixXd depth_numeric =
        numeric([&](auto&&... a) { problem.penetrationResiduals(a...); });
    for (int row = 0; row < r.size(); ++row) {
      if (r[row] > 0.01) continue;
      INFO(problem.solidName(row) << ", depth " << r[row] << " m");
      CHECK((jac.row(row) - depth_numeric.row(row)).norm() < 1e-6);
      ++compared_depths;
    }

    // d_Q: compare only where the LP reports a differentiable optimum.
    const SurfaceContactWrenches w = surfaceContactWrenches(*shape, problem.contactPoints(v), s.wrench);
    QDistanceSolver solver(s.q);
    if (solver.distance(w.wrenches.wrenches, Vector6::Zero(), true).differentiability !=
        Differentiability::Differentiable)
      continue;
    ++differentiable;
    Eigen::VectorXd g;
    problem.qDistance(v, &g);
    Eigen::VectorXd num(n), x = v;
    for (int k = 0; k < n; ++k) {
      x[k] = v[k] + kStep;
      const double up = problem.qDistance(x, nullptr);
      x[k] = v[k] - kStep;
      num[k] = (up - problem.qDistance(x, nullptr)) / (2 * kStep);
      x[k] = v[k];
    }
    CHECK((g - num).norm() < 1e-5 * (1 + num.norm()));
  }
  CHECK(differentiable >= 1);
  CHECK(compared_depths >= 6);
}
