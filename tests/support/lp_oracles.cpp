// GLPK-based and brute-force oracles.
#include "support/lp_oracles.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "planner/glpk_lp.hpp"

namespace graspd::testing {

using namespace graspd::planner;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double glpkRayShoot(const Matrix6X& w, const Vector6& u) {
  const int n = static_cast<int>(w.cols());
  GeneralLp lp = GeneralLp::zeros(7, n + 1);
  lp.a.topLeftCorner(6, n) = w;
  lp.a.row(6).head(n).setOnes();
  lp.row_lower[6] = lp.row_upper[6] = 1.0;
  lp.a.block(0, n, 6, 1) = -u;
  lp.cost[n] = 1.0;
  lp.maximize = true;
  const GeneralLpSolution s = solveWithGlpk(lp);
  return s.status == GeneralLpSolution::Status::Optimal ? s.objective : -1.0;
}

double bruteForceEpsilon(const Matrix6X& w) {
  const int n = static_cast<int>(w.cols());
  double best = kInf;
  bool any = false;
  std::vector<int> idx = {0, 1, 2, 3, 4, 5};
  while (true) {
    // Hyperplane through the 6 points: normal ⟂ (w_i − w_0).
    Eigen::Matrix<double, 5, 6> diffs;
    for (int r = 0; r < 5; ++r) diffs.row(r) = (w.col(idx[r + 1]) - w.col(idx[0])).transpose();
    const Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>> lu(diffs);
    if (lu.rank() == 5) {
      Vector6 normal = lu.kernel().col(0).normalized();
      double offset = normal.dot(w.col(idx[0]));
      if (offset < 0) {
        normal = -normal;
        offset = -offset;
      }
      const Eigen::VectorXd heights = normal.transpose() * w;
      const double above = (heights.array() - offset).maxCoeff();
      const double below = (heights.array() - offset).minCoeff();
      // Supporting plane with every point on one side; origin on the inner side when the
      // points are below (offset ≥ 0 chosen above).
      if (above <= 1e-9) {
        best = std::min(best, offset);
        any = true;
      } else if (below >= -1e-9) {
        best = std::min(best, -offset);  // origin outside this facet
        any = true;
      }
    }
    int i = 5;
    while (i >= 0 && idx[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++idx[i];
    for (int j = i + 1; j < 6; ++j) idx[j] = idx[j - 1] + 1;
  }
  return any ? best : 0.0;
}

double glpkMinNormalForceHalfSpace(const std::vector<Contact>& contacts, double mu, int edges,
                                   const Vector3& center, const Vector6& external) {
  const int nc = static_cast<int>(contacts.size());
  GeneralLp lp = GeneralLp::zeros(6 + edges * nc, 3 * nc);
  lp.col_lower.setConstant(-kInf);
  const Eigen::MatrixX3d faces = FrictionCone::faceInequalities(mu, edges);
  for (int i = 0; i < nc; ++i) {
    const Matrix3 r = ContactFrame::fromNormal(contacts[i].normal).rotation();
    lp.a.block(0, 3 * i, 3, 3) = r;
    lp.a.block(3, 3 * i, 3, 3) = crossMatrix(contacts[i].position - center) * r;
    lp.a.block(6 + edges * i, 3 * i, edges, 3) = faces;
    lp.row_lower.segment(6 + edges * i, edges).setZero();
    lp.row_upper.segment(6 + edges * i, edges).setConstant(kInf);
    lp.cost[3 * i] = 1.0;
  }
  lp.row_lower.head<6>() = -external;
  lp.row_upper.head<6>() = -external;
  const GeneralLpSolution s = solveWithGlpk(lp);
  return s.status == GeneralLpSolution::Status::Optimal ? s.objective : -1.0;
}

}  // namespace graspd::testing
