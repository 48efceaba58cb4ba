// Independent contact regions: nesting in Q_r and under uncertainty, and the guarantee that any
// choice of one node per region keeps the required quality.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <algorithm>
#include <random>
#include <set>

#include "planner/independent_contact_regions.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/invalid_input.hpp"

using namespace graspd::planner;

namespace {

struct Scene {
  std::unique_ptr<ObjectShape> shape;
  SurfaceGraph graph;
  std::vector<int> nodes;
  WrenchSpaceOptions options;
};

int nearestNode(const SurfaceGraph& g, const Vector3& p) {
  Eigen::Index best;
  (g.points.colwise() - p).colwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

// A four-finger grasp of a box and of an ellipsoid (the seed's §4 examples are an ellipse and a
// parallelepiped), contacts near the given directions.
Scene scene(bool box) {
  Scene s;
  s.shape = box ? makeBox(Vector3(0.03, 0.02, 0.05)) : makeEllipsoid(Vector3(0.03, 0.04, 0.06));
  s.graph = discretizeSurface(*s.shape, 72, 48);
  if (box) {
    // On the four side faces, away from the edges (a box's edges have no single normal).
    for (const Vector3& p : {Vector3(0.03, 0.005, 0.01), Vector3(-0.03, -0.004, -0.012),
                             Vector3(0.006, 0.02, -0.01), Vector3(-0.005, -0.02, 0.015)}) {
      s.nodes.push_back(nearestNode(s.graph, p));
    }
  } else {
    for (const Vector3& d : {Vector3(1, 0.2, 0.3), Vector3(-1, 0.3, -0.2), Vector3(0.2, 1, -0.4),
                             Vector3(-0.3, -1, 0.3)}) {
      s.nodes.push_back(nearestNode(s.graph, s.shape->project(0.1 * d.normalized())));
    }
  }
  s.options.friction = 0.5;
  s.options.cone_edges = 6;
  s.options.torque_scale = 0.05;
  return s;
}

std::size_t total(const IcrResult& r) {
  std::size_t n = 0;
  for (const auto& region : r.regions) n += region.size();
  return n;
}

bool nested(const IcrResult& small, const IcrResult& large) {
  for (std::size_t i = 0; i < small.regions.size(); ++i) {
    const std::set<int> big(large.regions[i].begin(), large.regions[i].end());
    for (const int n : small.regions[i])
      if (!big.count(n)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a smaller required quality gives larger, nested regions") {
  for (const bool box : {false, true}) {
    INFO((box ? "box" : "ellipsoid"));
    const Scene s = scene(box);
    const IcrResult strict = independentContactRegions(s.graph, s.nodes, s.options, 0.8);
    const IcrResult loose = independentContactRegions(s.graph, s.nodes, s.options, 0.3);
    REQUIRE(strict.force_closed);
    REQUIRE(strict.required_quality == Approx(0.8 * strict.starting_quality));
    REQUIRE(nested(strict, loose));
    REQUIRE(total(loose) > 4 * 10);  // real regions, not just the starting nodes
    // On the ellipsoid every extra margin of quality costs area; on the box's flat faces the
    // regions can stay whole faces (bounded by the edges, where the normal jumps).
    if (box) {
      REQUIRE(total(loose) >= total(strict));
    } else {
      REQUIRE(total(loose) > total(strict));
    }
  }
}

TEST_CASE("any node of every region keeps the required quality") {
  const Scene s = scene(false);
  const IcrResult r = independentContactRegions(s.graph, s.nodes, s.options, 0.5);
  std::mt19937 rng(3);
  for (int combo = 0; combo < 200; ++combo) {
    std::vector<Contact> landed;
    for (const auto& region : r.regions) {
      const int n = region[rng() % region.size()];
      landed.push_back({s.graph.points.col(n), s.graph.normals.col(n)});
    }
    REQUIRE(ferrariCannyEpsilon(buildPrimitiveWrenches(landed, s.options).wrenches) >=
            r.required_quality - 1e-9);
  }
}

TEST_CASE("uncertain friction, position and normals shrink the regions") {
  const Scene s = scene(false);
  const IcrResult nominal = independentContactRegions(s.graph, s.nodes, s.options, 0.3);
  IcrUncertainty friction;
  friction.friction_reduction = 2.0;  // ICR_min for μ/2
  const IcrResult low_friction =
      independentContactRegions(s.graph, s.nodes, s.options, 0.3, friction);
  REQUIRE(low_friction.starting_quality < nominal.starting_quality);
  REQUIRE(total(low_friction) < total(nominal));
  IcrUncertainty position;
  position.position_error = 0.002;
  const IcrResult shifted = independentContactRegions(s.graph, s.nodes, s.options, 0.3, position);
  REQUIRE(shifted.starting_quality == Approx(nominal.starting_quality));
  REQUIRE(nested(shifted, nominal));  // same zones pushed further out
  REQUIRE(total(shifted) < total(nominal));
  IcrUncertainty normals;
  normals.normal_error = 0.1;
  REQUIRE(total(independentContactRegions(s.graph, s.nodes, s.options, 0.3, normals)) <
          total(nominal));
}

TEST_CASE("bad region requests are rejected naming the field") {
  const Scene s = scene(false);
  REQUIRE_THROWS_WITH(independentContactRegions(s.graph, s.nodes, s.options, 0.0),
                      Catch::Contains("alpha"));
  REQUIRE_THROWS_WITH(independentContactRegions(s.graph, {0, 1, 2, 99999}, s.options, 0.5),
                      Catch::Contains("contact_nodes[3]"));
  IcrUncertainty bad;
  bad.friction_reduction = 0.5;
  REQUIRE_THROWS_WITH(independentContactRegions(s.graph, s.nodes, s.options, 0.5, bad),
                      Catch::Contains("friction_reduction"));
  bad = {};
  bad.normal_error = 1.0;  // beyond atan 0.5
  REQUIRE_THROWS_WITH(independentContactRegions(s.graph, s.nodes, s.options, 0.5, bad),
                      Catch::Contains("uncertainty.normal_error") && Catch::Contains("no cone"));
  // Exactly at the friction angle nothing is left; far beyond it (past π/2 + atan μ, where the
  // printed tan wraps round to a positive value again) neither.
  for (const double tilt : {std::atan(0.5 / 1.0), std::numbers::pi / 2 + std::atan(0.5) + 0.3}) {
    bad.normal_error = tilt;
    REQUIRE_THROWS_WITH(independentContactRegions(s.graph, s.nodes, s.options, 0.5, bad),
                        Catch::Contains("no cone"));
  }
}
