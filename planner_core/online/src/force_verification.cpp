// Exact-cone verification of robust forces.
#include "planner_online/force_verification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

namespace graspd::online {

namespace {

// G⁺ = V Σ⁺ Uᵀ from a thin SVD of G, singular values below 1e-9 σ_max dropped: another route
// than the optimiser's complete orthogonal decomposition of Gᵀ.
Eigen::MatrixXd pseudoInverse(const RobustForceProblem& p) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(forceGraspMatrix(p),
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd inverse = svd.singularValues();
  for (Eigen::Index k = 0; k < inverse.size(); ++k)
    inverse[k] = inverse[k] > 1e-9 * svd.singularValues()[0] ? 1.0 / inverse[k] : 0.0;
  return svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose();
}

Eigen::VectorXd marginCoefficients(const RobustForceProblem& p, const Eigen::MatrixXd& pinv) {
  const int nc = static_cast<int>(p.contacts.size());
  Eigen::VectorXd kappa(nc);
  for (int i = 0; i < nc; ++i) {
    kappa[i] = Eigen::JacobiSVD<Eigen::Matrix3d>(pinv.block<3, 3>(3 * i, 3)).singularValues()[0] *
               p.contact_uncertainty * std::sqrt(1.0 + p.friction * p.friction);
  }
  return kappa;
}

}  // namespace

Eigen::VectorXd marginCoefficients(const RobustForceProblem& p) {
  return marginCoefficients(p, pseudoInverse(p));
}

ForceVerification verifyForces(const RobustForceProblem& p, const RobustForceResult& result) {
  ForceVerification v;
  // μ′ from the problem, not from the result: θ_max is the largest turn of the normal over a
  // chord δp on the radius r (2 asin(δp / 2r)), and the cone that survives it has half-angle
  // atan μ − θ_max.
  const double chord = p.contact_uncertainty / (2.0 * p.curvature_radius);
  const double theta = p.contact_uncertainty > 0.0 ? 2.0 * std::asin(std::min(1.0, chord)) : 0.0;
  const double mu = std::max(0.0, std::tan(std::max(0.0, std::atan(p.friction) - theta)));
  v.reduced_friction = mu;
  const Eigen::MatrixXd pinv = pseudoInverse(p);
  const Eigen::VectorXd kappa = marginCoefficients(p, pinv);
  const Eigen::Index nc = static_cast<Eigen::Index>(p.contacts.size());
  if (result.contact_forces.rows() != 3 * nc || result.contact_forces.cols() != p.wrenches.cols()) {
    // An answer without forces for every wrench leaves the missing ones unbalanced.
    v.worst_equilibrium_residual = std::numeric_limits<double>::infinity();
    return v;
  }
  // One internal force for the whole set: f_l + G⁺ w_l must be the same for every l.
  const Eigen::MatrixXd internal = result.contact_forces + pinv * p.wrenches;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  for (Eigen::Index l = 0; l < result.contact_forces.cols(); ++l) {
    const auto forces = result.contact_forces.col(l);
    Vector6 net = p.wrenches.col(l);
    double sum_fn = 0.0;
    for (Eigen::Index i = 0; i < nc; ++i)
      sum_fn += p.contacts[i].normal.dot(forces.segment<3>(3 * i));
    for (Eigen::Index i = 0; i < nc; ++i) {
      const FingerContact& c = p.contacts[i];
      const Vector3 f = forces.segment<3>(3 * i);
      net.head<3>() += f;
      net.tail<3>() += (c.position - p.center_of_mass).cross(f);
      const double fn = c.normal.dot(f);
      const double ft = (f - fn * c.normal).norm();
      const double force_margin = kappa[i] * sum_fn;
      v.worst_cone_violation = std::max(v.worst_cone_violation, ft - mu * (fn - force_margin));
      for (Eigen::Index k = 0; k < c.jacobian.cols(); ++k) {
        const double tau = c.jacobian.col(k).dot(f);
        const double torque_margin =
            sqrt_mu * p.contact_uncertainty * fn + c.jacobian.col(k).norm() * force_margin;
        v.worst_torque_violation =
            std::max(v.worst_torque_violation, std::abs(tau) + torque_margin - c.torque_limits[k]);
      }
    }
    v.worst_equilibrium_residual = std::max(v.worst_equilibrium_residual, net.norm());
    v.worst_internal_force_spread =
        std::max(v.worst_internal_force_spread, (internal.col(l) - internal.col(0)).norm());
  }
  return v;
}

}  // namespace graspd::online
