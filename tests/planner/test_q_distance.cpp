// Q-distance values: closed forms, the GLPK oracle, scaling, bounds, degeneracy reporting.
#include <catch2/catch.hpp>

#include <random>

#include "planner/primitive_wrenches.hpp"
#include "planner/q_distance.hpp"
#include "planner/q_distance_reference.hpp"
#include "planner/wrench_hull.hpp"
#include "support/lp_oracles.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;
using graspd::testing::crossPolytope;

namespace {
QSet crossPolytopeQ() {
  return QSet::fromVertices(crossPolytope(1.0));
}

PrimitiveWrenches randomGrasp(std::mt19937& rng, int contacts) {
  std::uniform_real_distribution<double> mu(0.2, 0.9);
  WrenchSpaceOptions options;
  options.friction = mu(rng);
  options.cone_edges = 4 + static_cast<int>(rng() % 5);
  options.torque_scale = 0.05;
  return buildPrimitiveWrenches(
      graspd::testing::randomEllipsoidContacts(rng, contacts, Vector3(0.03, 0.04, 0.06)), options);
}
}  // namespace

TEST_CASE("with Q the unit cross-polytope the Q-norm is the L1 norm: closed forms") {
  const double r = 0.2;
  QDistanceSolver solver(crossPolytopeQ());
  const Matrix6X w = crossPolytope(r);
  const QDistanceResult inside = solver.distance(w, Vector6::Zero());
  REQUIRE(inside.inside);
  REQUIRE(inside.value == Approx(-r).epsilon(1e-12));  // the L1 ball of radius r itself
  Vector6 p;
  p << 0.3, -0.2, 0.1, 0, 0, 0;
  const QDistanceResult outside = solver.distance(w, p);
  REQUIRE_FALSE(outside.inside);
  REQUIRE(outside.value == Approx(p.lpNorm<1>() - r).epsilon(1e-12));  // L1 distance to the L1 ball
}

TEST_CASE("default simplex Q inside a cross-polytope: d = -r / max_k |q_k|_1") {
  const double r = 0.3;
  QDistanceSolver solver;
  const Matrix6X& q = solver.qSet().vertices();
  double worst = 0.0;
  for (int k = 0; k < q.cols(); ++k) worst = std::max(worst, q.col(k).lpNorm<1>());
  const QDistanceResult d = solver.minus(crossPolytope(r), Vector6::Zero(), true);
  REQUIRE(d.value == Approx(-r / worst).epsilon(1e-12));
  REQUIRE(q.col(d.active_vertex).lpNorm<1>() == Approx(worst));
}

TEST_CASE("the default Q is a regular simplex of circumradius 1 centred on the origin") {
  const QSet q = QSet::regularSimplex();
  REQUIRE(q.size() == 7);
  REQUIRE(q.vertices().rowwise().sum().norm() < 1e-14);
  for (int k = 0; k < 7; ++k) {
    REQUIRE(q.vertices().col(k).norm() == Approx(1.0).epsilon(1e-14));
    for (int l = k + 1; l < 7; ++l)
      REQUIRE(q.vertices().col(k).dot(q.vertices().col(l)) == Approx(-1.0 / 6.0).epsilon(1e-13));
  }
}

TEST_CASE("dense Q-distance equals the GLPK formulation on random grasps and random points") {
  std::mt19937 rng(2024);
  QDistanceSolver simplex_q;
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const PrimitiveWrenches w = randomGrasp(rng, 3 + trial % 3);
    std::normal_distribution<double> n(0.0, 0.3);
    Vector6 p = Vector6::Zero();
    if (trial % 3 == 0) p << n(rng), n(rng), n(rng), n(rng), n(rng), n(rng);
    const QDistanceResult d = simplex_q.distance(w.wrenches, p);
    REQUIRE(d.solved);
    if (d.inside) {
      REQUIRE(
          d.value ==
          Approx(referenceQDistanceMinus(w.wrenches, simplex_q.qSet().vertices(), p)).margin(1e-9));
      ++inside;
    } else {
      REQUIRE(
          d.value ==
          Approx(referenceQDistancePlus(w.wrenches, simplex_q.qSet().vertices(), p)).margin(1e-9));
      REQUIRE(d.value > 0.0);
      ++outside;
    }
  }
  REQUIRE(inside > 50);
  REQUIRE(outside > 50);
}

TEST_CASE("scaling Q by s scales the Q-distance by 1/s") {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 100; ++trial) {
    const PrimitiveWrenches w = randomGrasp(rng, 4);
    std::uniform_real_distribution<double> su(0.2, 5.0);
    const double s = su(rng);
    QDistanceSolver unit, scaled(QSet::regularSimplex().scaled(s));
    const QDistanceResult a = unit.distance(w.wrenches, Vector6::Zero());
    const QDistanceResult b = scaled.distance(w.wrenches, Vector6::Zero());
    REQUIRE(a.inside == b.inside);
    REQUIRE(b.value == Approx(a.value / s).epsilon(1e-9).margin(1e-12));
  }
}

TEST_CASE("d_Q minus is bracketed by Ferrari-Canny: eps <= |d| <= 6 eps for the unit simplex") {
  // Q ⊂ unit ball and Q ⊃ ball of radius 1/6 (its inradius), so εQ ⊂ co(W) ⊃ (|d|/6)·ball.
  std::mt19937 rng(5);
  QDistanceSolver solver;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const PrimitiveWrenches w = randomGrasp(rng, 4 + trial % 2);
    const QDistanceResult d = solver.distance(w.wrenches, Vector6::Zero());
    if (!d.inside || d.value > -1e-9) continue;
    const double eps = computeWrenchHull(w.wrenches).epsilon();
    REQUIRE(eps <= -d.value * (1 + 1e-9));
    REQUIRE(-d.value <= 6 * eps * (1 + 1e-9));
    ++checked;
  }
  REQUIRE(checked > 40);
}

TEST_CASE("degenerate optima are reported instead of differentiated") {
  QDistanceSolver l1(crossPolytopeQ());
  // The L1 ball in the L1 ball: every vertex of Q ties.
  const QDistanceResult tie = l1.minus(crossPolytope(0.2), Vector6::Zero(), true);
  REQUIRE(tie.differentiability != Differentiability::Differentiable);
  REQUIRE(tie.wrench_gradient.size() == 0);
  // A point on the boundary: zero distance.
  Vector6 corner = Vector6::Zero();
  corner[0] = 0.2;
  const QDistanceResult boundary = l1.distance(crossPolytope(0.2), corner, true);
  REQUIRE(boundary.value == Approx(0.0).margin(1e-12));
  REQUIRE(boundary.differentiability == Differentiability::ZeroDistance);
  // Outside along a vertex direction: |B+| < m + 1 (the nearest point is a vertex).
  Vector6 far = 2 * corner;
  const QDistanceResult vertex = l1.plus(crossPolytope(0.2), far, true);
  REQUIRE(vertex.value == Approx(0.2));
  REQUIRE(vertex.differentiability == Differentiability::DegenerateBasis);
}
