// QSet: the convex polytope Q that defines the Q-norm ‖·‖_Q of the Q-distance (seed §3.1).
//
// Q is given by its K vertices q_k in wrench space (6-D, same units as the primitive wrenches:
// force rows in N-equivalents, torque rows divided by the torque scale ρ). The origin must lie
// in the interior of co(Q), or ‖·‖_Q is not a gauge. For a task, Q is the task wrench set
// (seed §7.1.1); otherwise the default is the regular simplex below.
#pragma once

#include <string>

#include "planner/online_types.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

class QSet {
 public:
  // The default Q: the regular 6-simplex centred on the origin with circumradius `radius`
  // (inradius radius/6), 7 vertices. Vertex k is the unit vector of e_k − (1/7)·1 ∈ ℝ⁷
  // expressed in the orthonormal basis of 1⊥ given by the Householder reflection that maps
  // 1/√7 to e_7; the choice only fixes the simplex's orientation.
  static QSet regularSimplex(double radius = 1.0);
  // Validates and wraps user vertices: finite, and the origin strictly inside co(Q).
  // Throws InvalidInput naming `field`.
  static QSet fromVertices(const Matrix6X& vertices, const std::string& field = "q_set");

  const Matrix6X& vertices() const { return vertices_; }
  int size() const { return static_cast<int>(vertices_.cols()); }
  // s·Q; ‖a‖_{sQ} = ‖a‖_Q / s, so every Q-distance scales by 1/s.
  QSet scaled(double s) const;

 private:
  explicit QSet(Matrix6X vertices) : vertices_(std::move(vertices)) {}
  Matrix6X vertices_;
};

// Largest t such that 0 = Σ α_k v_k with Σ α_k = 1 and every α_k ≥ t; t > 0 exactly when the
// origin lies in the relative interior of co(points). Returns −1 if 0 ∉ co(points).
double interiorCombinationMargin(const Matrix6X& points);

}  // namespace graspd::planner
