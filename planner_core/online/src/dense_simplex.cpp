// Revised simplex with an explicit basis inverse; see dense_simplex.hpp for the contract.
#include "planner_online/dense_simplex.hpp"

#include <cmath>
#include <limits>

namespace graspd::online {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSingular = 1e-13;
}  // namespace

DenseSimplex::DenseSimplex(int max_rows, int max_cols)
    : max_rows_(max_rows),
      max_cols_(max_cols),
      a_(max_rows, max_cols),
      b_(max_rows),
      c_(max_cols),
      binv_(max_rows, max_rows),
      work_(max_rows, 2 * max_rows),
      xb_(max_rows),
      y_(max_rows),
      u_(max_rows),
      prices_(max_cols),
      basis_(max_rows),
      position_(max_cols + max_rows),
      art_sign_(max_rows) {
  y_.setZero();
}

bool DenseSimplex::setProblem(const Eigen::Ref<const Eigen::MatrixXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b,
                              const Eigen::Ref<const Eigen::VectorXd>& c) {
  if (a.rows() > max_rows_ || a.cols() > max_cols_ || b.size() != a.rows() ||
      c.size() != a.cols()) {
    status_ = Status::TooLarge;
    return false;
  }
  m_ = static_cast<int>(a.rows());
  n_ = static_cast<int>(a.cols());
  a_.topLeftCorner(m_, n_) = a;
  b_.head(m_) = b;
  c_.head(n_) = c;
  has_basis_ = false;
  status_ = Status::NotSolved;
  return true;
}

void DenseSimplex::setColumn(int j, const Eigen::Ref<const Eigen::VectorXd>& column) {
  a_.col(j).head(m_) = column;
}

void DenseSimplex::setCost(const Eigen::Ref<const Eigen::VectorXd>& c) {
  c_.head(n_) = c;
}

void DenseSimplex::setBasis(const Eigen::Ref<const Eigen::VectorXi>& basis) {
  position_.head(n_ + m_).setConstant(-1);
  for (int r = 0; r < m_; ++r) {
    basis_[r] = basis[r];
    position_[basis[r]] = r;
  }
  has_basis_ = true;
}

double DenseSimplex::cost(int var, Phase phase) const {
  if (phase == Phase::One) return isArtificial(var) ? 1.0 : 0.0;
  return isArtificial(var) ? 0.0 : c_[var];
}

double DenseSimplex::priceColumn(int var) const {
  if (isArtificial(var)) return art_sign_[var - n_] * y_[var - n_];
  return a_.col(var).head(m_).dot(y_.head(m_));
}

void DenseSimplex::enteringColumn(int var, Eigen::Ref<Eigen::VectorXd> out) const {
  if (isArtificial(var)) {
    out = art_sign_[var - n_] * binv_.col(var - n_).head(m_);
    return;
  }
  for (int i = 0; i < m_; ++i) {
    double s = 0.0;
    for (int k = 0; k < m_; ++k) s += binv_(i, k) * a_(k, var);
    out[i] = s;
  }
}

void DenseSimplex::computeDuals(Phase phase) {
  for (int j = 0; j < m_; ++j) {
    double s = 0.0;
    for (int i = 0; i < m_; ++i) s += binv_(i, j) * cost(basis_[i], phase);
    y_[j] = s;
  }
}

void DenseSimplex::pivot(int row, int var) {
  const double ur = u_[row];
  const double step = std::max(xb_[row], 0.0) / ur;
  for (int i = 0; i < m_; ++i) {
    if (i == row) continue;
    xb_[i] -= step * u_[i];
    if (xb_[i] < 0.0 && xb_[i] > -tol_.primal) xb_[i] = 0.0;
  }
  xb_[row] = step;
  for (int k = 0; k < m_; ++k) binv_(row, k) /= ur;
  for (int i = 0; i < m_; ++i) {
    if (i == row || u_[i] == 0.0) continue;
    const double f = u_[i];
    for (int k = 0; k < m_; ++k) binv_(i, k) -= f * binv_(row, k);
  }
  position_[basis_[row]] = -1;
  basis_[row] = var;
  position_[var] = row;
}

