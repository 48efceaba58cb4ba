// Subspaces of G and J and what they say about a grasp (seed §2.5).
//
// Numerical rank and null-space bases come from the SVD with the threshold
// σ > kRankTolerance · σ_max. Pass G with commensurate rows (scaleTorqueRows) when its
// conditioning matters; ranks and null spaces do not depend on that scaling.
#pragma once

#include <Eigen/Core>

namespace graspd::online {

inline constexpr double kRankTolerance = 1e-9;

int numericalRank(const Eigen::MatrixXd& a);
// Orthonormal basis of N(a) as columns (cols(a) × dim N(a)).
Eigen::MatrixXd nullSpaceBasis(const Eigen::MatrixXd& a);

// Seed §2.5.1: redundant ⇔ N(J) ≠ 0, indeterminate ⇔ N(Gᵀ) ≠ 0, graspable ⇔ N(G) ≠ 0.
struct GraspClassification {
  int null_j = 0;   // dim N(J): internal hand velocities
  int null_gt = 0;  // dim N(Gᵀ): internal object twists
  int null_g = 0;   // dim N(G): internal object forces
  bool redundant() const { return null_j > 0; }
  bool indeterminate() const { return null_gt > 0; }
  bool graspable() const { return null_g > 0; }
};

// `g` is 6 × l, `j` is l × n_q.
GraspClassification classifyGrasp(const Eigen::MatrixXd& g, const Eigen::MatrixXd& j);

// Seed §2.5.2.
struct ControlConditions {
  int rank_g = 0;
  int rank_gj = 0;
  int null_g_cap_null_jt = 0;  // dim(N(G) ∩ N(Jᵀ))
  // rank(GJ) = rank(G) = 6: every object twist and wrench can be produced by the joints.
  bool controlsObjectMotion() const { return rank_g == 6 && rank_gj == 6; }
  // N(G) ∩ N(Jᵀ) = 0: every internal force is controllable by joint actions.
  bool controlsInternalForces() const { return null_g_cap_null_jt == 0; }
};

ControlConditions controlConditions(const Eigen::MatrixXd& g, const Eigen::MatrixXd& j);

}  // namespace graspd::online
