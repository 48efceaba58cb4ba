// The (1+1) evolution strategy of stage 2; see margin_search.hpp.
#include "margin_search.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "surface_polish.hpp"

namespace graspd::planner {

SolverStatus MarginSearch::raise(Eigen::VectorXd& x, double target, int steps,
                                 std::uint64_t rng_seed, int& evaluations) const {
  const MarginSearchSettings& es = settings.margin_search;
  std::mt19937_64 rng(rng_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int nv = problem.variableCount(), w = problem.posture().wristIndex();
  Eigen::VectorXd scale = Eigen::VectorXd::Constant(nv, es.joint_scale);
  scale.segment<3>(w).setConstant(es.wrist_scale);
  scale.segment<3>(w + 3).setConstant(es.rotation_scale);
  double best = problem.deviatedMargin(x, nullptr), sigma = es.initial_sigma;
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  for (int it = 0; it < steps && best < target && !cancel.cancelled(); ++it) {
    ++evaluations;
    Eigen::VectorXd step(nv);
    for (int k = 0; k < nv; ++k) step[k] = sigma * scale[k] * normal(rng);
    problem.surfaceResiduals(x, r, &jac);
    step -= jac.transpose() * (jac * jac.transpose()).ldlt().solve(jac * step);
    Eigen::VectorXd y = (x + step).cwiseMax(lower).cwiseMin(upper);
    polishOntoSurface(problem, y, lower, upper, settings.polish);
    const double m = meetsConstraints(problem, y, true, settings.acceptance.constraint_slack)
                         ? problem.deviatedMargin(y, nullptr)
                         : -HUGE_VAL;
    if (m > best) {
      best = m;
      x = y;
      sigma = std::min(es.max_sigma, sigma * es.sigma_growth);
    } else {
      sigma = std::max(es.min_sigma, sigma * es.sigma_shrink);
    }
  }
  return best >= target ? SolverStatus::TargetReached : SolverStatus::MarginSearchExhausted;
}

}  // namespace graspd::planner