bool DenseSimplex::refactor() {
  // Gauss–Jordan on [B | I] with partial pivoting.
  auto w = work_.topLeftCorner(m_, 2 * m_);
  w.setZero();
  for (int r = 0; r < m_; ++r) {
    const int var = basis_[r];
    if (isArtificial(var)) {
      w(var - n_, r) = art_sign_[var - n_];
    } else {
      w.col(r) = a_.col(var).head(m_);
    }
    w(r, m_ + r) = 1.0;
  }
  for (int col = 0; col < m_; ++col) {
    int best = col;
    for (int i = col + 1; i < m_; ++i) {
      if (std::abs(w(i, col)) > std::abs(w(best, col))) best = i;
    }
    if (std::abs(w(best, col)) < kSingular) return false;
    if (best != col) w.row(best).swap(w.row(col));
    const double p = w(col, col);
    w.row(col) /= p;
    for (int i = 0; i < m_; ++i) {
      const double f = w(i, col);
      if (i != col && f != 0.0) w.row(i) -= f * w.row(col);
    }
  }
  binv_.topLeftCorner(m_, m_) = w.rightCols(m_);
  for (int i = 0; i < m_; ++i) {
    double s = 0.0;
    for (int k = 0; k < m_; ++k) s += binv_(i, k) * b_[k];
    xb_[i] = s;
  }
  pivots_since_refactor_ = 0;
  return true;
}

DenseSimplex::Status DenseSimplex::iterate(Phase phase) {
  const int limit = max_iterations_ > 0 ? max_iterations_ : 20 * (m_ + n_) + 100;
  int degenerate_run = 0;
  while (true) {
    if (iterations_ >= limit) return Status::IterationLimit;
    computeDuals(phase);

    // Pricing over non-basic structural columns (artificials never re-enter), all n prices
    // Aᵀy in one matrix-vector product.
    const bool bland = degenerate_run > m_;
    int enter = -1;
    double best = -tol_.dual;
    prices_.head(n_).noalias() = a_.topLeftCorner(m_, n_).transpose() * y_.head(m_);
    for (int var = 0; var < n_; ++var) {
      if (position_[var] >= 0) continue;
      const double d = cost(var, phase) - prices_[var];
      if (d < best) {
        best = d;
        enter = var;
        if (bland) break;
      }
    }
    if (enter < 0) return Status::Optimal;

    enteringColumn(enter, u_.head(m_));

    // Ratio test. An artificial still basic in phase 2 blocks at ratio 0 on any non-zero
    // entry, so it stays at zero.
    int leave = -1;
    double best_ratio = kInf;
    for (int i = 0; i < m_; ++i) {
      double ratio;
      if (phase == Phase::Two && isArtificial(basis_[i]) && std::abs(u_[i]) > tol_.pivot) {
        ratio = 0.0;
      } else if (u_[i] > tol_.pivot) {
        ratio = std::max(xb_[i], 0.0) / u_[i];
      } else {
        continue;
      }
      const bool better = ratio < best_ratio - 1e-14;
      const bool tie = leave >= 0 && !better && ratio <= best_ratio + 1e-14;
      const bool prefer =
          tie && (bland ? basis_[i] < basis_[leave] : std::abs(u_[i]) > std::abs(u_[leave]));
      if (leave < 0 || better || prefer) {
        leave = i;
        best_ratio = std::min(best_ratio, ratio);
      }
    }
    if (leave < 0) {
      unbounded_column_ = enter;  // u_ still holds B⁻¹A_enter: the ray is (e_enter, −u)
      return Status::Unbounded;
    }

    degenerate_run = best_ratio <= tol_.primal ? degenerate_run + 1 : 0;
    pivot(leave, enter);
    ++iterations_;
    if (++pivots_since_refactor_ >= kRefactorInterval && !refactor()) return Status::IterationLimit;
  }
}

void DenseSimplex::driveOutArtificials() {
  for (int r = 0; r < m_; ++r) {
    if (!isArtificial(basis_[r])) continue;
    int best_var = -1;
    double best_abs = tol_.pivot * 10.0;
    for (int var = 0; var < n_; ++var) {
      if (position_[var] >= 0) continue;
      const double entry = binv_.row(r).head(m_).dot(a_.col(var).head(m_));
      if (std::abs(entry) > best_abs) {
        best_abs = std::abs(entry);
        best_var = var;
      }
    }
    if (best_var < 0) continue;  // redundant row: the artificial stays basic at zero
    enteringColumn(best_var, u_.head(m_));
    xb_[r] = 0.0;
    pivot(r, best_var);
  }
}

