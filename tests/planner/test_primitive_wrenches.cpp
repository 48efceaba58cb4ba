// Primitive wrenches: signs, torque scale, soft-finger torsion and the chain rule to positions.
#include <catch2/catch.hpp>

#include <random>

#include "planner/primitive_wrenches.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {
std::vector<Contact> threeContacts() {
  return {{Vector3(0.05, 0, 0), Vector3(-1, 0, 0)},
          {Vector3(-0.05, 0.01, 0), Vector3(1, 0, 0)},
          {Vector3(0, 0.05, 0.02), Vector3(0, -1, 0)}};
}
}  // namespace

TEST_CASE("torque of a primitive wrench is (p - c) x f divided by the torque scale") {
  WrenchSpaceOptions options;
  options.friction = 0.3;
  options.cone_edges = 4;
  options.center = Vector3(0.01, -0.02, 0.005);
  options.torque_scale = 0.04;
  const auto contacts = threeContacts();
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
  REQUIRE(w.size() == 12);
  for (int j = 0; j < w.size(); ++j) {
    const Vector3 p = contacts[w.contact_of[j]].position;
    const Vector3 f = w.forces.col(j);
    REQUIRE((w.wrenches.col(j).head<3>() - f).norm() < 1e-15);
    REQUIRE((w.wrenches.col(j).tail<3>() - (p - options.center).cross(f) / 0.04).norm() < 1e-13);
  }
  // Hand-worked: contact 0 at (0.05, 0, 0) with n̂ = −x has t̂ = y, ô = n̂ × t̂ = −z, so edge 1
  // (θ = 90°) is s = (−1, 0, −0.3); its arm about c is (0.04, 0.02, −0.005) and
  // arm × s = (−0.006, 0.017, 0.02) N·m per unit force, divided by ρ = 0.04 m.
  Vector6 expected;
  expected << -1, 0, -0.3, -0.15, 0.425, 0.5;
  REQUIRE((w.wrenches.col(1) - expected).norm() < 1e-13);
}

TEST_CASE("default torque scale is the largest contact distance from the centre") {
  WrenchSpaceOptions options;
  options.friction = 0.5;
  const PrimitiveWrenches w = buildPrimitiveWrenches(threeContacts(), options);
  REQUIRE(w.torque_scale == Approx(std::sqrt(0.05 * 0.05 + 0.02 * 0.02)));
}

TEST_CASE("frictionless contacts give one wrench along the normal each") {
  std::mt19937 rng(3);
  const auto contacts = graspd::testing::randomEllipsoidContacts(rng, 7, Vector3(0.03, 0.04, 0.05));
  WrenchSpaceOptions options;
  options.model = ContactModel::Frictionless;
  options.friction = 0.0;  // ignored
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
  REQUIRE(w.size() == 7);
  for (int i = 0; i < 7; ++i) {
    REQUIRE((w.forces.col(i) - contacts[i].normal).norm() < 1e-15);
    REQUIRE(w.normal_force[i] == 1.0);
  }
}

TEST_CASE("soft-finger wrenches pair every edge with plus and minus torsion about the normal") {
  WrenchSpaceOptions options;
  options.model = ContactModel::SoftFinger;
  options.friction = 0.5;
  options.cone_edges = 6;
  options.torsion = 0.004;
  options.torque_scale = 0.05;
  options.normalization = EdgeNormalization::UnitLength;
  const auto contacts = threeContacts();
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
  REQUIRE(w.size() == 3 * 12);
  const double fn = 1.0 / std::sqrt(1.25);
  for (int j = 0; j < w.size(); j += 2) {
    const Vector3 n = contacts[w.contact_of[j]].normal;
    const Vector3 difference = (w.wrenches.col(j) - w.wrenches.col(j + 1)).tail<3>() * 0.05;
    REQUIRE((difference - 2 * 0.004 * fn * n).norm() < 1e-15);
    REQUIRE(w.normal_force[j] == Approx(fn));
  }
}

TEST_CASE("position gradient chain rule matches finite differences of a linear functional") {
  // d = Σ_j g_j · w_j(p) for fixed g: its exact gradient is what positionGradient returns.
  std::mt19937 rng(11);
  auto contacts = graspd::testing::randomEllipsoidContacts(rng, 4, Vector3(0.03, 0.03, 0.06));
  WrenchSpaceOptions options;
  options.friction = 0.4;
  options.cone_edges = 5;
  options.torque_scale = 0.05;
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, options);
  Matrix6X g = Matrix6X::Random(6, w.size());
  const Matrix3X grad = positionGradient(w, g);
  const double h = 1e-6;
  for (int i = 0; i < 4; ++i) {
    for (int d = 0; d < 3; ++d) {
      auto plus = contacts, minus = contacts;
      plus[i].position[d] += h;
      minus[i].position[d] -= h;
      const double fd =
          ((g.array() * buildPrimitiveWrenches(plus, options).wrenches.array()).sum() -
           (g.array() * buildPrimitiveWrenches(minus, options).wrenches.array()).sum()) /
          (2 * h);
      REQUIRE(grad(d, i) == Approx(fd).epsilon(1e-7).margin(1e-9));
    }
  }
}
