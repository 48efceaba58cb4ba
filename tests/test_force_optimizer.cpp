// Robust force optimisation: hand-worked margins, exact-cone verification, the general LP as
// oracle, and infeasibility with the right reason.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "planner_core/contact.hpp"
#include "planner_core/external_wrench_set.hpp"
#include "planner_core/force_optimizer.hpp"
#include "planner_core/force_verification.hpp"
#include "planner_core/friction_cone.hpp"
#include "planner_core/glpk_lp.hpp"
#include "planner_core/invalid_input.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::planner;

namespace {

// Contacts on a sphere of radius 3 cm, each finger a random 3-joint chain Jacobian.
RobustForceProblem randomProblem(std::mt19937& rng, int contacts, int wrenches) {
  RobustForceProblem p;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Contact& c :
       graspd::testing::randomEllipsoidContacts(rng, contacts, Vector3(0.03, 0.03, 0.03))) {
    FingerContact f;
    f.position = c.position;
    f.normal = c.normal;
    f.jacobian = Eigen::Matrix3Xd(3, 3);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) f.jacobian(r, k) = 0.05 * u(rng);
    f.torque_limits = Eigen::Vector3d::Constant(0.5);
    p.contacts.push_back(f);
  }
  p.friction = 0.5 + 0.3 * std::abs(u(rng));
  p.cone_edges = 8;
  p.contact_uncertainty = 0.002;
  p.curvature_radius = 0.03;
  std::vector<Vector3> gravity;
  for (int t = 0; t < std::max(1, wrenches / 8); ++t)
    gravity.push_back(9.81 * graspd::testing::randomUnitVector(rng));
  p.wrenches = weightWrenches(0.1, gravity, centerOfMassSamples(0.01, 2));
  return p;
}

// The full robust LP with every (wrench, row) pair, in contact-force variables per wrench tied
// by f_l = f0_l + f_int with G f_int = 0, solved by GLPK: the oracle of the reduced dense LP.
double glpkRobustOptimum(const RobustForceProblem& p, double mu_reduced, bool& feasible) {
  const int nc = static_cast<int>(p.contacts.size());
  const int L = static_cast<int>(p.wrenches.cols());
  const Eigen::MatrixXd g = forceGraspMatrix(p);
  const Eigen::MatrixXd pinv = g.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd kappa = marginCoefficients(p);
  const Eigen::MatrixX3d faces = FrictionCone::faceInequalities(mu_reduced, p.cone_edges);
  const double inf = std::numeric_limits<double>::infinity();
  // Variables: the internal force f_int (3n_c, free). Rows: G f_int = 0, then per wrench and
  // contact the friction faces and torque rows written on f_l = f0_l + f_int.
  int rows = 6;
  for (const auto& c : p.contacts)
    rows += L * (p.cone_edges + 2 * static_cast<int>(c.jacobian.cols()));
  GeneralLp lp = GeneralLp::zeros(rows, 3 * nc);
  lp.col_lower.setConstant(-inf);
  lp.a.topRows(6) = g;
  Eigen::RowVectorXd normals(3 * nc);
  for (int i = 0; i < nc; ++i) normals.segment<3>(3 * i) = p.contacts[i].normal.transpose();
  lp.cost = normals.transpose();
  const double sqrt_mu = std::sqrt(1 + p.friction * p.friction);
  int r = 6;
  for (int l = 0; l < L; ++l) {
    const Eigen::VectorXd f0 = -pinv * p.wrenches.col(l);
    for (int i = 0; i < nc; ++i) {
      const auto& c = p.contacts[i];
      const Matrix3 rot = ContactFrame::fromNormal(c.normal).rotation();
      for (int j = 0; j < p.cone_edges; ++j, ++r) {
        Eigen::RowVectorXd row = -faces(j, 0) * kappa[i] * normals;
        row.segment<3>(3 * i) += (rot * faces.row(j).transpose()).transpose();
        lp.a.row(r) = row;
        lp.row_lower[r] = -row.dot(f0);
        lp.row_upper[r] = inf;
      }
      for (int k = 0; k < c.jacobian.cols(); ++k) {
        for (const double sign : {1.0, -1.0}) {
          Eigen::RowVectorXd row = c.jacobian.col(k).norm() * kappa[i] * normals;
          row.segment<3>(3 * i) +=
              (sign * c.jacobian.col(k) + sqrt_mu * p.contact_uncertainty * c.normal).transpose();
          lp.a.row(r) = row;
          lp.row_lower[r] = -inf;
          lp.row_upper[r] = c.torque_limits[k] - row.dot(f0);
          ++r;
        }
      }
    }
  }
  const GeneralLpSolution s = solveWithGlpk(lp);
  feasible = s.status == GeneralLpSolution::Status::Optimal;
  return s.objective;
}

}  // namespace

