// Robust internal-force LP; see force_optimizer.hpp for the formulation.
#include "planner_online/force_optimizer.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/SVD>

#include "planner_online/contact.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/grasp_properties.hpp"

namespace graspd::online {

double normalTiltBound(double contact_uncertainty, double curvature_radius) {
  if (contact_uncertainty <= 0.0) return 0.0;
  // A chord of length δp on a circle of radius r turns the normal by 2 asin(δp / 2r); a chord
  // of the diameter or longer can reach the opposite side: any normal, θ = π.
  const double half_chord = contact_uncertainty / (2.0 * curvature_radius);
  return half_chord >= 1.0 ? std::numbers::pi : 2.0 * std::asin(half_chord);
}

double reducedFriction(double mu, double contact_uncertainty, double curvature_radius) {
  return frictionUnderNormalTilt(mu, normalTiltBound(contact_uncertainty, curvature_radius));
}

namespace {

// The LP rows in contact-force space: coefficient g (3n_c) and bound h of g·f ≥ h, plus which
// constraint it is. The margins are folded into g (they are linear in the normal forces).
struct ForceRows {
  Eigen::MatrixXd g;  // R × 3n_c
  Eigen::VectorXd h;  // R
  std::vector<ForceConstraint> id;
};

struct Decomposition {
  int rank = 0;
  Eigen::MatrixXd pinv;        // G⁺, 3n_c × 6
  Eigen::MatrixXd null_space;  // E, 3n_c × (3n_c − rank)
  Eigen::VectorXd kappa;       // κ_i per contact (7.15 without Σ f_n)
};

Decomposition decompose(const RobustForceProblem& p, const Eigen::MatrixXd& g) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  Decomposition d;
  while (d.rank < s.size() && s[d.rank] > kRankTolerance * s[0]) ++d.rank;
  const int n = static_cast<int>(g.cols());
  d.pinv = svd.matrixV().leftCols(d.rank) * s.head(d.rank).cwiseInverse().asDiagonal() *
           svd.matrixU().leftCols(d.rank).transpose();
  d.null_space = svd.matrixV().rightCols(n - d.rank);
  const int nc = n / 3;
  d.kappa.resize(nc);
  const double scale = p.contact_uncertainty * std::sqrt(1.0 + p.friction * p.friction);
  for (int i = 0; i < nc; ++i) {
    const Eigen::Matrix3d block = d.pinv.block<3, 3>(3 * i, 3);  // Ξ_i G⁺ [0; I]
    d.kappa[i] = Eigen::JacobiSVD<Eigen::Matrix3d>(block).singularValues()[0] * scale;
  }
  return d;
}

ForceRows buildRows(const RobustForceProblem& p, double mu_reduced, const Decomposition& d) {
  const int nc = static_cast<int>(p.contacts.size());
  const int n = 3 * nc;
  int rows = 0;
  for (const FingerContact& c : p.contacts)
    rows += p.cone_edges + 2 * static_cast<int>(c.jacobian.cols());
  ForceRows out{Eigen::MatrixXd::Zero(rows, n), Eigen::VectorXd::Zero(rows), {}};
  out.id.reserve(rows);
  Eigen::VectorXd normals(n);  // Σ_k f_n,k = normalsᵀ f
  for (int i = 0; i < nc; ++i) normals.segment<3>(3 * i) = p.contacts[i].normal;
  const double dp = p.contact_uncertainty;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  const Eigen::MatrixX3d faces = FrictionCone::faceInequalities(mu_reduced, p.cone_edges);

  int r = 0;
  for (int i = 0; i < nc; ++i) {
    const FingerContact& c = p.contacts[i];
    const Matrix3 rot = ContactFrame::fromNormal(c.normal).rotation();
    for (int j = 0; j < p.cone_edges; ++j) {
      // a_j·Rᵀ(f_i − n_i m_i) ≥ 0 with m_i = κ_i normalsᵀf and a_j·Rᵀn_i = a_j(0).
      const Vector3 gj = rot * faces.row(j).transpose();
      out.g.row(r) = -faces(j, 0) * d.kappa[i] * normals.transpose();
      out.g.block<1, 3>(r, 3 * i) += gj.transpose();
      out.id.push_back({ForceConstraint::Kind::Friction, i, j, 0});
      ++r;
    }
    for (int k = 0; k < c.jacobian.cols(); ++k) {
      // ±J_kᵀ f_i + √(1+μ²) δp n_iᵀ f_i + ‖J_k‖ κ_i normalsᵀ f ≤ τ_max  (as −(…) ≥ −τ_max).
      const Vector3 jk = c.jacobian.col(k);
      for (const double sign : {1.0, -1.0}) {
        out.g.row(r) = -jk.norm() * d.kappa[i] * normals.transpose();
        out.g.block<1, 3>(r, 3 * i) -= (sign * jk + sqrt_mu * dp * c.normal).transpose();
        out.h[r] = -c.torque_limits[k];
        out.id.push_back(
            {sign > 0 ? ForceConstraint::Kind::TorqueUpper : ForceConstraint::Kind::TorqueLower, i,
             k, 0});
        ++r;
      }
    }
  }
  return out;
}

WrenchForces forcesFor(const RobustForceProblem& p, const Decomposition& d,
                       const Eigen::VectorXd& f) {
  const int nc = static_cast<int>(p.contacts.size());
  const double dp = p.contact_uncertainty;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  WrenchForces w;
  w.forces = Eigen::Map<const Matrix3X>(f.data(), 3, nc);
  for (int i = 0; i < nc; ++i) w.sum_normal_force += p.contacts[i].normal.dot(w.forces.col(i));
  w.force_margins = d.kappa * w.sum_normal_force;
  for (int i = 0; i < nc; ++i) {
    const FingerContact& c = p.contacts[i];
    w.torques.push_back(c.jacobian.transpose() * w.forces.col(i));
    const double fn = c.normal.dot(w.forces.col(i));
    Eigen::VectorXd margin(c.jacobian.cols());
    for (int k = 0; k < c.jacobian.cols(); ++k) {
      margin[k] = sqrt_mu * dp * fn + c.jacobian.col(k).norm() * w.force_margins[i];
    }
    w.torque_margins.push_back(margin);
  }
  return w;
}

// Everything solve() needs beyond the LP itself.
struct Formulation {
  RobustForceResult::Status status = RobustForceResult::Status::Feasible;
  std::string reason;
  Decomposition d;
  Eigen::MatrixXd particular;  // −G⁺ w_l, 3n_c × L
  RobustForceLp lp;
};

Formulation formulate(const RobustForceProblem& p, double mu_reduced) {
  Formulation out;
  const Eigen::MatrixXd g = forceGraspMatrix(p);
  out.d = decompose(p, g);
  const int nc = static_cast<int>(p.contacts.size());
  const int L = static_cast<int>(p.wrenches.cols());
  out.particular = -out.d.pinv * p.wrenches;

  // Each wrench must be balanced by contact forces at all (rank G < 6 leaves some unbalanced).
  const double wrench_scale = 1.0 + p.wrenches.cwiseAbs().maxCoeff();
  for (int l = 0; l < L; ++l) {
    if ((g * out.particular.col(l) + p.wrenches.col(l)).norm() > 1e-9 * wrench_scale) {
      out.status = RobustForceResult::Status::CannotBalance;
      out.reason =
          "wrench " + std::to_string(l) +
          " cannot be balanced by any contact forces (rank G = " + std::to_string(out.d.rank) +
          " < 6)";
      return out;
    }
  }

  ForceRows rows = buildRows(p, mu_reduced, out.d);
  const int R = static_cast<int>(rows.h.size());
  // Worst wrench per row: g·(f0_l + Eλ) ≥ h for all l  ⇔  (gE)λ ≥ h − min_l g·f0_l.
  const Eigen::MatrixXd along = rows.g * out.particular;  // R × L
  out.lp.b.resize(R);
  for (int r = 0; r < R; ++r) {
    Eigen::Index worst;
    out.lp.b[r] = rows.h[r] - along.row(r).minCoeff(&worst);
    rows.id[r].wrench = static_cast<int>(worst);
  }
  out.lp.a = rows.g * out.d.null_space;  // R × dim N(G)
  Eigen::VectorXd normals(3 * nc);
  for (int i = 0; i < nc; ++i) normals.segment<3>(3 * i) = p.contacts[i].normal;
  out.lp.c = out.d.null_space.transpose() * normals;  // Σ f_n = cᵀλ + const
  out.lp.rows = std::move(rows.id);
  return out;
}

}  // namespace

