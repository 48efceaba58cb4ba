// D′ of seed §5.3 and the task check of §7.1.2 from hull facets; deviation radii and points.
#include <catch2/catch.hpp>

#include <random>

#include "planner/deviated_quality.hpp"
#include "planner/q_set.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {

struct Case {
  std::unique_ptr<ObjectShape> shape = makeEllipsoid(Vector3(0.03, 0.035, 0.05));
  std::vector<Contact> contacts;
  WrenchSpaceOptions options;
  PrimitiveWrenches wrenches;
};

Case forceClosedCase(std::mt19937& rng) {
  Case c;
  c.options.friction = 0.5;
  c.options.cone_edges = 8;
  c.options.torque_scale = 0.05;
  while (true) {
    c.contacts.clear();
    for (int i = 0; i < 5; ++i) {
      const Vector3 p = c.shape->project(0.1 * graspd::testing::randomUnitVector(rng));
      c.contacts.push_back({p, -c.shape->outwardNormal(p)});
    }
    c.wrenches = buildPrimitiveWrenches(c.contacts, c.options);
    if (ferrariCannyEpsilon(c.wrenches.wrenches) > 0.02) return c;
  }
}

std::vector<std::vector<Contact>> deviate(const Case& c, double radius, int count) {
  std::vector<std::vector<Contact>> out;
  for (const Contact& k : c.contacts)
    out.push_back(deviatedContacts(*c.shape, k.position, radius, count));
  return out;
}

// One deviated point per contact, picked at random: a grasp the fingers may land in; its
// primitive wrenches in the nominal grasp's wrench space (same torque scale).
Matrix6X landedWrenches(const Case& c, const std::vector<std::vector<Contact>>& deviated,
                        std::mt19937& rng) {
  std::vector<Contact> landed;
  for (const auto& points : deviated) landed.push_back(points[rng() % points.size()]);
  WrenchSpaceOptions same = c.options;
  same.torque_scale = c.wrenches.torque_scale;
  return buildPrimitiveWrenches(landed, same).wrenches;
}

}  // namespace

TEST_CASE("deviation radius of a finger and deviated points by hand") {
  Eigen::Matrix3Xd j = Eigen::Matrix3d::Zero();
  j.diagonal() << 0.1, 0.05, 0.02;
  const double err = 1.5 * M_PI / 180.0;
  REQUIRE(contactDeviationRadius(j, err) == Approx(err * std::sqrt(0.01 + 0.0025 + 0.0004)));
  const auto sphere = makeSphere(0.0225);
  const Vector3 p(0, 0, 0.0225);
  const auto pts = deviatedContacts(*sphere, p, 0.004, 4);
  REQUIRE(pts.size() == 4);
  for (const Contact& c : pts) {
    REQUIRE(std::abs(sphere->signedDistance(c.position)) < 1e-12);
    // A 4 mm tangent offset projected on a 22.5 mm sphere: chord 2R sin(atan(4/22.5)/2).
    REQUIRE((c.position - p).norm() ==
            Approx(2 * 0.0225 * std::sin(std::atan(0.004 / 0.0225) / 2)).epsilon(1e-9));
    REQUIRE((c.normal + c.position.normalized()).norm() < 1e-12);
  }
}

TEST_CASE("without deviation D' is epsilon, and both hulls give the same D'") {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const Case c = forceClosedCase(rng);
    const double eps = ferrariCannyEpsilon(c.wrenches.wrenches);
    SimplicialHull fast;
    REQUIRE(fast.compute(c.wrenches.wrenches));
    const auto fast_facets = facetPlanes(fast);
    const auto exact_facets = facetPlanes(computeWrenchHull(c.wrenches.wrenches));
    std::vector<std::vector<Contact>> same;
    for (const Contact& k : c.contacts) same.push_back({k, k, k, k});
    const double d0 = deviatedQuality(c.wrenches, exact_facets, same, c.options);
    // Every wrench stays on its facets: D′ is the nearest facet's distance, ε itself.
    REQUIRE(d0 == Approx(eps).margin(1e-8));
    REQUIRE(deviatedQuality(c.wrenches, fast_facets, same, c.options) == Approx(d0).margin(1e-7));
    // Deviated by 4 mm: the joggled hull's extra supporting planes change nothing (they are
    // implied by the exact facets while D′ > 0).
    const auto dev = deviate(c, 0.004, 4);
    const double d4 = deviatedQuality(c.wrenches, exact_facets, dev, c.options);
    const double d4_fast = deviatedQuality(c.wrenches, fast_facets, dev, c.options);
    if (d4 > 1e-6) REQUIRE(d4_fast == Approx(d4).margin(1e-7));
    // D′ is a minimum over the deviated points: adding the nominal point cannot raise it.
    auto with_nominal = dev;
    for (std::size_t i = 0; i < c.contacts.size(); ++i) with_nominal[i].push_back(c.contacts[i]);
    const double d_all = deviatedQuality(c.wrenches, exact_facets, with_nominal, c.options);
    REQUIRE(d_all <= std::min(d0, d4) + 1e-12);
  }
}

