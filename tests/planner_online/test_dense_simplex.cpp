// DenseSimplex against hand-solved LPs and against GLPK on random problems.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include "planner/glpk_lp.hpp"
#include "planner_online/dense_simplex.hpp"

using namespace graspd::planner;
using Status = DenseSimplex::Status;

TEST_CASE("a small LP solved by hand") {
  // min −x1 − 2x2  s.t. x1 + x2 + s1 = 4, x1 + 3x2 + s2 = 6  → x = (3, 1), z = −5.
  Eigen::MatrixXd a(2, 4);
  a << 1, 1, 1, 0, 1, 3, 0, 1;
  Eigen::VectorXd b(2), c(4);
  b << 4, 6;
  c << -1, -2, 0, 0;
  DenseSimplex lp(2, 4);
  REQUIRE(lp.setProblem(a, b, c));
  REQUIRE(lp.solve() == Status::Optimal);
  REQUIRE(lp.objective() == Approx(-5.0).epsilon(1e-14));
  REQUIRE(lp.value(0) == Approx(3.0));
  REQUIRE(lp.value(1) == Approx(1.0));
  // Duals: y = (−0.5, −0.5) (shadow prices of the two resources).
  REQUIRE(lp.duals()[0] == Approx(-0.5));
  REQUIRE(lp.duals()[1] == Approx(-0.5));
  REQUIRE(lp.smallestBasicValue() == Approx(1.0));
}

TEST_CASE("infeasible, unbounded and oversized problems are reported by status") {
  DenseSimplex lp(2, 3);
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, 1, 1;
  Eigen::VectorXd b(2), c(2);
  b << 1, 2;  // x1 + x2 = 1 and = 2
  c << 1, 1;
  lp.setProblem(a, b, c);
  REQUIRE(lp.solve() == Status::Infeasible);

  Eigen::MatrixXd a2(1, 2);
  a2 << 1, -1;
  Eigen::VectorXd b2(1), c2(2);
  b2 << 1;
  c2 << 0, -1;  // x1 − x2 = 1, maximise x2
  lp.setProblem(a2, b2, c2);
  REQUIRE(lp.solve() == Status::Unbounded);

  REQUIRE_FALSE(lp.setProblem(Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3),
                              Eigen::VectorXd::Zero(3)));
  REQUIRE(lp.status() == Status::TooLarge);
}

TEST_CASE("Beale's cycling example terminates at the optimum") {
  // Beale (1955): Dantzig's rule without anti-cycling loops forever on this LP.
  Eigen::MatrixXd a(3, 7);
  a << 0.25, -60, -1.0 / 25, 9, 1, 0, 0, 0.5, -90, -1.0 / 50, 3, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::VectorXd b(3), c(7);
  b << 0, 0, 1;
  c << -0.75, 150, -1.0 / 50, 6, 0, 0, 0;
  DenseSimplex lp(3, 7);
  lp.setProblem(a, b, c);
  REQUIRE(lp.solve() == Status::Optimal);
  REQUIRE(lp.objective() == Approx(-0.05).epsilon(1e-12));
}

TEST_CASE("redundant equality rows are tolerated") {
  Eigen::MatrixXd a(3, 3);
  a << 1, 1, 1, 2, 2, 2, 1, 0, -1;
  Eigen::VectorXd b(3), c(3);
  b << 1, 2, 0;
  c << 1, 2, 3;
  DenseSimplex lp(3, 3);
  lp.setProblem(a, b, c);
  REQUIRE(lp.solve() == Status::Optimal);
  REQUIRE(lp.objective() == Approx(2.0));  // x = (0.5, 0, 0.5)
}

