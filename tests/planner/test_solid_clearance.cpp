// The deepest point of a segment or a plate in an object (solid_clearance.hpp) against brute
// force: a fine sampling never finds a deeper point, the minimiser is within the sampling's
// resolution of the sampled minimum, and the envelope derivative matches central differences.
#include <catch2/catch.hpp>

#include <random>

#include "planner/solid_clearance.hpp"

using namespace graspd::planner;

namespace {

std::vector<std::unique_ptr<ObjectShape>> clearanceShapes() {
  std::vector<std::unique_ptr<ObjectShape>> out;
  out.push_back(makeSphere(0.04));
  out.push_back(makeCylinder(0.0225, 0.13));
  out.push_back(makeBox(Vector3(0.03, 0.02, 0.05)));
  out.push_back(makeEllipsoid(Vector3(0.03, 0.04, 0.06)));
  return out;
}

Vector3 randomPoint(std::mt19937& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

double sampledSegment(const ObjectShape& s, const Vector3& a, const Vector3& b, int n) {
  double least = HUGE_VAL;
  for (int k = 0; k <= n; ++k) least = std::min(least, s.signedDistance(a + (b - a) * k / n));
  return least;
}

double sampledTriangles(const ObjectShape& s, const std::vector<Vector3>& c, int n) {
  double least = HUGE_VAL;
  for (std::size_t t = 1; t + 1 < c.size(); ++t)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        least = std::min(
            least, s.signedDistance(c[0] + (c[t] - c[0]) * i / n + (c[t + 1] - c[0]) * j / n));
  return least;
}

}  // namespace

TEST_CASE("deepest point of a segment: never above a fine sampling, within its resolution") {
  std::mt19937 rng(17);
  for (const auto& shape : clearanceShapes()) {
    for (int trial = 0; trial < 60; ++trial) {
      const Vector3 a = randomPoint(rng, 0.09), b = randomPoint(rng, 0.09);
      const DeepestPoint d = deepestPointOnSegment(*shape, a, b);
      const double sampled = sampledSegment(*shape, a, b, 4000);
      INFO(shape->kind() << " trial " << trial << ": " << d.signed_distance << " vs " << sampled);
      // The minimiser's point lies on the segment and carries its own value.
      CHECK((d.point - (a + d.along * (b - a))).norm() < 1e-15);
      CHECK(d.signed_distance == Approx(shape->signedDistance(d.point)).margin(1e-15));
      // sd is 1-Lipschitz: the sampled minimum is at most half a spacing above the true one.
      CHECK(d.signed_distance <= sampled + 1e-12);
      CHECK(d.signed_distance >= sampled - 0.5 * (b - a).norm() / 4000 - 1e-12);
    }
  }
}

TEST_CASE("deepest point of a plate: never above a fine sampling, within its resolution") {
  std::mt19937 rng(23);
  for (const auto& shape : clearanceShapes()) {
    for (int trial = 0; trial < 30; ++trial) {
      // A random rectangle 3–8 cm wide: centre, two orthogonal in-plane axes.
      const Vector3 centre = randomPoint(rng, 0.07);
      const Vector3 u = randomPoint(rng, 1.0).normalized();
      const Vector3 w = u.cross(randomPoint(rng, 1.0)).normalized();
      std::uniform_real_distribution<double> size(0.015, 0.04);
      const double hu = size(rng), hw = size(rng);
      const std::vector<Vector3> corners{centre - hu * u - hw * w, centre + hu * u - hw * w,
                                         centre + hu * u + hw * w, centre - hu * u + hw * w};
      const DeepestPoint d = deepestPointOnPolygon(*shape, corners);
      const double sampled = sampledTriangles(*shape, corners, 200);
      INFO(shape->kind() << " trial " << trial << ": " << d.signed_distance << " vs " << sampled);
      // On the plate: in its plane and within its rectangle.
      const Vector3 rel = d.point - centre;
      CHECK(std::abs(rel.dot(u.cross(w))) < 1e-12);
      CHECK(std::abs(rel.dot(u)) <= hu + 1e-12);
      CHECK(std::abs(rel.dot(w)) <= hw + 1e-12);
      // Projected gradient creeps along a near-degenerate valley (a plate almost parallel to a
      // box edge): there it stops within 10 µm of the minimum, as the header says.
      CHECK(d.signed_distance <= sampled + 1e-5);
      CHECK(d.signed_distance >= sampled - 2 * (hu + hw) / 200 - 1e-12);
    }
  }
}

TEST_CASE("the envelope derivative of a segment's depth matches central differences") {
  std::mt19937 rng(29);
  int compared = 0;
  for (const auto& shape : clearanceShapes()) {
    for (int trial = 0; trial < 40; ++trial) {
      const Vector3 a = randomPoint(rng, 0.1), b = randomPoint(rng, 0.1);
      const DeepestPoint d = deepestPointOnSegment(*shape, a, b);
      if (d.signed_distance < 0.002) continue;  // outside, where sd is smooth
      // Moving both ends by δ moves x* by δ: ∂/∂δ = ∇sd(x*); moving only b by δ moves it by t*δ.
      const Vector3 g = signedDistanceGradient(*shape, d.point);
      Vector3 num_shift, num_end;
      for (int k = 0; k < 3; ++k) {
        Vector3 e = Vector3::Zero();
        e[k] = 1e-6;
        num_shift[k] = (deepestPointOnSegment(*shape, a + e, b + e).signed_distance -
                        deepestPointOnSegment(*shape, a - e, b - e).signed_distance) /
                       2e-6;
        num_end[k] = (deepestPointOnSegment(*shape, a, b + e).signed_distance -
                      deepestPointOnSegment(*shape, a, b - e).signed_distance) /
                     2e-6;
      }
      INFO(shape->kind() << " trial " << trial);
      CHECK((num_shift - g).norm() < 1e-5);
      CHECK((num_end - d.along * g).norm() < 1e-5);
      ++compared;
    }
  }
  CHECK(compared > 60);
}
