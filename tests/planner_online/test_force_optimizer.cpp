// Robust force optimisation: hand-worked margins, exact-cone verification, the general LP as
// oracle, and infeasibility with the right reason.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "planner/glpk_lp.hpp"
#include "planner_online/contact.hpp"
#include "planner_online/external_wrench_set.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/force_verification.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/invalid_input.hpp"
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

// One constraint of the robust LP in contact-force space, written from the seed's 7.15–7.17
// here: lower ≤ g·f_l ≤ upper for every wrench's forces f_l. Contact-major, the friction faces
// first, then per joint the upper and the lower torque row (ForceConstraint's order).
struct OracleRow {
  Eigen::RowVectorXd g;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

// The row of `rows` that constraint c names.
const OracleRow& rowOf(const RobustForceProblem& p, const std::vector<OracleRow>& rows,
                       const ForceConstraint& c) {
  std::size_t r = 0;
  for (int i = 0; i < c.contact; ++i) r += p.cone_edges + 2 * p.contacts[i].jacobian.cols();
  if (c.kind == ForceConstraint::Kind::Friction) return rows.at(r + c.index);
  r += p.cone_edges + 2 * c.index;
  return rows.at(c.kind == ForceConstraint::Kind::TorqueUpper ? r : r + 1);
}

// The full robust LP with every (wrench, row) pair, in contact-force variables per wrench tied
// by f_l = f0_l + f_int with G f_int = 0, solved by GLPK: the oracle of the reduced dense LP.
// `constraint_rows` (when given) receives the constraint rows, the same for every wrench.
double glpkRobustOptimum(const RobustForceProblem& p, double mu_reduced, bool& feasible,
                         std::vector<OracleRow>* constraint_rows = nullptr) {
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
        if (constraint_rows && l == 0) constraint_rows->push_back({row, 0.0, inf});
      }
      for (int k = 0; k < c.jacobian.cols(); ++k) {
        for (const double sign : {1.0, -1.0}) {
          Eigen::RowVectorXd row = c.jacobian.col(k).norm() * kappa[i] * normals;
          row.segment<3>(3 * i) +=
              (sign * c.jacobian.col(k) + sqrt_mu * p.contact_uncertainty * c.normal).transpose();
          lp.a.row(r) = row;
          lp.row_lower[r] = -inf;
          lp.row_upper[r] = c.torque_limits[k] - row.dot(f0);
          if (constraint_rows && l == 0)
            constraint_rows->push_back({row, -inf, c.torque_limits[k]});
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
  REQUIRE(reducedFriction(0.3, 0.01, 0.0225) == 0.0);
}

TEST_CASE("margins of a four-finger cross worked by hand") {
  // Four fingers at ±r x̂ and ±r ŷ, normals to the centre c = 0. Then Σ p_i = 0 and
  // Σ S(p_i)S(p_i)ᵀ = Σ (r² I − p_i p_iᵀ) = r² diag(2, 2, 4), so G Gᵀ = diag(4 I, r² diag(2, 2, 4))
  // and the torque block of G⁺ = Gᵀ(G Gᵀ)⁻¹ for contact i is −S(p_i) diag(1/2, 1/2, 1/4)/r²,
  // whose largest singular value is 1/(2r) for every contact (S(x̂) diag(·) has singular values
  // 1/2, 1/4, 0 over r). Hence κ = δp √(1+μ²)/(2r) (7.15), for every contact.
  RobustForceProblem p;
  const double r = 0.03, mu = 0.5, dp = 0.001;
  const double j_norms[3] = {0.05, 0.03, 0.02};
  for (const Vector3& n :
       {Vector3(-1, 0, 0), Vector3(1, 0, 0), Vector3(0, -1, 0), Vector3(0, 1, 0)}) {
    FingerContact f;
    f.position = -r * n;
    f.normal = n;
    f.jacobian = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) f.jacobian(k, k) = j_norms[k];  // ‖J_k‖ = 0.05, 0.03, 0.02 m
    f.torque_limits = Eigen::Vector3d::Constant(1.0);
    p.contacts.push_back(f);
  }
  p.friction = mu;
  p.contact_uncertainty = dp;
  p.curvature_radius = r;
  p.wrenches = weightWrenches(0.1, {Vector3(0, 0, -9.81)}, {Vector3::Zero()});
  const double kappa = dp * std::sqrt(1 + mu * mu) / (2 * r);
  CHECK(marginCoefficients(p).isApprox(Eigen::VectorXd::Constant(4, kappa), 1e-12));
  ForceOptimizer optimizer;
  const RobustForceResult result = optimizer.solve(p);
  REQUIRE(result.feasible());
  const WrenchForces w = wrenchForces(p, result, 0);
  double sum_fn = 0.0;
  for (int i = 0; i < 4; ++i) sum_fn += p.contacts[i].normal.dot(w.forces.col(i));
  for (int i = 0; i < 4; ++i) {
    INFO("contact " << i);
    CHECK(w.force_margins[i] == Approx(kappa * sum_fn).epsilon(1e-12));
    // 7.17: |δτ_ik| = √(1+μ²) δp f_n,i + ‖J_k‖ κ Σ f_n, with the numbers above.
    const double fn = p.contacts[i].normal.dot(w.forces.col(i));
    for (int k = 0; k < 3; ++k)
      CHECK(w.torque_margins[i][k] ==
            Approx(std::sqrt(1 + mu * mu) * dp * fn + j_norms[k] * kappa * sum_fn).epsilon(1e-12));
  }
  // 0.981 N along z held by friction μ′ on normal forces cut by the margins: every contact's
  // usable normal force is f_n − κ Σ f_n, so μ′ (Σ f_n − 4κ Σ f_n) ≥ 0.981.
  const double mu_reduced = std::tan(std::atan(mu) - 2 * std::asin(dp / (2 * r)));
  CHECK(result.reduced_friction == Approx(mu_reduced).epsilon(1e-12));
  CHECK(sum_fn >= 0.981 / (mu_reduced * (1 - 4 * kappa)) * (1 - 1e-9));
  CHECK(verifyForces(p, result).passed());
}

// Each active constraint is tight at the wrench it names, and that wrench is its worst: the
// constraint holds at every wrench's forces, and none comes closer to its bound.
void checkActiveAtTheirWrenches(const RobustForceProblem& p, const RobustForceResult& result,
                                const std::vector<OracleRow>& rows) {
  REQUIRE_FALSE(result.active.empty());
  for (const ForceConstraint& c : result.active) {
    INFO(describe(c));
    const OracleRow& row = rowOf(p, rows, c);
    const Eigen::RowVectorXd lhs = row.g * result.contact_forces;  // per wrench
    const double scale = 1.0 + lhs.cwiseAbs().maxCoeff();
    const bool lower = std::isfinite(row.lower);
    const double bound = lower ? row.lower : row.upper;
    REQUIRE(c.wrench >= 0);
    REQUIRE(c.wrench < lhs.size());
    CHECK(lhs[c.wrench] == Approx(bound).margin(1e-7 * scale));
    const double extreme = lower ? lhs.minCoeff() : lhs.maxCoeff();
    CHECK(lhs[c.wrench] == Approx(extreme).margin(1e-9 * scale));
    CHECK((lower ? lhs.minCoeff() - bound : bound - lhs.maxCoeff()) > -1e-7 * scale);
  }
}

TEST_CASE("every feasible answer holds on the exact cone, balances every wrench and matches GLPK") {
  std::mt19937 rng(404);
  int feasible = 0, infeasible = 0;
  ForceOptimizer optimizer;  // reused: warm starts between problems of equal size
  for (int trial = 0; trial < 1000; ++trial) {
    const RobustForceProblem p = randomProblem(rng, 3 + trial % 3, 16);
    const RobustForceResult result = optimizer.solve(p);
    bool oracle_feasible = false;
    std::vector<OracleRow> rows;
    const double oracle = glpkRobustOptimum(p, result.reduced_friction, oracle_feasible, &rows);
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
    checkActiveAtTheirWrenches(p, result, rows);
  }
  REQUIRE(feasible > 200);
  REQUIRE(infeasible > 50);
}

// The reduced LP (formulateRobustForceLp, its formulation checked against the unreduced oracle
// above) handed to GLPK: the dense simplex's optimum and its feasibility verdict agree on 3000
// more problems, cold and warm-started, of 3 to 6 contacts and up to 64 wrenches.
TEST_CASE("the dense simplex agrees with GLPK on the reduced LP of 3000 random force problems") {
  std::mt19937 rng(2323);
  int feasible = 0, infeasible = 0;
  ForceOptimizer optimizer;
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 3000; ++trial) {
    const RobustForceProblem p = randomProblem(rng, 3 + trial % 4, 8 + 8 * (trial % 8));
    const RobustForceResult result = optimizer.solve(p);
    const RobustForceLp lp = formulateRobustForceLp(p);
    INFO("trial " << trial << " " << result.reason);
    if (lp.b.size() == 0) {  // nothing to solve: friction eaten, or a wrench unbalanced
      REQUIRE_FALSE(result.feasible());
      continue;
    }
    GeneralLp general =
        GeneralLp::zeros(static_cast<int>(lp.a.rows()), static_cast<int>(lp.a.cols()));
    general.a = lp.a;
    general.row_lower = lp.b;
    general.row_upper.setConstant(inf);
    general.col_lower.setConstant(-inf);
    general.cost = lp.c;
    const GeneralLpSolution s = solveWithGlpk(general);
    REQUIRE(result.feasible() == (s.status == GeneralLpSolution::Status::Optimal));
    if (!result.feasible()) {
      ++infeasible;
      continue;
    }
    ++feasible;
    REQUIRE(lp.c.dot(result.internal_force) == Approx(s.objective).epsilon(1e-7).margin(1e-9));
    REQUIRE(verifyForces(p, result).passed(1e-9));
  }
  REQUIRE(feasible > 500);
  REQUIRE(infeasible > 100);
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

TEST_CASE("verification recomputes what it checks: a tampered answer fails") {
  RobustForceProblem p = pinch(1.0, 0.5);
  p.contact_uncertainty = 0.001;
  p.curvature_radius = 0.03;
  ForceOptimizer optimizer;
  const RobustForceResult good = optimizer.solve(p);
  REQUIRE(good.feasible());
  const ForceVerification ok = verifyForces(p, good);
  CHECK(ok.passed());
  CHECK(ok.worst_internal_force_spread < 1e-9);
  CHECK(ok.reduced_friction == Approx(good.reduced_friction).epsilon(1e-14));
  // A result that claims more friction than the problem leaves is judged by the problem's μ′.
  RobustForceResult claims = good;
  claims.reduced_friction = 0.5;
  CHECK(verifyForces(p, claims).reduced_friction == Approx(good.reduced_friction));
  // One wrench's forces given an extra squeeze of their own (balanced, inside the cones): each
  // set still balances its wrench, but they no longer share one internal force.
  RobustForceResult mixed = good;
  mixed.contact_forces.block<3, 1>(0, 1) += 0.2 * p.contacts[0].normal;
  mixed.contact_forces.block<3, 1>(3, 1) += 0.2 * p.contacts[1].normal;
  const ForceVerification v = verifyForces(p, mixed);
  CHECK(v.worst_equilibrium_residual < 1e-9);
  CHECK(v.worst_internal_force_spread == Approx(0.2 * std::sqrt(2.0)).epsilon(1e-9));
  CHECK_FALSE(v.passed());
  // An answer that leaves out a wrench's forces leaves that wrench unbalanced.
  RobustForceResult partial = good;
  REQUIRE(partial.contact_forces.cols() > 1);
  partial.contact_forces.conservativeResize(Eigen::NoChange, partial.contact_forces.cols() - 1);
  CHECK(std::isinf(verifyForces(p, partial).worst_equilibrium_residual));
  CHECK_FALSE(verifyForces(p, partial).passed());
}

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
  // 2 gravity directions × 27 centre-of-mass samples = 54 wrenches, indexed from 0.
  REQUIRE(pinch(0.02, 0.5).wrenches.cols() == 54);
  for (const auto& c : weak.conflicting) {
    REQUIRE(c.wrench >= 0);
    REQUIRE(c.wrench < 54);
  }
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
  p.contact_uncertainty = 0.01;  // the seed's δp_max on the seed's r: no friction left
  p.curvature_radius = 0.0225;
  const RobustForceResult tilted = optimizer.solve(p);
  REQUIRE(tilted.status == RobustForceResult::Status::FrictionTooLow);
  REQUIRE(tilted.reduced_friction == 0.0);
  REQUIRE_THAT(tilted.reason, Catch::Contains("μ′ = 0"));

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

TEST_CASE("mu prime at and beyond the friction angle: no friction, never a wrapped-round cone") {
  // θ_max = atan μ exactly when δp = 2r sin(atan(μ)/2): just below it some friction is left,
  // at and above it none — however large δp grows (the printed tan(atan μ − θ) would give
  // 6.67 at δp = 3.8 cm and 0.30 at 4.5 cm on r = 2.25 cm, μ = 0.3).
  const double mu = 0.3, r = 0.0225;
  const double boundary = 2 * r * std::sin(std::atan(mu) / 2);  // 6.53 mm
  REQUIRE(boundary == Approx(0.006534).epsilon(1e-3));
  REQUIRE(reducedFriction(mu, 0.99 * boundary, r) > 0.0);
  REQUIRE(reducedFriction(mu, 0.99 * boundary, r) < 0.01);
  for (const double dp : {boundary * (1 + 1e-12), 0.01, 0.038, 0.045, 0.05, 1.0}) {
    INFO("dp = " << dp);
    REQUIRE(reducedFriction(mu, dp, r) == 0.0);
  }
  // A chord of the diameter or longer lets the normal turn all the way round.
  REQUIRE(normalTiltBound(0.045, r) == Approx(std::numbers::pi));
  REQUIRE(normalTiltBound(0.05, r) == Approx(std::numbers::pi));
  REQUIRE(normalTiltBound(0.038, r) == Approx(2 * std::asin(0.038 / 0.045)));
  // The optimiser reports it as friction_too_low with the reason, not as a failed LP.
  RobustForceProblem p = pinch(1.0, mu);
  p.curvature_radius = r;
  for (const double dp : {0.038, 0.045}) {
    p.contact_uncertainty = dp;
    ForceOptimizer optimizer;
    const RobustForceResult result = optimizer.solve(p);
    INFO("dp = " << dp << ": " << result.reason);
    REQUIRE(result.status == RobustForceResult::Status::FrictionTooLow);
    REQUIRE(result.reduced_friction == 0.0);
    REQUIRE_THAT(result.reason, Catch::Contains("friction angle"));
  }
}

TEST_CASE("the centre-of-mass box is sampled per axis: its corners, or a grid with its centre") {
  const Vector3 half(0.01, 0.02, 0.03);
  const std::vector<Vector3> corners = centerOfMassSamples(half, 2);
  REQUIRE(corners.size() == 8);
  // Every sign pattern exactly once.
  std::vector<int> seen(8, 0);
  for (const Vector3& c : corners) {
    CHECK(c.cwiseAbs().isApprox(half, 1e-15));
    ++seen[static_cast<std::size_t>((c.x() > 0) + 2 * (c.y() > 0) + 4 * (c.z() > 0))];
  }
  for (int s : seen) CHECK(s == 1);
  const std::vector<Vector3> grid = centerOfMassSamples(half, 3);
  REQUIRE(grid.size() == 27);
  CHECK(std::count_if(grid.begin(), grid.end(), [](const Vector3& c) { return c.isZero(); }) == 1);
  // The scalar form is the cube.
  const std::vector<Vector3> cube = centerOfMassSamples(0.02, 2);
  const std::vector<Vector3> same = centerOfMassSamples(Vector3::Constant(0.02), 2);
  REQUIRE(cube.size() == same.size());
  for (std::size_t i = 0; i < cube.size(); ++i) CHECK(cube[i] == same[i]);
}
