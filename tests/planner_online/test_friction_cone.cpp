// Contact frames and the linearised friction cone.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "planner_online/friction_cone.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::online;
using graspd::testing::randomUnitVector;

TEST_CASE("contact frame is a right-handed orthonormal frame whose first axis is the normal") {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3 n = randomUnitVector(rng);
    const ContactFrame f = ContactFrame::fromNormal(n);
    const Matrix3 r = f.rotation();
    REQUIRE((r.transpose() * r - Matrix3::Identity()).norm() < 1e-12);
    REQUIRE(r.determinant() == Approx(1.0).margin(1e-12));
    REQUIRE((r.col(0) - n).norm() < 1e-15);
  }
  // Along ±x the tangent switches to the y axis projection.
  const ContactFrame fx = ContactFrame::fromNormal(Vector3::UnitX());
  REQUIRE((fx.tangent - Vector3::UnitY()).norm() < 1e-15);
}

TEST_CASE("cone edges lie on the circular cone and carry the documented normal force") {
  const Vector3 n = Vector3(1, 2, -0.5).normalized();
  const ContactFrame frame = ContactFrame::fromNormal(n);
  for (const int edges : {3, 4, 8, 13}) {
    for (const double mu : {0.1, 0.3, 1.2}) {
      const FrictionCone unit_normal(frame, mu, edges, EdgeNormalization::UnitNormal);
      const FrictionCone unit_length(frame, mu, edges, EdgeNormalization::UnitLength);
      REQUIRE(unit_normal.edgeCount() == edges);
      for (int j = 0; j < edges; ++j) {
        const Vector3 s = unit_normal.edges().col(j);
        const double fn = s.dot(n);
        const double ft = (s - fn * n).norm();
        REQUIRE(fn == Approx(1.0).epsilon(1e-14));
        REQUIRE(ft == Approx(mu).epsilon(1e-12));  // on the boundary ‖f_t‖ = μ f_n
        REQUIRE(unit_length.edges().col(j).norm() == Approx(1.0).epsilon(1e-14));
        REQUIRE(unit_length.edges().col(j).dot(n) ==
                Approx(1.0 / std::sqrt(1 + mu * mu)).epsilon(1e-14));
      }
      REQUIRE(unit_length.edgeNormalForce() == Approx(1.0 / std::sqrt(1 + mu * mu)));
      // Edge j sits at angle 2πj/n_g from the tangent.
      const Vector3 s1 = unit_normal.edges().col(1) - n;
      REQUIRE(std::atan2(s1.dot(frame.bitangent), s1.dot(frame.tangent)) ==
              Approx(2 * std::numbers::pi / edges).epsilon(1e-12));
    }
  }
}

TEST_CASE("face inequalities describe exactly the edge pyramid") {
  const double mu = 0.4;
  const int edges = 8;
  const Eigen::MatrixX3d faces = FrictionCone::faceInequalities(mu, edges);
  // In contact-frame components the edges are (1, μ cos θ_j, μ sin θ_j).
  for (int j = 0; j < edges; ++j) {
    const double theta = 2 * std::numbers::pi * j / edges;
    const Eigen::Vector3d s(1.0, mu * std::cos(theta), mu * std::sin(theta));
    const Eigen::VectorXd values = faces * s;
    for (int f = 0; f < edges; ++f) {
      const bool on_face = f == j || f == (j + edges - 1) % edges;  // face f spans edges f, f+1
      if (on_face) {
        REQUIRE(std::abs(values[f]) < 1e-14);
      } else {
        REQUIRE(values[f] > 1e-3);
      }
    }
  }
  // The axis is strictly inside; a force just outside the circle's inscribed polygon is not.
  REQUIRE((faces * Eigen::Vector3d(1, 0, 0)).minCoeff() > 0.0);
  const double apothem = mu * std::cos(std::numbers::pi / edges);
  const double phi = std::numbers::pi / edges;  // normal direction of face 0
  REQUIRE(
      (faces * Eigen::Vector3d(1, 1.001 * apothem * std::cos(phi), 1.001 * apothem * std::sin(phi)))
          .minCoeff() < 0.0);
  REQUIRE(
      (faces * Eigen::Vector3d(1, 0.999 * apothem * std::cos(phi), 0.999 * apothem * std::sin(phi)))
          .minCoeff() > 0.0);
}
