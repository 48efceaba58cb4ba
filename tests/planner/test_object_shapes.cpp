// Object models: projections, signed distances, normals and curvature against closed forms and
// dense sampling; the discretised surface graph.
#include <catch2/catch.hpp>

#include <queue>
#include <random>

#include "planner/object_shape.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {

std::vector<std::unique_ptr<ObjectShape>> surfaceShapes() {
  std::vector<std::unique_ptr<ObjectShape>> s;
  s.push_back(makeSphere(0.03));
  s.push_back(makeCylinder(0.0225, 0.13));
  s.push_back(makeBox(Vector3(0.02, 0.03, 0.05)));
  s.push_back(makeEllipsoid(Vector3(0.02, 0.035, 0.05)));
  return s;
}

// Distance from p to a dense sampling of the surface map: an upper bound on |sd| that tends to it.
double sampledDistance(const ObjectShape& shape, const Vector3& p, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < 2 * n; ++i)
      best = std::min(best, (shape.surfacePoint(i / (2.0 * n), j / double(n)) - p).norm());
  return best;
}

}  // namespace

TEST_CASE("surface maps land on the surface and normals are outward unit vectors") {
  for (const auto& shape : surfaceShapes()) {
    INFO(shape->kind());
    for (int j = 0; j <= 20; ++j) {
      for (int i = 0; i < 20; ++i) {
        const Vector3 p = shape->surfacePoint(i / 20.0, j / 20.0);
        REQUIRE(std::abs(shape->signedDistance(p)) < 1e-12);
        const Vector3 n = shape->outwardNormal(p);
        REQUIRE(n.norm() == Approx(1.0).epsilon(1e-12));
        // Outward: a step along n leaves the object, a step against it enters.
        REQUIRE(shape->signedDistance(p + 1e-4 * n) > 0.0);
        REQUIRE(shape->signedDistance(p - 1e-4 * n) < 0.0);
      }
    }
  }
}

TEST_CASE("signed distance and projection agree with dense sampling, inside and out") {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (const auto& shape : surfaceShapes()) {
    INFO(shape->kind());
    for (int k = 0; k < 60; ++k) {
      const Vector3 p(u(rng), u(rng), u(rng));
      const double sd = shape->signedDistance(p);
      const Vector3 q = shape->project(p);
      REQUIRE(std::abs(shape->signedDistance(q)) < 1e-10);
      REQUIRE((p - q).norm() == Approx(std::abs(sd)).margin(1e-10));
      // Sampling 400 × 200 points bounds the distance from above within its spacing (~1 mm).
      const double sampled = sampledDistance(*shape, p, 200);
      REQUIRE(std::abs(sd) <= sampled + 1e-12);
      REQUIRE(sampled - std::abs(sd) < 1.5e-3);
    }
  }
}

TEST_CASE("curvature radii by hand") {
  REQUIRE(makeSphere(0.03)->curvatureRadius(Vector3(0, 0.03, 0)) == Approx(0.03));
  const auto cyl = makeCylinder(0.0225, 0.13);
  REQUIRE(cyl->curvatureRadius(Vector3(0.0225, 0, 0.01)) == Approx(0.0225));
  REQUIRE(std::isinf(cyl->curvatureRadius(Vector3(0.001, 0.002, 0.065))));
  REQUIRE(
      std::isinf(makeBox(Vector3(0.02, 0.03, 0.05))->curvatureRadius(Vector3(0.02, 0.01, 0.0))));
  // Ellipsoid at (a, 0, 0): principal radii b²/a and c²/a; the smallest is reported.
  const auto e = makeEllipsoid(Vector3(0.02, 0.035, 0.05));
  REQUIRE(e->curvatureRadius(Vector3(0.02, 0, 0)) == Approx(0.035 * 0.035 / 0.02).epsilon(1e-9));
  REQUIRE(e->curvatureRadius(Vector3(0, 0, 0.05)) == Approx(0.02 * 0.02 / 0.05).epsilon(1e-9));
}

TEST_CASE(
    "discretised surfaces: on the surface, inward normals, a connected symmetric graph of near "
    "neighbours") {
  for (const auto& shape : surfaceShapes()) {
    INFO(shape->kind());
    const SurfaceGraph g = discretizeSurface(*shape, 40, 30);
    REQUIRE(g.points.cols() == 1200);
    for (int k = 0; k < g.points.cols(); ++k) {
      REQUIRE(std::abs(shape->signedDistance(g.points.col(k))) < 1e-12);
      REQUIRE((g.normals.col(k) + shape->outwardNormal(g.points.col(k))).norm() < 1e-12);
      for (const int n : g.neighbours[k]) {
        REQUIRE(std::count(g.neighbours[n].begin(), g.neighbours[n].end(), k) == 1);
        REQUIRE((g.points.col(k) - g.points.col(n)).norm() < 0.02);
      }
    }
    std::vector<bool> seen(g.points.cols(), false);
    std::queue<int> frontier;
    frontier.push(0);
    seen[0] = true;
    int reached = 1;
    while (!frontier.empty()) {
      const int k = frontier.front();
      frontier.pop();
      for (const int n : g.neighbours[k])
        if (!seen[n]) seen[n] = true, ++reached, frontier.push(n);
    }
    REQUIRE(reached == g.points.cols());
  }
}

TEST_CASE("bad object dimensions are rejected naming the field") {
  REQUIRE_THROWS_WITH(makeSphere(-0.01), Catch::Contains("dimensions") && Catch::Contains("> 0"));
  REQUIRE_THROWS_WITH(makeCylinder(0.02, 0.0), Catch::Contains("height"));
  REQUIRE_THROWS_AS(makeBox(Vector3(0.01, std::nan(""), 0.02)), InvalidInput);
  REQUIRE_THROWS_AS(makeEllipsoid(Vector3(0.01, 0.02, -1)), InvalidInput);
  REQUIRE_THROWS_WITH(discretizeSurface(*makeSphere(0.01), 2, 2), Catch::Contains("resolution"));
}

TEST_CASE("Each shape's half extents bound its surface and are reached, and cap the centre-of-mass box", "[object]") {
  for (const auto& shape : surfaceShapes()) {
    CAPTURE(shape->kind());
    // Dense samples of the surface map: no coordinate beyond the half extents, and each reached
    // to within the sampling step.
    Vector3 largest = Vector3::Zero();
    const int n = 200;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i < 2 * n; ++i) largest = largest.cwiseMax(shape->surfacePoint(i / (2.0 * n), j / double(n)).cwiseAbs());
    const Vector3 half = shape->halfExtents();
    for (int k = 0; k < 3; ++k) {
      CHECK(largest[k] <= half[k] + 1e-12);
      CHECK(largest[k] >= half[k] - 1e-3 * half.maxCoeff());
    }
    // δc = 3 cm each way, capped per axis at the object's own half size.
    const Vector3 box = centerOfMassHalfWidths(*shape, 0.03);
    for (int k = 0; k < 3; ++k) CHECK(box[k] == std::min(0.03, half[k]));
  }
  // The seed cylinder: the centre of mass stays within 2.25 cm of the axis, 3 cm along it.
  const Vector3 seed = centerOfMassHalfWidths(*makeCylinder(0.0225, 0.13), 0.03);
  CHECK(seed.isApprox(Vector3(0.0225, 0.0225, 0.03)));
  CHECK(centerOfMassHalfWidths(*makeSphere(0.05), 0.0).isZero());
  REQUIRE_THROWS_WITH(centerOfMassHalfWidths(*makeSphere(0.05), -0.01), Catch::Contains("center_of_mass_uncertainty"));
}