DenseSimplex::Status DenseSimplex::solve() {
  iterations_ = 0;
  position_.head(n_ + m_).setConstant(-1);
  binv_.topLeftCorner(m_, m_).setZero();
  for (int r = 0; r < m_; ++r) {
    art_sign_[r] = b_[r] < 0.0 ? -1.0 : 1.0;
    basis_[r] = n_ + r;
    position_[n_ + r] = r;
    binv_(r, r) = art_sign_[r];
    xb_[r] = std::abs(b_[r]);
  }
  pivots_since_refactor_ = 0;
  has_basis_ = true;

  Status st = iterate(Phase::One);
  if (st != Status::Optimal) return status_ = st;
  double residual = 0.0;
  for (int r = 0; r < m_; ++r) {
    if (isArtificial(basis_[r])) residual += std::max(xb_[r], 0.0);
  }
  const double scale = 1.0 + b_.head(m_).cwiseAbs().maxCoeff();
  if (residual > tol_.primal * scale) return status_ = Status::Infeasible;
  for (int r = 0; r < m_; ++r) {
    if (isArtificial(basis_[r])) xb_[r] = 0.0;
  }
  driveOutArtificials();
  return finishPhaseTwo();
}

DenseSimplex::Status DenseSimplex::resolve() {
  if (!has_basis_ || m_ == 0) return solve();
  iterations_ = 0;
  for (int r = 0; r < m_; ++r) art_sign_[r] = b_[r] < 0.0 ? -1.0 : 1.0;
  if (!refactor()) return solve();
  const double scale = tol_.primal * (1.0 + b_.head(m_).cwiseAbs().maxCoeff());
  for (int r = 0; r < m_; ++r) {
    const bool artificial = isArtificial(basis_[r]);
    if (xb_[r] < -scale || (artificial && xb_[r] > scale)) return solve();
    if (xb_[r] < 0.0 || artificial) xb_[r] = 0.0;
  }
  return finishPhaseTwo();
}

DenseSimplex::Status DenseSimplex::finishPhaseTwo() {
  Status st = iterate(Phase::Two);
  if (st == Status::Optimal) {
    if (!refactor()) return status_ = Status::IterationLimit;
    for (int r = 0; r < m_; ++r) {
      if (xb_[r] < 0.0 && xb_[r] > -tol_.primal) xb_[r] = 0.0;
    }
    computeDuals(Phase::Two);
  }
  return status_ = st;
}

void DenseSimplex::unboundedRay(Eigen::Ref<Eigen::VectorXd> ray) const {
  ray.setZero();
  if (status_ != Status::Unbounded || unbounded_column_ < 0) return;
  ray[unbounded_column_] = 1.0;
  for (int r = 0; r < m_; ++r) {
    if (!isArtificial(basis_[r])) ray[basis_[r]] = std::max(0.0, -u_[r]);
  }
}

double DenseSimplex::objective() const {
  double z = 0.0;
  for (int r = 0; r < m_; ++r) {
    if (!isArtificial(basis_[r])) z += c_[basis_[r]] * xb_[r];
  }
  return z;
}

double DenseSimplex::value(int j) const {
  const int r = position_[j];
  return r >= 0 ? xb_[r] : 0.0;
}

void DenseSimplex::solution(Eigen::Ref<Eigen::VectorXd> x) const {
  for (int j = 0; j < n_; ++j) x[j] = value(j);
}

double DenseSimplex::reducedCost(int j) const {
  if (position_[j] >= 0) return 0.0;
  return c_[j] - priceColumn(j);
}

double DenseSimplex::smallestBasicValue() const {
  double v = kInf;
  for (int r = 0; r < m_; ++r) v = std::min(v, isArtificial(basis_[r]) ? 0.0 : xb_[r]);
  return v;
}

double DenseSimplex::smallestNonbasicReducedCost() const {
  double v = kInf;
  for (int j = 0; j < n_; ++j) {
    if (position_[j] < 0) v = std::min(v, reducedCost(j));
  }
  return v;
}

std::string_view toString(DenseSimplex::Status status) noexcept {
  switch (status) {
    case DenseSimplex::Status::NotSolved:
      return "not_solved";
    case DenseSimplex::Status::Optimal:
      return "optimal";
    case DenseSimplex::Status::Infeasible:
      return "infeasible";
    case DenseSimplex::Status::Unbounded:
      return "unbounded";
    case DenseSimplex::Status::IterationLimit:
      return "iteration_limit";
    case DenseSimplex::Status::TooLarge:
      return "too_large";
  }
  return "unknown";
}

}  // namespace graspd::online
