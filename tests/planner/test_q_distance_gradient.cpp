// Exact Q-distance derivatives (eq. 3.4 and its d_Q⁻ twin) against central finite differences.
#include <catch2/catch.hpp>

#include <random>

#include "planner/primitive_wrenches.hpp"
#include "planner/q_distance.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {

WrenchSpaceOptions randomOptions(std::mt19937& rng) {
  std::uniform_real_distribution<double> mu(0.2, 0.9);
  WrenchSpaceOptions options;
  options.friction = mu(rng);
  options.cone_edges = 4 + static_cast<int>(rng() % 5);
  options.torque_scale = 0.05;
  options.center = Vector3(0.002, -0.003, 0.001);
  return options;
}

double relativeError(double analytic, double numeric) {
  return std::abs(analytic - numeric) /
         std::max(1e-3, std::max(std::abs(analytic), std::abs(numeric)));
}

}  // namespace

TEST_CASE("d_Q gradient with respect to the primitive wrenches matches central differences") {
  std::mt19937 rng(99);
  QDistanceSolver solver;
  int minus_checked = 0, plus_checked = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, 3 + trial % 3, Vector3(0.03, 0.04, 0.05));
    const Matrix6X w = buildPrimitiveWrenches(contacts, randomOptions(rng)).wrenches;
    const QDistanceResult d = solver.distance(w, Vector6::Zero(), true);
    if (d.differentiability != Differentiability::Differentiable) continue;
    const double h = 1e-7;
    for (int j = 0; j < w.cols(); ++j) {
      for (int r = 0; r < 6; ++r) {
        Matrix6X wp = w, wm = w;
        wp(r, j) += h;
        wm(r, j) -= h;
        const double fd = (solver.distance(wp, Vector6::Zero()).value -
                           solver.distance(wm, Vector6::Zero()).value) /
                          (2 * h);
        REQUIRE(relativeError(d.wrench_gradient(r, j), fd) < 1e-5);
      }
    }
    (d.inside ? minus_checked : plus_checked)++;
  }
  // The property must have been exercised on both branches.
  REQUIRE(minus_checked >= 10);
  REQUIRE(plus_checked >= 10);
}

TEST_CASE("d_Q gradient with respect to contact positions matches central differences") {
  std::mt19937 rng(123);
  QDistanceSolver solver;
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, 3 + trial % 3, Vector3(0.03, 0.03, 0.05));
    const WrenchSpaceOptions options = randomOptions(rng);
    const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
    const QDistanceResult d = solver.distance(w.wrenches, Vector6::Zero(), true);
    if (d.differentiability != Differentiability::Differentiable) continue;
    const Matrix3X grad = positionGradient(w, d.wrench_gradient);
    const double h = 1e-8;  // m
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        auto plus = contacts, minus = contacts;
        plus[i].position[axis] += h;
        minus[i].position[axis] -= h;
        const double dp =
            solver.distance(buildPrimitiveWrenches(plus, options).wrenches, Vector6::Zero()).value;
        const double dm =
            solver.distance(buildPrimitiveWrenches(minus, options).wrenches, Vector6::Zero()).value;
        // Gradients are O(1/ρ) = O(20) per metre; compare relative to that scale.
        const double fd = (dp - dm) / (2 * h);
        REQUIRE(std::abs(grad(axis, i) - fd) / std::max(1.0, std::abs(fd)) < 1e-5);
      }
    }
    ++checked;
  }
  REQUIRE(checked >= 20);
}
