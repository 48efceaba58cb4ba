// The Q-distance of Zhu & Wang (seed §3.1) and its exact derivatives.
//
// For a point p and the polytope A = co(W) spanned by the columns w_j of W (6-D wrench space,
// the units of primitive_wrenches.hpp):
//   d_Q⁺(p, A) = min ‖a − p‖_Q over a ∈ A                 — one LP (eq. 3.1), > 0 iff p ∉ A;
//   d_Q⁻(p, A) = −max{ρ : ρQ ⊂ A − p} = max_k −ρ_k        — K LPs, one per vertex q_k (eq. 3.8),
//                where ρ_k = max{ρ : p + ρ q_k ∈ A};   < 0 iff p ∈ int A.
//   d_Q(p, A)  = d_Q⁻ if p ∈ A, else d_Q⁺. Force closure ⇔ d_Q(0, co(W)) < 0.
//
// Derivatives. Both LPs read  min cᵀx  s.t.  Σ_j α_j w_j − (Q-part) = p,  Σ_j α_j = 1,  x ≥ 0.
// At a non-degenerate optimal basis with simplex multipliers y (7-vector), the standard
// sensitivity ∂z/∂A_rj = −y_r x_j gives, for every column,
//     ∂d/∂w_j = −α_j* · y_{1..6}          (zero for α_j* = 0),
// which is eq. 3.4 and its d_Q⁻ twin written through the dual instead of D₁⁻¹/D₂⁻¹. It holds
// when the optimum is unique, every basic variable is strictly positive (|B⁺| = m+1), d ≠ 0,
// and, for d_Q⁻, the maximising vertex k is unique; otherwise the result says which condition
// failed and carries no gradient.
#pragma once

#include <string_view>

#include "planner/online_types.hpp"
#include "planner/q_set.hpp"
#include "planner_online/dense_simplex.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

enum class Differentiability {
  Differentiable,
  NotRequested,      // the caller did not ask for a gradient
  ZeroDistance,      // p on the boundary of A: d = 0 is a kink
  DegenerateBasis,   // a basic variable is zero: |B⁺| < m + 1
  NonUniqueOptimum,  // a non-basic reduced cost is zero
  TiedQVertices,     // d_Q⁻: two vertices of Q attain the maximum
  SolverFailure,     // the LP did not reach an optimum (iteration limit)
};

std::string_view toString(Differentiability d);

struct QDistanceResult {
  bool solved = false;  // the LPs reached optima
  bool inside = false;  // p ∈ co(W): value is d_Q⁻, otherwise d_Q⁺
  double value = 0.0;   // d_Q, in the units of W
  Differentiability differentiability = Differentiability::NotRequested;
  int active_vertex = -1;    // d_Q⁻: index k of the vertex that attains the maximum
  Matrix6X wrench_gradient;  // 6 × N, column j = ∂d/∂w_j; empty unless Differentiable
  int lp_iterations = 0;
};

// Reusable solver: keeps its LP workspace between calls (it only reallocates when a larger
// problem arrives), so repeated evaluations in an optimiser do not allocate.
class QDistanceSolver {
 public:
  // Degeneracy threshold for the differentiability tests, in the units of W.
  static constexpr double kDegeneracyTolerance = 1e-9;

  explicit QDistanceSolver(QSet q = QSet::regularSimplex());

  const QSet& qSet() const { return q_; }

  // Optimisers need a direction at kinks too: when set, a solved LP always yields the gradient
  // of its final optimal basis (a one-sided derivative; at a kink it depends on the pivoting),
  // and `differentiability` still says why d is not differentiable there. Default off.
  void setBasisGradientAtKinks(bool on) { gradient_at_kinks_ = on; }

  // d_Q(p, co(W)): d_Q⁻ when p ∈ co(W), else d_Q⁺.
  QDistanceResult distance(const Matrix6X& w, const Vector6& p, bool with_gradient = false);
  // d_Q⁻ alone; returns solved = true, inside = false when p ∉ co(W) (value then undefined, 0).
  QDistanceResult minus(const Matrix6X& w, const Vector6& p, bool with_gradient = false);
  // d_Q⁺ alone (0 when p ∈ co(W)).
  QDistanceResult plus(const Matrix6X& w, const Vector6& p, bool with_gradient = false);

 private:
  void reserve(int columns);
  void loadPolytope(const Matrix6X& w, const Vector6& p, int extra_columns);
  Differentiability classifyBasis(double value);
  void fillGradient(int n_wrenches, QDistanceResult& out);

  bool wantsGradient(Differentiability d) const {
    return d == Differentiability::Differentiable ||
           (gradient_at_kinks_ && d != Differentiability::SolverFailure);
  }

  QSet q_;
  bool gradient_at_kinks_ = false;
  DenseSimplex lp_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_, c_, column_;
  Eigen::VectorXi start_basis_, best_basis_;
};

}  // namespace graspd::planner
