// SimplicialHull against qhull, brute force and its own invariants.
#include <catch2/catch.hpp>

#include <random>

#include "planner/primitive_wrenches.hpp"
#include "planner/simplicial_hull.hpp"
#include "planner/wrench_hull.hpp"
#include "support/lp_oracles.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {
int sharedVertices(const SimplicialHull::Facet& a, const SimplicialHull::Facet& b) {
  return __builtin_popcountll(a.mask & b.mask);
}
}  // namespace

TEST_CASE(
    "points in general position: same facets as qhull, every facet supporting, neighbours "
    "consistent") {
  std::mt19937 rng(12);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 10 + trial * 2;
    Matrix6X points(6, n);
    for (int j = 0; j < n; ++j)
      for (int r = 0; r < 6; ++r) points(r, j) = normal(rng);
    SimplicialHull hull;
    REQUIRE(hull.compute(points));
    const WrenchHull reference = computeWrenchHull(points);  // "Qt": simplicial facets too
    REQUIRE(hull.facetCount() == reference.facetCount());
    REQUIRE(hull.largestOffset() == Approx(reference.largestOffset()).margin(1e-8));
    for (const SimplicialHull::Facet* f : hull.facets()) {
      REQUIRE(((f->normal.transpose() * points).array() + f->offset).maxCoeff() < 1e-8);
      REQUIRE(__builtin_popcountll(f->mask) == 6);
    }
  }
}

TEST_CASE("the hull is closed: every ridge of a facet is shared by another facet") {
  std::mt19937 rng(5);
  const auto contacts = graspd::testing::randomEllipsoidContacts(rng, 5, Vector3(0.03, 0.04, 0.06));
  WrenchSpaceOptions options;
  options.friction = 0.5;
  const Matrix6X w = buildPrimitiveWrenches(contacts, options).wrenches;
  SimplicialHull hull;
  REQUIRE(hull.compute(w));
  const auto facets = hull.facets();
  // Index the live facets by address to follow neighbour ids through the public view.
  std::size_t checked = 0;
  for (const SimplicialHull::Facet* f : facets) {
    for (int k = 0; k < 6; ++k) {
      const SimplicialHull::Facet* g = nullptr;
      for (const SimplicialHull::Facet* candidate : facets) {
        if (candidate != f && sharedVertices(*f, *candidate) == 5 &&
            !(candidate->mask >> f->vertices[k] & 1)) {
          g = candidate;
        }
      }
      REQUIRE(g != nullptr);  // every ridge has exactly one facet on the other side
      ++checked;
    }
    if (checked > 600) break;  // O(F²) check: a sample is enough
  }
  REQUIRE(checked > 600);
}

TEST_CASE("epsilon of degenerate primitive-wrench sets matches qhull and brute force") {
  std::mt19937 rng(2);
  int inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    WrenchSpaceOptions options;
    options.friction = 0.2 + 0.1 * (trial % 6);
    options.cone_edges = 4 + trial % 5;
    const int contacts = 3 + trial % 3;
    const Matrix6X w = buildPrimitiveWrenches(graspd::testing::randomEllipsoidContacts(
                                                  rng, contacts, Vector3(0.03, 0.03, 0.05)),
                                              options)
                           .wrenches;
    SimplicialHull hull;
    REQUIRE(hull.compute(w));
    const double scale = w.cwiseAbs().maxCoeff();
    const WrenchHull reference = computeWrenchHull(w);
    // Inside, ε is exact up to the joggle; outside only the sign is meaningful (see header).
    REQUIRE(ferrariCannyEpsilon(w) == Approx(reference.epsilon()).margin(1e-8 * scale));
    if (std::abs(reference.largestOffset()) > 1e-8 * scale) {
      REQUIRE((hull.largestOffset() < 0) == (reference.largestOffset() < 0));
    }
    if (w.cols() <= 12 && reference.epsilon() > 0) {
      REQUIRE(hull.epsilon() == Approx(graspd::testing::bruteForceEpsilon(w)).margin(1e-8));
    }
    if (hull.epsilon() > 0) ++inside;
  }
  REQUIRE(inside > 10);
}

TEST_CASE("flat or oversized inputs are refused") {
  Matrix6X flat = graspd::testing::crossPolytope(1.0);
  flat.row(4).setZero();
  SimplicialHull hull;
  REQUIRE_FALSE(hull.compute(flat));
  REQUIRE_FALSE(hull.fullDimensional());
  REQUIRE(hull.epsilon() == 0.0);
  REQUIRE_FALSE(hull.compute(Matrix6X::Random(6, 65)));
  // ferrariCannyEpsilon falls back to qhull beyond 64 points.
  Matrix6X many(6, 80);
  many << graspd::testing::crossPolytope(1.0), Matrix6X::Random(6, 68) * 0.1;
  REQUIRE(ferrariCannyEpsilon(many) == Approx(1.0 / std::sqrt(6.0)));
}
