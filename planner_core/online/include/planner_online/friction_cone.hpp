// The linearised Coulomb friction cone (seed §2.3.1, §3.1.2).
//
// Edge j of n_g (j = 0 … n_g−1) is
//     s_j = n̂ + μ (cos θ_j t̂ + sin θ_j ô),   θ_j = 2πj / n_g,
// an inscribed pyramid of the circular cone ‖f_t‖ ≤ μ f_n. Edges are in the global frame {N}
// and dimensionless (they are force directions).
//
// Edge normalisation:
//   UnitNormal (default): n̂·s_j = 1, so a convex combination of edges carries unit normal force
//       and co(W) is the set of wrenches with Σ f_n = 1; this is the normalisation under which
//       the seed reads |d_Q⁻| as "the largest wrench in the worst direction with Σ f_n ≤ 1"
//       (§3.1.3).
//   UnitLength: ‖s_j‖ = 1 (Ferrari–Canny's convention); each edge carries f_n = 1/√(1+μ²).
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Core>

#include "planner_online/contact.hpp"

namespace graspd::online {

enum class EdgeNormalization { UnitNormal, UnitLength };

std::string_view toString(EdgeNormalization normalization);
// Parses "unit_normal" or "unit_length"; throws InvalidInput naming `field`.
EdgeNormalization parseEdgeNormalization(std::string_view text, const std::string& field);

// Throws InvalidInput unless μ is finite and > 0.
void validateFriction(double mu, const std::string& field);
// Throws InvalidInput unless n_g ≥ 3.
void validateConeEdges(int edges, const std::string& field);

// The friction coefficient that still holds when the contact normal may tilt by up to `tilt`
// (rad, ≥ 0) from the nominal one: the cone of half-angle atan μ − tilt, μ′ = tan(atan μ − tilt)
// (seed eq. 7.14, and the normal uncertainty of the ICRs, §4.2.3). Once the tilt reaches the
// friction angle no cone is left and the answer is 0 — the printed tan would wrap round and
// come back positive past π/2 + atan μ, claiming friction the contact does not have.
double frictionUnderNormalTilt(double mu, double tilt);

class FrictionCone {
 public:
  // `mu` > 0 and `edges` ≥ 3 (validate user input first).
  FrictionCone(const ContactFrame& frame, double mu, int edges,
               EdgeNormalization normalization = EdgeNormalization::UnitNormal);

  int edgeCount() const { return static_cast<int>(edges_.cols()); }
  // 3 × n_g, column j is s_j in {N}.
  const Eigen::Matrix3Xd& edges() const { return edges_; }
  // n̂·s_j, the same for every edge: 1 (UnitNormal) or 1/√(1+μ²) (UnitLength).
  double edgeNormalForce() const { return edge_normal_force_; }

  // The pyramid as half-spaces in contact-frame components f = (f_n, f_t, f_o): row j is
  // a_j = (μ cos(π/n_g), −cos φ_j, −sin φ_j), φ_j = (2j+1)π/n_g, and f is inside iff a_j·f ≥ 0
  // for every j (face j spans edges j and j+1). An independent description of the same cone,
  // used by the rank-plus-LP force-closure test.
  static Eigen::MatrixX3d faceInequalities(double mu, int edges);

 private:
  Eigen::Matrix3Xd edges_;
  double edge_normal_force_;
};

}  // namespace graspd::online