RobustForceLp formulateRobustForceLp(const RobustForceProblem& problem) {
  validateRobustForceProblem(problem);
  const double mu =
      reducedFriction(problem.friction, problem.contact_uncertainty, problem.curvature_radius);
  if (!(mu > 0.0)) return {};
  Formulation f = formulate(problem, mu);
  return f.status == RobustForceResult::Status::Feasible ? std::move(f.lp) : RobustForceLp{};
}

ForceOptimizer::ForceOptimizer() = default;

RobustForceResult ForceOptimizer::solve(const RobustForceProblem& p) {
  validateRobustForceProblem(p);
  RobustForceResult out;
  out.theta_max = normalTiltBound(p.contact_uncertainty, p.curvature_radius);
  out.reduced_friction = frictionUnderNormalTilt(p.friction, out.theta_max);
  if (!(out.reduced_friction > 0.0)) {
    out.status = RobustForceResult::Status::FrictionTooLow;
    out.reason =
        "contact uncertainty " + std::to_string(p.contact_uncertainty) + " m on curvature radius " +
        std::to_string(p.curvature_radius) +
        " m tilts the normal by θ_max = " + std::to_string(out.theta_max) +
        " rad, at least the friction angle atan μ = " + std::to_string(std::atan(p.friction)) +
        " rad: no friction is left (μ′ = 0)";
    return out;
  }
  const Formulation f = formulate(p, out.reduced_friction);
  if (f.status != RobustForceResult::Status::Feasible) {
    out.status = f.status;
    out.reason = f.reason;
    return out;
  }
  const int nc = static_cast<int>(p.contacts.size());
  const int L = static_cast<int>(p.wrenches.cols());
  const int R = static_cast<int>(f.lp.b.size());

  // Dual standard form: min −bᵀy  s.t.  Aᵀy = c,  y ≥ 0;  then λ = −(simplex multipliers).
  const int dim = static_cast<int>(f.lp.a.cols());
  if (!lp_ || lp_->maxRows() != dim || lp_->maxCols() != R) {
    lp_ = std::make_unique<DenseSimplex>(dim, R);
    previous_basis_.resize(0);
  }
  lp_->setProblem(f.lp.a.transpose(), f.lp.c, -f.lp.b);
  DenseSimplex::Status st;
  if (previous_basis_.size() == dim) {
    lp_->setBasis(previous_basis_);
    st = lp_->resolve();
  } else {
    st = lp_->solve();
  }
  out.lp_iterations = lp_->iterations();

  if (st == DenseSimplex::Status::Unbounded) {
    Eigen::VectorXd ray(R);
    lp_->unboundedRay(ray);
    out.status = RobustForceResult::Status::Infeasible;
    out.reason = "no internal force satisfies together:";
    for (int r = 0; r < R; ++r) {
      if (ray[r] <= 1e-12) continue;
      out.conflicting.push_back(f.lp.rows[r]);
      out.reason += (out.conflicting.size() > 1 ? "; " : " ") + describe(f.lp.rows[r]);
    }
    previous_basis_.resize(0);
    return out;
  }
  if (st != DenseSimplex::Status::Optimal) {
    out.status = RobustForceResult::Status::SolverFailure;
    out.reason = "the force LP did not converge";
    previous_basis_.resize(0);
    return out;
  }
  previous_basis_ = lp_->basis();
  out.status = RobustForceResult::Status::Feasible;
  out.internal_force = -lp_->duals();
  for (int r = 0; r < R; ++r) {
    if (lp_->value(r) > 1e-12) out.active.push_back(f.lp.rows[r]);
  }
  const Eigen::VectorXd internal = f.d.null_space * out.internal_force;
  out.internal_contact_forces = Eigen::Map<const Matrix3X>(internal.data(), 3, nc);
  for (int l = 0; l < L; ++l) {
    out.per_wrench.push_back(forcesFor(p, f.d, f.particular.col(l) + internal));
    out.sum_normal_force = std::max(out.sum_normal_force, out.per_wrench.back().sum_normal_force);
  }
  return out;
}

}  // namespace graspd::online
