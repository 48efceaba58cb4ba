// The Q polytope of the Q-distance: default simplex, validation, scaling.
#include "planner/q_set.hpp"

#include <cmath>

#include <Eigen/Householder>
#include <Eigen/SVD>

#include "planner_online/dense_simplex.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

QSet QSet::regularSimplex(double radius) {
  constexpr int kDim = 6;
  // Householder reflection H = I − 2vvᵀ/vᵀv that maps u = 1/√7 onto e_7.
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(kDim + 1, 1.0 / std::sqrt(kDim + 1.0));
  Eigen::VectorXd v = u;
  v[kDim] -= 1.0;
  const Eigen::MatrixXd h =
      Eigen::MatrixXd::Identity(kDim + 1, kDim + 1) - 2.0 * v * v.transpose() / v.squaredNorm();
  Matrix6X vertices(kDim, kDim + 1);
  for (int k = 0; k <= kDim; ++k) {
    Eigen::VectorXd p = -Eigen::VectorXd::Constant(kDim + 1, 1.0 / (kDim + 1));
    p[k] += 1.0;
    const Eigen::VectorXd rotated = h * p;  // last coordinate is 0: p ⟂ 1
    vertices.col(k) = radius * rotated.head(kDim).normalized();
  }
  return QSet(vertices);
}

QSet QSet::fromVertices(const Matrix6X& vertices, const std::string& field) {
  if (vertices.cols() < 7) {
    throw InvalidInput(
        field,
        "needs at least 7 vertices of 6 numbers to contain the origin in its interior, got " +
            std::to_string(vertices.cols()));
  }
  if (!vertices.allFinite()) throw InvalidInput(field, "vertices must be finite numbers");
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(vertices);
  const double smax = svd.singularValues()[0];
  const bool full_rank = smax > 0.0 && svd.singularValues()[5] > 1e-9 * smax;
  if (!full_rank || !(interiorCombinationMargin(vertices) > 1e-12)) {
    throw InvalidInput(field,
                       "the origin must lie in the interior of the convex hull of the vertices");
  }
  return QSet(vertices);
}

QSet QSet::scaled(double s) const {
  return QSet(vertices_ * s);
}

double interiorCombinationMargin(const Matrix6X& points) {
  // α_k = t + β_k with β, t ≥ 0:  Σ β_k q_k + t Σ q_k = 0,  Σ β_k + K t = 1;  minimise −t.
  const int k = static_cast<int>(points.cols());
  Eigen::MatrixXd a(7, k + 1);
  a.topLeftCorner(6, k) = points;
  a.col(k).head(6) = points.rowwise().sum();
  a.row(6).head(k).setOnes();
  a(6, k) = k;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
  b[6] = 1.0;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k + 1);
  c[k] = -1.0;
  DenseSimplex lp(7, k + 1);
  lp.setProblem(a, b, c);
  if (lp.solve() != DenseSimplex::Status::Optimal) return -1.0;
  return lp.value(k);
}

}  // namespace graspd::planner
