// Q-distance LPs and their basis-derived gradients; see q_distance.hpp.
#include "planner/q_distance.hpp"

#include <limits>

namespace graspd::planner {

std::string_view toString(Differentiability d) {
  switch (d) {
    case Differentiability::Differentiable:
      return "differentiable";
    case Differentiability::NotRequested:
      return "not_requested";
    case Differentiability::ZeroDistance:
      return "zero_distance";
    case Differentiability::DegenerateBasis:
      return "degenerate_basis";
    case Differentiability::NonUniqueOptimum:
      return "non_unique_optimum";
    case Differentiability::TiedQVertices:
      return "tied_q_vertices";
    case Differentiability::SolverFailure:
      return "solver_failure";
  }
  return "unknown";
}

QDistanceSolver::QDistanceSolver(QSet q) : q_(std::move(q)), lp_(7, 1) {}

void QDistanceSolver::reserve(int columns) {
  if (lp_.maxCols() >= columns) return;
  lp_ = DenseSimplex(7, columns);
  a_.resize(7, columns);
  c_.resize(columns);
}

void QDistanceSolver::loadPolytope(const Matrix6X& w, const Vector6& p, int extra_columns) {
  const int n = static_cast<int>(w.cols());
  reserve(n + extra_columns);
  const int cols = n + extra_columns;
  auto a = a_.leftCols(cols);
  a.setZero();
  a.topLeftCorner(6, n) = w;
  a.row(6).head(n).setOnes();
  b_.resize(7);
  b_.head<6>() = p;
  b_[6] = 1.0;
  c_.head(cols).setZero();
  lp_.setProblem(a, b_, c_.head(cols));
}

Differentiability QDistanceSolver::classifyBasis(double value) {
  if (std::abs(value) <= kDegeneracyTolerance) return Differentiability::ZeroDistance;
  if (lp_.smallestBasicValue() <= kDegeneracyTolerance) return Differentiability::DegenerateBasis;
  if (lp_.smallestNonbasicReducedCost() <= kDegeneracyTolerance)
    return Differentiability::NonUniqueOptimum;
  return Differentiability::Differentiable;
}

void QDistanceSolver::fillGradient(int n_wrenches, QDistanceResult& out) {
  out.wrench_gradient = Matrix6X::Zero(6, n_wrenches);
  const Vector6 y = lp_.duals().head<6>();
  for (int j = 0; j < n_wrenches; ++j) {
    const double alpha = lp_.value(j);
    if (alpha != 0.0) out.wrench_gradient.col(j) = -alpha * y;
  }
}

QDistanceResult QDistanceSolver::minus(const Matrix6X& w, const Vector6& p, bool with_gradient) {
  const int n = static_cast<int>(w.cols());
  QDistanceResult out;
  // Column n is the ray variable ρ; zero while testing p ∈ co(W) so it cannot enter.
  loadPolytope(w, p, 1);
  const DenseSimplex::Status membership = lp_.solve();
  out.lp_iterations = lp_.iterations();
  if (membership == DenseSimplex::Status::Infeasible) {
    out.solved = true;
    return out;
  }
  if (membership != DenseSimplex::Status::Optimal) return out;
  out.inside = true;
  start_basis_ = lp_.basis();

  c_.head(n + 1).setZero();
  c_[n] = -1.0;
  lp_.setCost(c_.head(n + 1));
  column_.resize(7);
  double best = std::numeric_limits<double>::infinity(), second = best;
  for (int k = 0; k < q_.size(); ++k) {
    column_.head<6>() = -q_.vertices().col(k);
    column_[6] = 0.0;
    lp_.setColumn(n, column_);
    lp_.setBasis(start_basis_);
    const DenseSimplex::Status st = lp_.resolve();
    out.lp_iterations += lp_.iterations();
    if (st != DenseSimplex::Status::Optimal) return out;  // ρ_k is bounded: co(W) is compact
    const double rho = lp_.value(n);
    if (rho < best) {
      second = best;
      best = rho;
      out.active_vertex = k;
      best_basis_ = lp_.basis();
    } else if (rho < second) {
      second = rho;
    }
  }
  out.solved = true;
  out.value = -best;
  if (!with_gradient) return out;

  // Re-install the maximising vertex and its optimal basis: no pivots, just the factorisation.
  column_.head<6>() = -q_.vertices().col(out.active_vertex);
  lp_.setColumn(n, column_);
  lp_.setBasis(best_basis_);
  lp_.resolve();
  out.differentiability = classifyBasis(out.value);
  if (out.differentiability == Differentiability::Differentiable &&
      second - best <= kDegeneracyTolerance) {
    out.differentiability = Differentiability::TiedQVertices;
  }
  if (wantsGradient(out.differentiability)) fillGradient(n, out);
  return out;
}

QDistanceResult QDistanceSolver::plus(const Matrix6X& w, const Vector6& p, bool with_gradient) {
  const int n = static_cast<int>(w.cols());
  const int k = q_.size();
  QDistanceResult out;
  loadPolytope(w, p, k);
  a_.block(0, n, 6, k) = -q_.vertices();
  c_.head(n + k).setZero();
  c_.segment(n, k).setOnes();
  lp_.setProblem(a_.leftCols(n + k), b_, c_.head(n + k));
  const DenseSimplex::Status st = lp_.solve();
  out.lp_iterations = lp_.iterations();
  if (st != DenseSimplex::Status::Optimal) {
    out.differentiability = Differentiability::SolverFailure;
    return out;
  }
  out.solved = true;
  out.value = lp_.objective();
  out.inside = out.value <= kDegeneracyTolerance;
  if (!with_gradient) return out;
  out.differentiability = classifyBasis(out.value);
  if (wantsGradient(out.differentiability)) fillGradient(n, out);
  return out;
}

QDistanceResult QDistanceSolver::distance(const Matrix6X& w, const Vector6& p, bool with_gradient) {
  QDistanceResult inner = minus(w, p, with_gradient);
  if (!inner.solved || inner.inside) {
    if (!inner.solved && with_gradient) inner.differentiability = Differentiability::SolverFailure;
    return inner;
  }
  QDistanceResult outer = plus(w, p, with_gradient);
  outer.lp_iterations += inner.lp_iterations;
  outer.inside = false;
  return outer;
}

}  // namespace graspd::planner