TEST_CASE("reduced friction and theta_max by hand") {
  // δp = 4 mm on r = 2.25 cm: θ = 2 asin(0.004 / 0.045) = 0.178013 rad; μ′ = tan(atan 0.3 − θ) =
  // 0.113933.
  const double theta = 2 * std::asin(0.004 / 0.045);
  REQUIRE(theta == Approx(0.178013).epsilon(1e-5));
  REQUIRE(reducedFriction(0.3, 0.004, 0.0225) ==
          Approx(std::tan(std::atan(0.3) - theta)).epsilon(1e-14));
  REQUIRE(reducedFriction(0.3, 0.004, 0.0225) == Approx(0.113933).epsilon(1e-5));
  REQUIRE(reducedFriction(0.3, 0.0, 0.0225) == 0.3);
  // The seed's online numbers, δp = 1 cm on r = 2.25 cm with μ = 0.3, leave no friction at all.
  REQUIRE(reducedFriction(0.3, 0.01, 0.0225) < 0.0);
}

TEST_CASE("margins of a symmetric pinch by hand") {
  // Two antipodal fingers on x at ±r plus one on y: G⁺'s torque block per contact is known only
  // numerically, so check the margins against their definition through the result's forces.
  RobustForceProblem p;
  const double r = 0.03;
  for (const Vector3& n : {Vector3(-1, 0, 0), Vector3(1, 0, 0), Vector3(0, -1, 0)}) {
    FingerContact f;
    f.position = -r * n;
    f.normal = n;
    f.jacobian = 0.05 * Eigen::Matrix3d::Identity();
    f.torque_limits = Eigen::Vector3d::Constant(1.0);
    p.contacts.push_back(f);
  }
  p.friction = 0.5;
  p.contact_uncertainty = 0.001;
  p.curvature_radius = r;
  p.wrenches = weightWrenches(0.1, {Vector3(0, 0, -9.81)}, {Vector3::Zero()});
  ForceOptimizer optimizer;
  const RobustForceResult result = optimizer.solve(p);
  REQUIRE(result.feasible());
  const WrenchForces& w = result.per_wrench[0];
  REQUIRE(result.sum_normal_force == Approx(w.sum_normal_force));
  for (int i = 0; i < 3; ++i) {
    // |δτ_ik| = √(1+μ²) δp f_n,i + ‖J_k‖ ‖δf_i‖ with ‖J_k‖ = 0.05.
    const double fn = p.contacts[i].normal.dot(w.forces.col(i));
    for (int k = 0; k < 3; ++k) {
      REQUIRE(w.torque_margins[i][k] ==
              Approx(std::sqrt(1.25) * 0.001 * fn + 0.05 * w.force_margins[i]));
    }
  }
  // The two antipodal fingers are mirror images: equal margins.
  REQUIRE(w.force_margins[0] == Approx(w.force_margins[1]));
  // Holding 0.981 N along z by friction μ′ with the normal raised by the margins: Σ f_n is at
  // least 0.981 / μ′.
  REQUIRE(w.sum_normal_force >= 0.981 / result.reduced_friction * (1 - 1e-9));
  REQUIRE(verifyForces(p, result).passed());
}

