// GeneralLp: a general linear program solved with GLPK's simplex.
//
//     minimise (or maximise) cᵀx
//     subject to  row_lower ≤ A x ≤ row_upper,   col_lower ≤ x ≤ col_upper
//
// (±infinity in a bound means none). The planner's general LP backend: used where a problem is
// not in standard form or is not on a hot path, and as the independent oracle for
// DenseSimplex in tests and benchmarks. Allocates; not for the control loop. Dimensionless.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "planner/online_types.hpp"

namespace graspd::planner {

struct GeneralLp {
  Eigen::MatrixXd a;
  Eigen::VectorXd row_lower, row_upper;
  Eigen::VectorXd col_lower, col_upper;
  Eigen::VectorXd cost;
  bool maximize = false;

  // A problem with `rows` × `cols` zeros, rows fixed at 0, columns ≥ 0, zero cost.
  static GeneralLp zeros(int rows, int cols);
};

struct GeneralLpSolution {
  enum class Status { Optimal, Infeasible, Unbounded, Failed };
  Status status = Status::Failed;
  double objective = 0.0;
  Eigen::VectorXd x;          // primal values
  Eigen::VectorXd row_duals;  // GLPK's row multipliers
};

std::string_view toString(GeneralLpSolution::Status status) noexcept;  // optimal, …

GeneralLpSolution solveWithGlpk(const GeneralLp& lp);

}  // namespace graspd::planner
