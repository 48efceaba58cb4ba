// The qhull wrench hull: Ferrari–Canny ε and volume against closed forms, brute-force facet
// enumeration and ray-shooting LPs.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "planner/primitive_wrenches.hpp"
#include "planner/wrench_hull.hpp"
#include "support/lp_oracles.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

TEST_CASE("cross-polytope: 64 facets at distance r/sqrt(6), volume (2r)^6/6!") {
  const double r = 0.7;
  const WrenchHull hull = computeWrenchHull(graspd::testing::crossPolytope(r));
  REQUIRE(hull.full_dimensional);
  REQUIRE(hull.epsilon() == Approx(r / std::sqrt(6.0)).epsilon(1e-12));
  REQUIRE(hull.volume == Approx(std::pow(2 * r, 6) / 720.0).epsilon(1e-10));
  // Triangulated output: every facet of the cross-polytope is already a simplex.
  REQUIRE(hull.facetCount() == 64);
}

TEST_CASE("a hull that is not full-dimensional says so and has no volume") {
  Matrix6X flat = graspd::testing::crossPolytope(1.0);
  flat.row(5).setZero();
  const WrenchHull hull = computeWrenchHull(flat);
  REQUIRE_FALSE(hull.full_dimensional);
  REQUIRE(hull.volume == 0.0);
  REQUIRE(hull.epsilon() == 0.0);
  REQUIRE_FALSE(hull.qhull_message.empty());
}

TEST_CASE("epsilon equals the nearest facet found by brute-force enumeration") {
  std::mt19937 rng(31);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 40; ++trial) {
    WrenchSpaceOptions options;
    options.friction = 0.3 + 0.5 * (trial % 5) / 4.0;
    options.cone_edges = 4;
    options.torque_scale = 0.05;
    const auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, 3, Vector3(0.03, 0.04, 0.05));
    const Matrix6X w =
        buildPrimitiveWrenches(contacts, options).wrenches;  // 12 points: 924 six-subsets
    const WrenchHull hull = computeWrenchHull(w);
    REQUIRE(hull.full_dimensional);
    const double brute = graspd::testing::bruteForceEpsilon(w);
    REQUIRE(-hull.largestOffset() == Approx(brute).margin(1e-10));
    (brute > 0 ? inside : outside)++;
  }
  REQUIRE(inside > 5);
  REQUIRE(outside > 5);
}

TEST_CASE("epsilon equals ray shooting along the nearest facet normal and bounds every other ray") {
  std::mt19937 rng(8);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    WrenchSpaceOptions options;
    options.friction = 0.6;
    options.cone_edges = 6;
    const auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, 4, Vector3(0.03, 0.03, 0.05));
    const Matrix6X w = buildPrimitiveWrenches(contacts, options).wrenches;
    const WrenchHull hull = computeWrenchHull(w);
    const double eps = hull.epsilon();
    if (eps < 1e-6) continue;
    const Vector6 nearest = hull.normals.col(hull.nearestFacet());
    // The foot of the origin on the nearest facet lies in co(W): the ray stops exactly at ε.
    REQUIRE(graspd::testing::glpkRayShoot(w, nearest) == Approx(eps).epsilon(1e-8));
    for (int k = 0; k < 20; ++k) {
      Vector6 u = Vector6::Random().normalized();
      REQUIRE(graspd::testing::glpkRayShoot(w, u) >= eps * (1 - 1e-9));
    }
    // Every facet plane supports co(W): max_j n_f·w_j = −offset_f.
    for (int f = 0; f < hull.facetCount(); ++f) {
      REQUIRE((hull.normals.col(f).transpose() * w).maxCoeff() ==
              Approx(-hull.offsets[f]).margin(1e-10));
    }
    ++checked;
  }
  REQUIRE(checked > 10);
}