TEST_CASE("every feasible answer holds on the exact cone, balances every wrench and matches GLPK") {
  std::mt19937 rng(404);
  int feasible = 0, infeasible = 0;
  ForceOptimizer optimizer;  // reused: warm starts between problems of equal size
  for (int trial = 0; trial < 1000; ++trial) {
    const RobustForceProblem p = randomProblem(rng, 3 + trial % 3, 16);
    const RobustForceResult result = optimizer.solve(p);
    bool oracle_feasible = false;
    const double oracle = glpkRobustOptimum(p, result.reduced_friction, oracle_feasible);
    INFO("trial " << trial << " " << result.reason);
    REQUIRE(result.feasible() == oracle_feasible);
    if (!result.feasible()) {
      REQUIRE_FALSE(result.conflicting.empty());
      ++infeasible;
      continue;
    }
    ++feasible;
    const ForceVerification v = verifyForces(p, result);
    REQUIRE(v.worst_equilibrium_residual < 1e-9);
    REQUIRE(v.worst_cone_violation < 1e-9);
    REQUIRE(v.worst_torque_violation < 1e-9);
    // The oracle minimises Σ n_i·f_int,i over internal forces; so does the dense LP.
    double internal_normal_sum = 0.0;
    for (std::size_t i = 0; i < p.contacts.size(); ++i) {
      internal_normal_sum += p.contacts[i].normal.dot(result.internal_contact_forces.col(i));
    }
    REQUIRE(internal_normal_sum == Approx(oracle).epsilon(1e-7).margin(1e-9));
  }
  REQUIRE(feasible > 200);
  REQUIRE(infeasible > 50);
}

namespace {
RobustForceProblem pinch(double torque_limit, double friction) {
  RobustForceProblem p;
  for (const Vector3& n : {Vector3(-1, 0, 0), Vector3(1, 0, 0), Vector3(0, -1, 0)}) {
    FingerContact f;
    f.position = -0.03 * n;
    f.normal = n;
    f.jacobian = 0.05 * Eigen::Matrix3d::Identity();
    f.torque_limits = Eigen::Vector3d::Constant(torque_limit);
    p.contacts.push_back(f);
  }
  p.friction = friction;
  p.wrenches = weightWrenches(0.1, {Vector3(0, 0, -9.81), Vector3(9.81, 0, 0)},
                              centerOfMassSamples(0.01, 3));
  return p;
}
bool anyOfKind(const RobustForceResult& r, ForceConstraint::Kind kind) {
  for (const auto& c : r.conflicting)
    if (c.kind == kind) return true;
  return false;
}
}  // namespace

TEST_CASE("infeasible problems say which constraints conflict") {
  ForceOptimizer optimizer;
  // Weak joints: holding 1 N by friction needs ~2 N of squeeze, 0.1 N·m with 5 cm levers.
  const RobustForceResult weak = optimizer.solve(pinch(0.02, 0.5));
  REQUIRE(weak.status == RobustForceResult::Status::Infeasible);
  REQUIRE((anyOfKind(weak, ForceConstraint::Kind::TorqueUpper) ||
           anyOfKind(weak, ForceConstraint::Kind::TorqueLower)));
  REQUIRE_THAT(weak.reason, Catch::Contains("torque limit"));
  REQUIRE(anyOfKind(weak, ForceConstraint::Kind::Friction));  // the squeeze that needs the torque
  // Every named constraint names a real wrench of the set.
  for (const auto& c : weak.conflicting) REQUIRE(c.wrench < 54);
  REQUIRE(optimizer.solve(pinch(1.0, 0.5)).feasible());  // strong joints: fine

  // Pushing from one side only: friction alone cannot hold the object.
  RobustForceProblem one_side = pinch(10.0, 0.3);
  one_side.contacts[1].position = Vector3(0.03, 0.001, 0.01);
  one_side.contacts[1].normal = Vector3(-1, 0, 0);
  one_side.contacts[2].position = Vector3(0.03, -0.01, -0.005);
  one_side.contacts[2].normal = Vector3(-1, 0, 0);
  const RobustForceResult slip = optimizer.solve(one_side);
  REQUIRE(slip.status == RobustForceResult::Status::Infeasible);
  REQUIRE(anyOfKind(slip, ForceConstraint::Kind::Friction));
  REQUIRE_FALSE(anyOfKind(slip, ForceConstraint::Kind::TorqueUpper));
  REQUIRE_FALSE(anyOfKind(slip, ForceConstraint::Kind::TorqueLower));
}

