// Q-distance LPs through GLPK.
#include "planner/q_distance_reference.hpp"

#include <algorithm>
#include <limits>

#include "planner/glpk_lp.hpp"

namespace graspd::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Rows: Σ α_j w_j + (extra columns) = p, Σ α_j = 1.
GeneralLp hullLp(const Matrix6X& w, int extra_columns, const Vector6& p) {
  const int n = static_cast<int>(w.cols());
  GeneralLp lp = GeneralLp::zeros(7, n + extra_columns);
  lp.a.topLeftCorner(6, n) = w;
  lp.a.row(6).head(n).setOnes();
  lp.row_lower.head<6>() = p;
  lp.row_upper.head<6>() = p;
  lp.row_lower[6] = lp.row_upper[6] = 1.0;
  return lp;
}
}  // namespace

double referenceQDistancePlus(const Matrix6X& w, const Matrix6X& q, const Vector6& p) {
  const int n = static_cast<int>(w.cols());
  const int k = static_cast<int>(q.cols());
  GeneralLp lp = hullLp(w, k, p);
  lp.a.block(0, n, 6, k) = -q;
  lp.cost.tail(k).setOnes();
  const GeneralLpSolution s = solveWithGlpk(lp);
  return s.status == GeneralLpSolution::Status::Optimal ? s.objective : kInf;
}

double referenceQDistanceMinus(const Matrix6X& w, const Matrix6X& q, const Vector6& p) {
  const int n = static_cast<int>(w.cols());
  double best = -kInf;
  for (int k = 0; k < q.cols(); ++k) {
    GeneralLp lp = hullLp(w, 1, p);
    lp.a.block(0, n, 6, 1) = -q.col(k);
    lp.cost[n] = 1.0;
    lp.maximize = true;
    const GeneralLpSolution s = solveWithGlpk(lp);
    if (s.status != GeneralLpSolution::Status::Optimal) return kInf;
    best = std::max(best, -s.objective);
  }
  return best;
}

}  // namespace graspd::planner
