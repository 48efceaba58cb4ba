// GLPK adapter for GeneralLp.
#include "planner/glpk_lp.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <glpk.h>

namespace graspd::planner {

namespace {

int boundType(double lower, double upper) {
  const bool has_lo = std::isfinite(lower);
  const bool has_up = std::isfinite(upper);
  if (has_lo && has_up) return lower == upper ? GLP_FX : GLP_DB;
  if (has_lo) return GLP_LO;
  if (has_up) return GLP_UP;
  return GLP_FR;
}

double finiteOr0(double v) {
  return std::isfinite(v) ? v : 0.0;
}

struct ProblemDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

}  // namespace

GeneralLp GeneralLp::zeros(int rows, int cols) {
  GeneralLp lp;
  lp.a = Eigen::MatrixXd::Zero(rows, cols);
  lp.row_lower = Eigen::VectorXd::Zero(rows);
  lp.row_upper = Eigen::VectorXd::Zero(rows);
  lp.col_lower = Eigen::VectorXd::Zero(cols);
  lp.col_upper = Eigen::VectorXd::Constant(cols, std::numeric_limits<double>::infinity());
  lp.cost = Eigen::VectorXd::Zero(cols);
  return lp;
}

GeneralLpSolution solveWithGlpk(const GeneralLp& lp) {
  const int m = static_cast<int>(lp.a.rows());
  const int n = static_cast<int>(lp.a.cols());
  glp_term_out(GLP_OFF);  // GLPK prints progress to stdout unless told not to
  std::unique_ptr<glp_prob, ProblemDeleter> prob(glp_create_prob());
  glp_set_obj_dir(prob.get(), lp.maximize ? GLP_MAX : GLP_MIN);
  if (m > 0) glp_add_rows(prob.get(), m);
  if (n > 0) glp_add_cols(prob.get(), n);
  for (int i = 0; i < m; ++i) {
    glp_set_row_bnds(prob.get(), i + 1, boundType(lp.row_lower[i], lp.row_upper[i]),
                     finiteOr0(lp.row_lower[i]), finiteOr0(lp.row_upper[i]));
  }
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(prob.get(), j + 1, boundType(lp.col_lower[j], lp.col_upper[j]),
                     finiteOr0(lp.col_lower[j]), finiteOr0(lp.col_upper[j]));
    glp_set_obj_coef(prob.get(), j + 1, lp.cost[j]);
  }
  // GLPK's triplet arrays are 1-based.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  // Round-off residue (1e-17 next to 1) is dropped: GLPK's scaling would otherwise blow it up
  // into a badly conditioned problem and return "optimal" points that violate the rows.
  const double negligible = 1e-14 * (lp.a.size() > 0 ? lp.a.cwiseAbs().maxCoeff() : 0.0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      if (std::abs(lp.a(i, j)) <= negligible) continue;
      ia.push_back(i + 1);
      ja.push_back(j + 1);
      ar.push_back(lp.a(i, j));
    }
  }
  glp_load_matrix(prob.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_smcp params;
  glp_init_smcp(&params);
  params.msg_lev = GLP_MSG_OFF;
  params.presolve = GLP_OFF;
  GeneralLpSolution out;
  glp_scale_prob(prob.get(), GLP_SF_AUTO);
  glp_std_basis(prob.get());
  if (glp_simplex(prob.get(), &params) != 0) return out;
  switch (glp_get_status(prob.get())) {
    case GLP_OPT:
      out.status = GeneralLpSolution::Status::Optimal;
      break;
    case GLP_NOFEAS:
      out.status = GeneralLpSolution::Status::Infeasible;
      break;
    case GLP_UNBND:
      out.status = GeneralLpSolution::Status::Unbounded;
      break;
    default:
      out.status = GeneralLpSolution::Status::Failed;
      break;
  }
  // GLPK reports a primal-infeasible problem through the primal status as well.
  if (glp_get_prim_stat(prob.get()) == GLP_NOFEAS)
    out.status = GeneralLpSolution::Status::Infeasible;
  if (out.status != GeneralLpSolution::Status::Optimal) return out;
  out.objective = glp_get_obj_val(prob.get());
  out.x.resize(n);
  for (int j = 0; j < n; ++j) out.x[j] = glp_get_col_prim(prob.get(), j + 1);
  // Trust but verify: an "optimal" point must satisfy the rows it was given.
  const Eigen::VectorXd ax = lp.a * out.x;
  for (int i = 0; i < m; ++i) {
    const double slack = 1e-7 * (1.0 + std::abs(ax[i]));
    if (ax[i] < lp.row_lower[i] - slack || ax[i] > lp.row_upper[i] + slack) {
      out.status = GeneralLpSolution::Status::Failed;
      return out;
    }
  }
  out.row_duals.resize(m);
  for (int i = 0; i < m; ++i) out.row_duals[i] = glp_get_row_dual(prob.get(), i + 1);
  return out;
}

std::string_view toString(GeneralLpSolution::Status status) noexcept {
  switch (status) {
    case GeneralLpSolution::Status::Optimal:
      return "optimal";
    case GeneralLpSolution::Status::Infeasible:
      return "infeasible";
    case GeneralLpSolution::Status::Unbounded:
      return "unbounded";
    case GeneralLpSolution::Status::Failed:
      return "failed";
  }
  return "unknown";
}

}  // namespace graspd::planner
