// Polishing iterates onto the surface and checking them; see surface_polish.hpp.
#include "surface_polish.hpp"

namespace graspd::planner {

void polishOntoSurface(PostureProblem& problem, Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper, const SurfacePolish& settings) {
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  for (int it = 0; it < settings.max_iterations; ++it) {
    problem.surfaceResiduals(x, r, &jac);
    if (r.cwiseAbs().maxCoeff() < settings.tolerance) return;
    for (int k = 0; k < x.size(); ++k)
      if (x[k] <= lower[k] || x[k] >= upper[k]) jac.col(k).setZero();
    const Eigen::MatrixXd jjt = jac * jac.transpose();
    const Eigen::VectorXd step = jac.transpose() * jjt.ldlt().solve(r);
    if (!step.allFinite() || step.norm() > settings.max_step) return;
    x = (x - step).cwiseMax(lower).cwiseMin(upper);
  }
}

bool meetsConstraints(PostureProblem& problem, const Eigen::VectorXd& x, bool force_closure,
                      double slack) {
  Eigen::VectorXd r;
  problem.surfaceResiduals(x, r, nullptr);
  if (r.cwiseAbs().maxCoeff() > slack) return false;
  problem.abductionResiduals(x, r, nullptr);
  if (r.size() && r.maxCoeff() > slack) return false;
  problem.penetrationResiduals(x, r, nullptr);
  if (r.size() && r.maxCoeff() > slack) return false;
  return !force_closure ||
         problem.qDistance(x, nullptr) <= -problem.settings().force_closure_margin + slack;
}

}  // namespace graspd::planner