namespace {
// A random feasible standard-form LP with bounded objective: b = A x0 with x0 ≥ 0, and
// c = Aᵀ y0 + s0 with s0 ≥ 0 (dual feasible), so an optimum exists.
struct RandomLp {
  Eigen::MatrixXd a;
  Eigen::VectorXd b, c;
};
RandomLp randomLp(std::mt19937& rng, int m, int n, bool degenerate) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  RandomLp lp{Eigen::MatrixXd(m, n), Eigen::VectorXd(m), Eigen::VectorXd(n)};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) lp.a(i, j) = u(rng);
  Eigen::VectorXd x0(n), y0(m), s0(n);
  for (int j = 0; j < n; ++j) {
    x0[j] = degenerate && j % 3 == 0 ? 0.0 : pos(rng);
    s0[j] = pos(rng);
  }
  for (int i = 0; i < m; ++i) y0[i] = u(rng);
  lp.b = lp.a * x0;
  lp.c = lp.a.transpose() * y0 + s0;
  return lp;
}
}  // namespace

TEST_CASE("matches GLPK on 3000 random standard-form LPs") {
  std::mt19937 rng(42);
  DenseSimplex dense(10, 60);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int m = 2 + trial % 8;
    const int n = m + 1 + static_cast<int>(rng() % 40);
    const RandomLp p = randomLp(rng, m, n, trial % 2 == 1);
    GeneralLp general = GeneralLp::zeros(m, n);
    general.a = p.a;
    general.row_lower = general.row_upper = p.b;
    general.cost = p.c;
    const GeneralLpSolution oracle = solveWithGlpk(general);
    REQUIRE(oracle.status == GeneralLpSolution::Status::Optimal);
    dense.setProblem(p.a, p.b, p.c);
    REQUIRE(dense.solve() == Status::Optimal);
    const double scale = 1.0 + std::abs(oracle.objective);
    REQUIRE(std::abs(dense.objective() - oracle.objective) < 1e-8 * scale);
    Eigen::VectorXd x(n);
    dense.solution(x);
    REQUIRE((p.a * x - p.b).lpNorm<Eigen::Infinity>() < 1e-9);
    REQUIRE(x.minCoeff() >= 0.0);
    ++compared;
  }
  REQUIRE(compared == 3000);
}

TEST_CASE("warm start from a previous basis gives the cold-start optimum in fewer pivots") {
  std::mt19937 rng(7);
  int warm_pivots = 0, cold_pivots = 0;
  for (int trial = 0; trial < 200; ++trial) {
    RandomLp p = randomLp(rng, 7, 40, false);
    DenseSimplex lp(7, 40);
    lp.setProblem(p.a, p.b, p.c);
    REQUIRE(lp.solve() == Status::Optimal);
    // Perturb the cost a little, as between two control cycles.
    std::normal_distribution<double> noise(0.0, 0.01);
    for (int j = 0; j < 40; ++j) p.c[j] += std::abs(noise(rng));
    lp.setCost(p.c);
    REQUIRE(lp.resolve() == Status::Optimal);
    warm_pivots += lp.iterations();
    const double warm = lp.objective();
    DenseSimplex cold(7, 40);
    cold.setProblem(p.a, p.b, p.c);
    REQUIRE(cold.solve() == Status::Optimal);
    cold_pivots += cold.iterations();
    REQUIRE(warm == Approx(cold.objective()).epsilon(1e-10).margin(1e-12));
  }
  REQUIRE(warm_pivots < cold_pivots / 2);
}

TEST_CASE("duals are the derivative of the optimum with respect to b") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    RandomLp p = randomLp(rng, 5, 20, false);
    DenseSimplex lp(5, 20);
    lp.setProblem(p.a, p.b, p.c);
    REQUIRE(lp.solve() == Status::Optimal);
    if (lp.smallestBasicValue() < 1e-4)
      continue;  // a basis change within ±h would spoil the difference
    const Eigen::VectorXd y = lp.duals();
    for (int r = 0; r < 5; ++r) {
      const double h = 1e-7;
      Eigen::VectorXd bp = p.b, bm = p.b;
      bp[r] += h;
      bm[r] -= h;
      DenseSimplex lpp(5, 20), lpm(5, 20);
      lpp.setProblem(p.a, bp, p.c);
      lpm.setProblem(p.a, bm, p.c);
      REQUIRE(lpp.solve() == Status::Optimal);
      REQUIRE(lpm.solve() == Status::Optimal);
      REQUIRE((lpp.objective() - lpm.objective()) / (2 * h) ==
              Approx(y[r]).epsilon(1e-6).margin(1e-7));
    }
  }
}
