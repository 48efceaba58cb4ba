// DenseSimplex: a revised simplex method for small, dense, standard-form linear programs
//
//     minimise cᵀx   subject to   A x = b,   x ≥ 0,
//
// with A at most max_rows × max_cols. It exists because the Q-distance (seed §3.1) solves many
// tiny LPs (7 rows, a few dozen columns) in the planner's inner loop, where a general solver's
// set-up cost dominates. GLPK (glpk_lp.hpp) is its test oracle.
//
// Method: two phases with one artificial variable per row, an explicit basis inverse updated
// by elementary row operations and rebuilt by Gauss–Jordan elimination every
// kRefactorInterval pivots and at the end; Dantzig pricing, switching to Bland's rule after a
// run of degenerate pivots so it cannot cycle.
//
// Real-time properties: every buffer is allocated in the constructor; setProblem/solve/resolve
// never allocate, never throw and stop after a bounded number of pivots (max_iterations).
// Results carry a Status, not exceptions. Dimensionless: units are whatever the caller's are.
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace graspd::online {

class DenseSimplex {
 public:
  enum class Status { NotSolved, Optimal, Infeasible, Unbounded, IterationLimit, TooLarge };

  struct Tolerances {
    double primal = 1e-9;  // feasibility of x ≥ 0 and of phase 1's residual (relative to 1 + ‖b‖∞)
    double dual = 1e-10;   // a reduced cost below −dual prices a column in
    double pivot = 1e-10;  // smallest admissible pivot element
  };

  DenseSimplex(int max_rows, int max_cols);

  int maxRows() const { return max_rows_; }
  int maxCols() const { return max_cols_; }

  // Copies the problem in. Returns false (and keeps nothing) if it exceeds the capacity.
  bool setProblem(const Eigen::Ref<const Eigen::MatrixXd>& a,
                  const Eigen::Ref<const Eigen::VectorXd>& b,
                  const Eigen::Ref<const Eigen::VectorXd>& c);
  // Changes one column of A or the whole cost vector of the current problem.
  void setColumn(int j, const Eigen::Ref<const Eigen::VectorXd>& column);
  void setCost(const Eigen::Ref<const Eigen::VectorXd>& c);
  void setTolerances(const Tolerances& tolerances) { tol_ = tolerances; }
  void setMaxIterations(int iterations) { max_iterations_ = iterations; }

  // Solves from scratch (phase 1 then phase 2).
  Status solve();
  // Phase 2 from the current basis (warm start), after costs or columns changed. Falls back to
  // solve() if the current basis is singular or no longer primal feasible.
  Status resolve();
  // Installs a basis saved with basis()/copyBasis (row r → variable index; ≥ cols() denotes the
  // artificial of row index − cols()). The next resolve() starts from it.
  void setBasis(const Eigen::Ref<const Eigen::VectorXi>& basis);

  Status status() const { return status_; }
  int rows() const { return m_; }
  int cols() const { return n_; }
  int iterations() const { return iterations_; }

  double objective() const;
  // Value of structural variable j (0 if non-basic).
  double value(int j) const;
  // Writes x (size cols()).
  void solution(Eigen::Ref<Eigen::VectorXd> x) const;
  // Simplex multipliers y = B⁻ᵀ c_B (size rows()): ∂objective/∂b, and ∂objective/∂A_rj = −y_r x_j.
  Eigen::Ref<const Eigen::VectorXd> duals() const { return y_.head(m_); }
  // Current basis: row r → variable index (≥ cols() means the artificial of that row).
  Eigen::Ref<const Eigen::VectorXi> basis() const { return basis_.head(m_); }
  bool isBasic(int j) const { return position_[j] >= 0; }
  // c_j − A_jᵀ y for structural j (0 for basic j).
  double reducedCost(int j) const;

  // After Status::Unbounded: a ray d ≥ 0 with A d = 0 and cᵀd < 0 along which the objective
  // falls without bound (size cols()). In a dual LP this is the Farkas certificate of primal
  // infeasibility.
  void unboundedRay(Eigen::Ref<Eigen::VectorXd> ray) const;

  // Degeneracy diagnostics of an optimal basis:
  // smallest basic value (an artificial left in the basis counts as 0)...
  double smallestBasicValue() const;
  // ...and smallest reduced cost over non-basic structural columns (+inf if none).
  double smallestNonbasicReducedCost() const;

 private:
  static constexpr int kRefactorInterval = 32;

  enum class Phase { One, Two };
  Status iterate(Phase phase);
  bool refactor();                 // B⁻¹ and x_B from the basis; false if singular
  void computeDuals(Phase phase);  // y_
  double cost(int var, Phase phase) const;
  void enteringColumn(int var, Eigen::Ref<Eigen::VectorXd> out) const;  // u = B⁻¹ A_var
  double priceColumn(int var) const;                                    // A_varᵀ y
  void pivot(int row, int var);
  void driveOutArtificials();
  Status finishPhaseTwo();  // phase 2, then an accurate refactor and the duals
  bool isArtificial(int var) const { return var >= n_; }

  int max_rows_, max_cols_;
  int m_ = 0, n_ = 0;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_, c_;
  Eigen::MatrixXd binv_, work_;  // B⁻¹ and Gauss–Jordan scratch
  Eigen::VectorXd xb_, y_, u_;
  Eigen::VectorXd prices_;  // A_jᵀ y of every structural column, for pricing
  Eigen::VectorXi basis_, position_;  // position_[var] = row of a basic var, −1 otherwise
  Eigen::VectorXd art_sign_;          // artificial of row r has column art_sign_[r]·e_r
  bool has_basis_ = false;
  Tolerances tol_;
  int max_iterations_ = 0;  // 0: automatic, 20·(rows + cols) + 100
  int iterations_ = 0;
  int unbounded_column_ = -1;  // entering column when Unbounded was detected
  int pivots_since_refactor_ = 0;
  Status status_ = Status::NotSolved;
};

std::string_view toString(DenseSimplex::Status status) noexcept;  // optimal, infeasible, …

}  // namespace graspd::online
