// Force closure: hand-reasoned grasps and agreement of the three independent tests.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "planner/force_closure.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {

ForceClosureVerdicts verdicts(const std::vector<Contact>& contacts,
                              const WrenchSpaceOptions& options) {
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
  QDistanceSolver solver;
  ForceClosureVerdicts v;
  v.rank_lp = forceClosureByRankAndLp(contacts, options).forceClosed();
  v.hull = forceClosureByHull(computeWrenchHull(w.wrenches));
  v.q_distance = forceClosureByQDistance(solver.distance(w.wrenches, Vector6::Zero()));
  return v;
}

Contact onSphere(double radius, double azimuth, double elevation) {
  const Vector3 u(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                  std::sin(elevation));
  return {radius * u, -u};
}

void requireAll(const ForceClosureVerdicts& v, bool expected) {
  REQUIRE(v.rank_lp == expected);
  REQUIRE(v.hull == expected);
  REQUIRE(v.q_distance == expected);
}

}  // namespace

TEST_CASE("three fingers at 120 degrees on a sphere's equator are force closed for any friction") {
  // Normal forces cancel in the plane, tangential forces give torque about z and force along z,
  // z-forces at three non-collinear points give both in-plane torques.
  const double third = 2 * std::numbers::pi / 3;
  const std::vector<Contact> contacts = {onSphere(0.03, 0, 0), onSphere(0.03, third, 0),
                                         onSphere(0.03, 2 * third, 0)};
  for (const double mu : {0.05, 0.3, 1.0}) {
    WrenchSpaceOptions options;
    options.friction = mu;
    requireAll(verdicts(contacts, options), true);
  }
  // The interior margin grows with friction.
  WrenchSpaceOptions low, high;
  low.friction = 0.1;
  high.friction = 0.5;
  REQUIRE(forceClosureByRankAndLp(contacts, high).margin >
          forceClosureByRankAndLp(contacts, low).margin);
}

TEST_CASE("three fingers within a 60 degree arc cannot balance each other") {
  // All forces point within 60° + 2·atan(0.1) < 180° of each other in the plane: no positive
  // combination sums to zero.
  const std::vector<Contact> contacts = {onSphere(0.03, -0.5, 0), onSphere(0.03, 0, 0),
                                         onSphere(0.03, 0.5, 0)};
  WrenchSpaceOptions options;
  options.friction = 0.1;
  requireAll(verdicts(contacts, options), false);
}

TEST_CASE("antipodal pairs: two hard-finger pairs close, collinear fingers do not") {
  WrenchSpaceOptions options;
  options.friction = 0.5;
  const std::vector<Contact> two_pairs = {onSphere(0.03, 0, 0), onSphere(0.03, std::numbers::pi, 0),
                                          onSphere(0.03, std::numbers::pi / 2, 0),
                                          onSphere(0.03, -std::numbers::pi / 2, 0)};
  requireAll(verdicts(two_pairs, options), true);
  // Three contacts on one line (a pair plus a finger on a box edge along the same line)
  // exert no moment about that line: rank G = 5.
  const std::vector<Contact> collinear = {{Vector3(0.03, 0, 0), Vector3(-1, 0, 0)},
                                          {Vector3(-0.03, 0, 0), Vector3(1, 0, 0)},
                                          {Vector3(0.01, 0, 0), Vector3(0, 0, 1)}};
  requireAll(verdicts(collinear, options), false);
  REQUIRE(forceClosureByRankAndLp(collinear, options).rank_g == 5);
}

TEST_CASE("a soft-finger antipodal pair is force closed, its hard-finger twin is not") {
  WrenchSpaceOptions soft;
  soft.model = ContactModel::SoftFinger;
  soft.friction = 0.5;
  soft.torsion = 0.005;
  const std::vector<Contact> pair = {onSphere(0.03, 0, 0), onSphere(0.03, std::numbers::pi, 0)};
  requireAll(verdicts(pair, soft), true);
  // Adding a hard third finger exactly on the pair's axis does not help the hard-finger grasp.
  WrenchSpaceOptions hard;
  hard.friction = 0.5;
  const std::vector<Contact> pair_on_axis = {
      pair[0], pair[1], {Vector3(0, 0, 0), Vector3(0, 1, 0)}};
  requireAll(verdicts(pair_on_axis, hard), false);
}

TEST_CASE("frictionless contacts on a sphere can never be force closed") {
  // Every normal passes through the centre: no contact exerts a moment about it.
  std::mt19937 rng(4);
  WrenchSpaceOptions options;
  options.model = ContactModel::Frictionless;
  options.torque_scale = 0.03;
  requireAll(verdicts(graspd::testing::randomEllipsoidContacts(rng, 12, Vector3(0.03, 0.03, 0.03)),
                      options),
             false);
}

TEST_CASE("frictionless contacts on a box in a pinwheel pattern form-close it") {
  // Two contacts per face, offset so that each axis sees moments of both signs.
  std::vector<Contact> contacts;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (const double side : {1.0, -1.0}) {
      for (const double offset : {0.5, -0.5}) {
        Vector3 p = Vector3::Zero();
        p[axis] = side;
        p[a] = offset * side;
        p[b] = -0.5 * offset;
        Vector3 n = Vector3::Zero();
        n[axis] = -side;
        contacts.push_back({0.02 * p, n});
      }
    }
  }
  WrenchSpaceOptions options;
  options.model = ContactModel::Frictionless;
  requireAll(verdicts(contacts, options), true);
}

TEST_CASE("the three force-closure tests agree on random grasps of every contact model") {
  std::mt19937 rng(2025);
  int closed = 0, open = 0;
  QDistanceSolver solver;
  for (int trial = 0; trial < 600; ++trial) {
    WrenchSpaceOptions options;
    std::uniform_real_distribution<double> mu(0.05, 1.0);
    options.friction = mu(rng);
    options.cone_edges = 3 + static_cast<int>(rng() % 8);
    int count = 3 + static_cast<int>(rng() % 3);
    switch (trial % 3) {
      case 0:
        options.model = ContactModel::HardFinger;
        break;
      case 1:
        options.model = ContactModel::SoftFinger;
        options.torsion = 0.002;
        count = 2 + static_cast<int>(rng() % 3);
        break;
      case 2:
        options.model = ContactModel::Frictionless;
        count = 7 + static_cast<int>(rng() % 6);
        break;
    }
    const auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, count, Vector3(0.02, 0.035, 0.05));
    const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
    const WrenchHull hull = computeWrenchHull(w.wrenches);
    const QDistanceResult d = solver.distance(w.wrenches, Vector6::Zero());
    // Skip grasps within numerical reach of the boundary, where "closed" is a matter of tolerance.
    if (std::abs(d.value) < 1e-7) continue;
    const bool by_rank_lp = forceClosureByRankAndLp(contacts, options).forceClosed();
    const bool by_hull = forceClosureByHull(hull);
    const bool by_q = forceClosureByQDistance(d);
    INFO("trial " << trial << " model " << toString(options.model) << " d_Q " << d.value);
    REQUIRE(by_rank_lp == by_q);
    REQUIRE(by_hull == by_q);
    (by_q ? closed : open)++;
  }
  REQUIRE(closed > 100);
  REQUIRE(open > 100);
}
