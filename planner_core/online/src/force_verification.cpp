// Exact-cone verification of robust forces.
#include "planner_online/force_verification.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>
#include <Eigen/SVD>

namespace graspd::online {

Eigen::VectorXd marginCoefficients(const RobustForceProblem& p) {
  const int nc = static_cast<int>(p.contacts.size());
  const Eigen::MatrixXd pinv =
      forceGraspMatrix(p).completeOrthogonalDecomposition().pseudoInverse();
  Eigen::VectorXd kappa(nc);
  for (int i = 0; i < nc; ++i) {
    kappa[i] = Eigen::JacobiSVD<Eigen::Matrix3d>(pinv.block<3, 3>(3 * i, 3)).singularValues()[0] *
               p.contact_uncertainty * std::sqrt(1.0 + p.friction * p.friction);
  }
  return kappa;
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
  const Eigen::VectorXd kappa = marginCoefficients(p);
  // One internal force for the whole set: f_l + G⁺ w_l must be the same for every l.
  const Eigen::MatrixXd pinv =
      forceGraspMatrix(p).completeOrthogonalDecomposition().pseudoInverse();
  Eigen::VectorXd first_internal;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  for (std::size_t l = 0; l < result.per_wrench.size(); ++l) {
    const WrenchForces& w = result.per_wrench[l];
    Vector6 net = p.wrenches.col(static_cast<Eigen::Index>(l));
    double sum_fn = 0.0;
    for (std::size_t i = 0; i < p.contacts.size(); ++i)
      sum_fn += p.contacts[i].normal.dot(w.forces.col(i));
    for (std::size_t i = 0; i < p.contacts.size(); ++i) {
      const FingerContact& c = p.contacts[i];
      const Vector3 f = w.forces.col(static_cast<Eigen::Index>(i));
      net.head<3>() += f;
      net.tail<3>() += (c.position - p.center_of_mass).cross(f);
      const double fn = c.normal.dot(f);
      const double ft = (f - fn * c.normal).norm();
      const double force_margin = kappa[i] * sum_fn;
      v.worst_cone_violation = std::max(v.worst_cone_violation, ft - mu * (fn - force_margin));
      const Eigen::VectorXd tau = c.jacobian.transpose() * f;
      for (Eigen::Index k = 0; k < tau.size(); ++k) {
        const double torque_margin =
            sqrt_mu * p.contact_uncertainty * fn + c.jacobian.col(k).norm() * force_margin;
        v.worst_torque_violation = std::max(v.worst_torque_violation,
                                            std::abs(tau[k]) + torque_margin - c.torque_limits[k]);
      }
    }
    v.worst_equilibrium_residual = std::max(v.worst_equilibrium_residual, net.norm());
    const Eigen::VectorXd stacked =
        Eigen::Map<const Eigen::VectorXd>(w.forces.data(), w.forces.size());
    const Eigen::VectorXd internal = stacked + pinv * p.wrenches.col(static_cast<Eigen::Index>(l));
    if (l == 0) first_internal = internal;
    v.worst_internal_force_spread =
        std::max(v.worst_internal_force_spread, (internal - first_internal).norm());
  }
  return v;
}

}  // namespace graspd::online
