// Quality measures of seed §3.3 and §5.3 against hand-worked values and independent LPs.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "planner/quality_measures.hpp"
#include "planner_online/grasp_matrix.hpp"
#include "support/lp_oracles.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

TEST_CASE("force transmission ratio and compatibility index by hand") {
  // J Jᵀ = diag(4, 1, 0.25): along x a unit torque norm yields 1/2 N, along z 2 N.
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, 3);
  j.diagonal() << 2.0, 1.0, 0.5;
  REQUIRE(forceTransmissionRatio(j, Vector3::UnitX()) == Approx(0.5));
  REQUIRE(forceTransmissionRatio(j, Vector3::UnitZ()) == Approx(2.0));
  const Vector3 diagonal = Vector3(1, 1, 0).normalized();  // uᵀJJᵀu = (4 + 1)/2
  REQUIRE(forceTransmissionRatio(j, diagonal) == Approx(1.0 / std::sqrt(2.5)));
  Matrix3X directions(3, 3);
  directions << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  const CompatibilityIndex c =
      compatibilityIndex({j, 2.0 * j}, {directions, directions}, {1.0, 0.5});
  // c_1 = 1/4 + 1 + 4 = 5.25; c_2 = (1/16 + 1/4 + 1) = 1.3125, weighted by 0.5.
  REQUIRE(c.per_finger[0] == Approx(5.25));
  REQUIRE(c.per_finger[1] == Approx(1.3125));
  REQUIRE(c.total == Approx(5.25 + 0.5 * 1.3125));
}

TEST_CASE("centroid to centre of mass distance") {
  const std::vector<Contact> contacts = {{Vector3(0.03, 0, 0), Vector3(-1, 0, 0)},
                                         {Vector3(-0.03, 0, 0), Vector3(1, 0, 0)},
                                         {Vector3(0, 0.03, 0.03), Vector3(0, -1, 0)}};
  REQUIRE(centroidToCenterOfMass(contacts, Vector3::Zero()) == Approx(std::sqrt(2.0) * 0.01));
}

TEST_CASE("sigma_min of G for three contacts on a circle") {
  // Contacts at 120° on a circle of radius R, torque rows scaled by R: G Gᵀ is block diagonal
  // and its smallest eigenvalue is known in closed form: the torque about z only comes from the
  // tangential components: Σ (R/R)² = 3 → σ = √3; in-plane forces give 3/2 each → σ = √1.5.
  const double third = 2 * std::numbers::pi / 3;
  std::vector<Contact> contacts;
  for (int k = 0; k < 3; ++k) {
    const Vector3 u(std::cos(k * third), std::sin(k * third), 0);
    contacts.push_back({0.04 * u, -u});
  }
  const Eigen::MatrixXd g =
      scaleTorqueRows(graspMatrix(contacts, Vector3::Zero(), ContactModel::HardFinger), 0.04);
  REQUIRE(smallestSingularValue(g) == Approx(std::sqrt(1.5)).epsilon(1e-12));
}

TEST_CASE("manipulability ellipsoid: an identity hand on an identity grasp is the unit ball") {
  // A single 6-DoF contact (complete G̃ of a contact at the centre with n̂ = x) and J = R̄ᵀ:
  // H = (Gᵀ)⁺ J = I, all singular values 1, volume of the unit 6-ball π³/6.
  const Contact contact{Vector3::Zero(), Vector3::UnitX()};
  const Eigen::MatrixXd g = completeGraspMatrix({contact}, Vector3::Zero());
  const Eigen::MatrixXd j = g.transpose();
  const ManipulabilityEllipsoid e = manipulabilityEllipsoid(g, j);
  REQUIRE(e.rank == 6);
  REQUIRE(e.measure == Approx(1.0));
  REQUIRE(e.volume == Approx(std::pow(std::numbers::pi, 3) / 6.0));
  const ManipulabilityEllipsoid doubled = manipulabilityEllipsoid(g, 2.0 * j);
  REQUIRE(doubled.measure == Approx(64.0));
}

TEST_CASE("minimum normal force sum: hand case and the half-space LP as oracle") {
  // Two fingers squeezing along x hold a weight w along z by friction: Σ f_n = w / μ exactly
  // when a cone edge points along z (n_g = 4 puts edges at 0°, 90°, 180°, 270°).
  const std::vector<Contact> pinch = {{Vector3(0.02, 0, 0), Vector3(-1, 0, 0)},
                                      {Vector3(-0.02, 0, 0), Vector3(1, 0, 0)},
                                      {Vector3(0, 0.02, 0), Vector3(0, -1, 0)}};
  WrenchSpaceOptions options;
  options.friction = 0.4;
  options.cone_edges = 4;
  Vector6 weight;
  weight << 0, 0, -0.981, 0, 0, 0;
  const auto sum = minimumNormalForceSum(buildPrimitiveWrenches(pinch, options), weight);
  REQUIRE(sum.has_value());
  REQUIRE(*sum == Approx(0.981 / 0.4).epsilon(1e-9));

  std::mt19937 rng(17);
  int feasible = 0;
  for (int trial = 0; trial < 100; ++trial) {
    WrenchSpaceOptions random;
    random.friction = 0.3 + 0.1 * (trial % 5);
    random.cone_edges = 5 + trial % 4;
    random.normalization =
        trial % 2 ? EdgeNormalization::UnitLength : EdgeNormalization::UnitNormal;
    const auto contacts =
        graspd::testing::randomEllipsoidContacts(rng, 4, Vector3(0.03, 0.03, 0.06));
    Vector6 external = Vector6::Random();
    external.tail<3>() *= 0.02;
    const auto v_rep = minimumNormalForceSum(buildPrimitiveWrenches(contacts, random), external);
    const double h_rep = graspd::testing::glpkMinNormalForceHalfSpace(
        contacts, random.friction, random.cone_edges, Vector3::Zero(), external);
    REQUIRE(v_rep.has_value() == (h_rep >= 0));
    if (v_rep) {
      REQUIRE(*v_rep == Approx(h_rep).epsilon(1e-7));
      ++feasible;
    }
  }
  REQUIRE(feasible > 20);
}
