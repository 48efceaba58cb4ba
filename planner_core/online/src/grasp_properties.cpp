// Ranks, null spaces, grasp classification and control conditions.
#include "planner_online/grasp_properties.hpp"

#include <Eigen/SVD>

namespace graspd::online {

namespace {

int rankOf(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd) {
  const auto& s = svd.singularValues();
  if (s.size() == 0 || s[0] == 0.0) return 0;
  int r = 0;
  while (r < s.size() && s[r] > kRankTolerance * s[0]) ++r;
  return r;
}

}  // namespace

int numericalRank(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return 0;
  return rankOf(Eigen::JacobiSVD<Eigen::MatrixXd>(a));
}

Eigen::MatrixXd nullSpaceBasis(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return Eigen::MatrixXd::Identity(a.cols(), a.cols());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const int r = rankOf(svd);
  return svd.matrixV().rightCols(a.cols() - r);
}

GraspClassification classifyGrasp(const Eigen::MatrixXd& g, const Eigen::MatrixXd& j) {
  GraspClassification c;
  c.null_j = static_cast<int>(j.cols()) - numericalRank(j);
  c.null_gt = static_cast<int>(g.rows()) - numericalRank(g);
  c.null_g = static_cast<int>(g.cols()) - numericalRank(g);
  return c;
}

ControlConditions controlConditions(const Eigen::MatrixXd& g, const Eigen::MatrixXd& j) {
  ControlConditions c;
  c.rank_g = numericalRank(g);
  c.rank_gj = numericalRank(g * j);
  // dim(N(G) ∩ N(Jᵀ)) = l − rank([G; Jᵀ]).
  Eigen::MatrixXd stacked(g.rows() + j.cols(), g.cols());
  stacked << g, j.transpose();
  c.null_g_cap_null_jt = static_cast<int>(g.cols()) - numericalRank(stacked);
  return c;
}

}  // namespace graspd::online