TEST_CASE("uncertainty beyond the friction angle and unbalanceable wrenches are reported") {
  ForceOptimizer optimizer;
  RobustForceProblem p = pinch(1.0, 0.3);
  p.contact_uncertainty = 0.01;  // the seed's δp_max on the seed's r: μ′ < 0
  p.curvature_radius = 0.0225;
  const RobustForceResult tilted = optimizer.solve(p);
  REQUIRE(tilted.status == RobustForceResult::Status::FrictionTooLow);
  REQUIRE(tilted.reduced_friction < 0.0);
  REQUIRE_THAT(tilted.reason, Catch::Contains("μ′ ≤ 0"));

  RobustForceProblem pair = pinch(1.0, 0.5);
  pair.contacts.pop_back();  // two antipodal fingers cannot resist a torque about their axis
  pair.wrenches = Matrix6X::Zero(6, 1);
  pair.wrenches(3, 0) = 0.01;
  const RobustForceResult axis = optimizer.solve(pair);
  REQUIRE(axis.status == RobustForceResult::Status::CannotBalance);
  REQUIRE_THAT(axis.reason, Catch::Contains("wrench 0") && Catch::Contains("rank G = 5"));
}

TEST_CASE("bad force problems are rejected naming the field") {
  ForceOptimizer optimizer;
  RobustForceProblem p = pinch(1.0, 0.5);
  p.contacts[1].torque_limits = Eigen::Vector2d(1, 1);
  REQUIRE_THROWS_WITH(optimizer.solve(p), Catch::Contains("contacts[1].torque_limits"));
  p = pinch(1.0, 0.5);
  p.contacts[0].normal = Vector3(0, 0, 2);
  REQUIRE_THROWS_WITH(optimizer.solve(p), Catch::Contains("contacts[0].normal"));
  p = pinch(1.0, 0.5);
  p.contact_uncertainty = 0.002;
  REQUIRE_THROWS_WITH(optimizer.solve(p), Catch::Contains("curvature_radius"));
  p = pinch(1.0, 0.5);
  p.wrenches.resize(6, 0);
  REQUIRE_THROWS_WITH(optimizer.solve(p), Catch::Contains("wrenches"));
  p = pinch(1.0, -0.5);
  REQUIRE_THROWS_AS(optimizer.solve(p), InvalidInput);
}

TEST_CASE("a warm start from the previous basis reproduces the cold answer in fewer pivots") {
  std::mt19937 rng(8);
  RobustForceProblem p = randomProblem(rng, 5, 16);
  ForceOptimizer warm;
  RobustForceResult first = warm.solve(p);
  for (int attempt = 0; attempt < 50 && !first.feasible(); ++attempt) {
    p = randomProblem(rng, 5, 16);
    first = warm.solve(p);
  }
  REQUIRE(first.feasible());
  // The next cycle: contacts moved by a few tenths of a millimetre.
  for (auto& c : p.contacts) c.position += 2e-4 * graspd::testing::randomUnitVector(rng);
  const RobustForceResult again = warm.solve(p);
  ForceOptimizer cold;
  const RobustForceResult reference = cold.solve(p);
  REQUIRE(again.feasible());
  REQUIRE(again.sum_normal_force == Approx(reference.sum_normal_force).epsilon(1e-9));
  REQUIRE(again.lp_iterations < reference.lp_iterations);
}