TEST_CASE("D' bounds the quality of every grasp made of deviated points") {
  // The point of §5.3: whichever deviated point each finger lands on, the grasp keeps ε ≥ D′.
  std::mt19937 rng(77);
  int checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Case c = forceClosedCase(rng);
    const auto facets = facetPlanes(computeWrenchHull(c.wrenches.wrenches));
    const auto dev = deviate(c, 0.003, 4);
    const double d = deviatedQuality(c.wrenches, facets, dev, c.options);
    const double d_seed =
        deviatedQuality(c.wrenches, facets, dev, c.options, ZoneRule::AtLeastOneWrench);
    REQUIRE(d <= d_seed + 1e-12);  // every wrench in its zone is the stricter rule
    if (d <= 1e-6) continue;
    for (int combo = 0; combo < 25; ++combo) {
      const double eps = ferrariCannyEpsilon(landedWrenches(c, dev, rng));
      REQUIRE(eps >= d - 1e-9);
      ++checked;
    }
  }
  REQUIRE(checked >= 100);
}

TEST_CASE(
    "the at-least-one-wrench reading of seed 5.3 does not bound the deviated grasps' quality") {
  // The case found by the test above under the printed rule: a landed grasp with ε below D′.
  std::mt19937 rng(77);
  bool counterexample = false;
  for (int trial = 0; trial < 12 && !counterexample; ++trial) {
    const Case c = forceClosedCase(rng);
    const auto facets = facetPlanes(computeWrenchHull(c.wrenches.wrenches));
    const auto dev = deviate(c, 0.003, 4);
    const double d_seed =
        deviatedQuality(c.wrenches, facets, dev, c.options, ZoneRule::AtLeastOneWrench);
    for (int combo = 0; combo < 25 && d_seed > 1e-6; ++combo) {
      counterexample =
          counterexample || ferrariCannyEpsilon(landedWrenches(c, dev, rng)) < d_seed - 1e-9;
    }
  }
  REQUIRE(counterexample);
}

TEST_CASE("the task check passes for a small task set and fails for one beyond the grasp") {
  std::mt19937 rng(21);
  const Case c = forceClosedCase(rng);
  const auto facets = facetPlanes(computeWrenchHull(c.wrenches.wrenches));
  const auto dev = deviate(c, 0.0005, 4);
  const double d = deviatedQuality(c.wrenches, facets, dev, c.options);
  REQUIRE(d > 0.0);
  const Matrix6X tiny = QSet::regularSimplex(1e-3 * d).vertices();
  const TaskRobustness small = taskRobustness(c.wrenches, facets, dev, c.options, tiny);
  REQUIRE(small.holds);
  REQUIRE(small.worst_margin > 0.0);
  const Matrix6X huge = QSet::regularSimplex(10.0).vertices();
  const TaskRobustness big = taskRobustness(c.wrenches, facets, dev, c.options, huge);
  REQUIRE_FALSE(big.holds);
  REQUIRE(big.worst_contact >= 0);
  // Margins are linear in the task set: the huge one is 1e5 times deeper below the small one's
  // required distances.
  REQUIRE(big.worst_margin < small.worst_margin);
  // Holding the task means every landed grasp contains the task set: check on random landings.
  const Matrix6X task = QSet::regularSimplex(0.5 * d).vertices();
  const TaskRobustness r = taskRobustness(c.wrenches, facets, dev, c.options, task);
  REQUIRE(r.holds);
  for (int combo = 0; combo < 20; ++combo) {
    const WrenchHull hull = computeWrenchHull(landedWrenches(c, dev, rng));
    for (int f = 0; f < hull.facetCount(); ++f) {
      REQUIRE((hull.normals.col(f).transpose() * task).maxCoeff() + hull.offsets[f] <= 1e-9);
    }
  }
}
