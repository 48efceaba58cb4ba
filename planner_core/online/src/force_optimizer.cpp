// Robust internal-force LP; see force_optimizer.hpp for the formulation.
#include "planner_online/force_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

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

// The LP rows in contact-force space, g_r·f ≥ h_r, plus which constraint each is. The margins
// are folded into g; they are linear in Σ f_n = normalsᵀ f, so every row has the factored form
//   g_r = (block_r at the three entries of its contact) + s_r · normalsᵀ,
// and a product g X costs 3 + 1 multiplications an entry instead of 3n_c. The rows of contact i
// are the contiguous range [first[i], first[i + 1]).
struct ForceRows {
  Eigen::MatrixX3d block;  // R × 3
  Eigen::VectorXd s;       // R: coefficient of normalsᵀ f
  Eigen::VectorXd h;       // R
  std::vector<int> first;  // n_c + 1
  std::vector<ForceConstraint> id;
  int count(int i) const { return first[i + 1] - first[i]; }
};

// g X for a 3n_c × k matrix X, given normals_x = normalsᵀ X.
Eigen::MatrixXd timesRows(const ForceRows& rows, const Eigen::MatrixXd& x,
                          const Eigen::RowVectorXd& normals_x) {
  Eigen::MatrixXd out(rows.h.size(), x.cols());
  for (int i = 0; i + 1 < static_cast<int>(rows.first.size()); ++i)
    out.middleRows(rows.first[i], rows.count(i)).noalias() =
        rows.block.middleRows(rows.first[i], rows.count(i)) * x.middleRows(3 * i, 3);
  out.noalias() += rows.s * normals_x;
  return out;
}

struct Decomposition {
  int rank = 0;
  Eigen::MatrixXd pinv;        // G⁺, 3n_c × 6
  Eigen::MatrixXd null_space;  // E, 3n_c × (3n_c − rank)
  Eigen::VectorXd kappa;       // κ_i per contact (7.15 without Σ f_n)
};

// G⁺ and an orthonormal E from one column-pivoted Householder QR of Gᵀ (3n_c × 6), rank by
// |R_ii| > kRankTolerance · |R_00|: Gᵀ P = Q R, so the first `rank` columns Q₁ of Q span G's
// row space and the others its null space, and at full rank G⁺ = Q₁ R⁻ᵀ Pᵀ. (A rank-deficient
// G takes its G⁺ from the complete orthogonal decomposition.) This replaced a full SVD of G
// that took a third of the solve; force_verification.cpp takes G⁺ from the SVD.
Decomposition decompose(const RobustForceProblem& p, const Eigen::MatrixXd& g) {
  const Eigen::Index n = g.cols();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(n, g.rows());
  qr.setThreshold(kRankTolerance);
  qr.compute(g.transpose());
  Decomposition d;
  d.rank = static_cast<int>(qr.rank());
  const Eigen::MatrixXd q = qr.householderQ();
  d.null_space = q.rightCols(n - d.rank);
  if (d.rank == g.rows()) {
    const auto r = qr.matrixR().topLeftCorner(d.rank, d.rank).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd r_inv_q1t = r.solve(q.leftCols(d.rank).transpose());  // R⁻¹ Q₁ᵀ
    d.pinv = r_inv_q1t.transpose() * qr.colsPermutation().transpose();
  } else {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(n, g.rows());
    cod.setThreshold(kRankTolerance);
    cod.compute(g.transpose());
    d.pinv = cod.pseudoInverse().transpose();
  }
  const int nc = static_cast<int>(n / 3);
  d.kappa.resize(nc);
  const double scale = p.contact_uncertainty * std::sqrt(1.0 + p.friction * p.friction);
  for (int i = 0; i < nc; ++i) {
    // ‖Ξ_i G⁺ [0; I]‖₂ = √λ_max(BᵀB) of the 3 × 3 block, in closed form.
    const Eigen::Matrix3d block = d.pinv.block<3, 3>(3 * i, 3);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(block.transpose() * block, Eigen::EigenvaluesOnly);
    d.kappa[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[2])) * scale;
  }
  return d;
}

ForceRows buildRows(const RobustForceProblem& p, double mu_reduced, const Decomposition& d) {
  const int nc = static_cast<int>(p.contacts.size());
  ForceRows out;
  out.first.push_back(0);
  for (const FingerContact& c : p.contacts)
    out.first.push_back(out.first.back() + p.cone_edges + 2 * static_cast<int>(c.jacobian.cols()));
  const int rows = out.first.back();
  out.block.resize(rows, 3);
  out.s.resize(rows);
  out.h = Eigen::VectorXd::Zero(rows);
  out.id.reserve(rows);
  const double dp = p.contact_uncertainty;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  const Eigen::MatrixX3d faces = FrictionCone::faceInequalities(mu_reduced, p.cone_edges);

  int r = 0;
  for (int i = 0; i < nc; ++i) {
    const FingerContact& c = p.contacts[i];
    const Matrix3 rot = ContactFrame::fromNormal(c.normal).rotation();
    for (int j = 0; j < p.cone_edges; ++j) {
      // a_j·Rᵀ(f_i − n_i m_i) ≥ 0 with m_i = κ_i normalsᵀf and a_j·Rᵀn_i = a_j(0).
      out.block.row(r) = (rot * faces.row(j).transpose()).transpose();
      out.s[r] = -faces(j, 0) * d.kappa[i];
      out.id.push_back({ForceConstraint::Kind::Friction, i, j, 0});
      ++r;
    }
    for (int k = 0; k < c.jacobian.cols(); ++k) {
      // ±J_kᵀ f_i + √(1+μ²) δp n_iᵀ f_i + ‖J_k‖ κ_i normalsᵀ f ≤ τ_max  (as −(…) ≥ −τ_max).
      const Vector3 jk = c.jacobian.col(k);
      for (const double sign : {1.0, -1.0}) {
        out.block.row(r) = -(sign * jk + sqrt_mu * dp * c.normal).transpose();
        out.s[r] = -jk.norm() * d.kappa[i];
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

// Everything solve() needs beyond the LP itself.
struct Formulation {
  RobustForceResult::Status status = RobustForceResult::Status::Feasible;
  std::string reason;
  Decomposition d;
  Eigen::MatrixXd particular;             // f0_l = −G⁺ w_l, 3n_c × L
  Eigen::RowVectorXd normals_particular;  // Σ f_n of each f0_l, 1 × L
  ForceRows rows;
  RobustForceLp lp;  // lp.rows[r].wrench is set by worstWrench, only where asked
};

// g_r·f0_l for every l: row r's left-hand side at each wrench's particular forces.
Eigen::RowVectorXd rowAtParticular(const Formulation& f, int r) {
  const int i = f.rows.id[r].contact;
  return f.rows.block.row(r) * f.particular.middleRows(3 * i, 3) +
         f.rows.s[r] * f.normals_particular;
}

// The wrench of the set that binds row r (the l of min_l g_r·f0_l behind lp.b[r]).
// Looked up only for the rows an answer names: the search over all rows cost nearly as much as
// the LP itself.
int worstWrench(const Formulation& f, int r) {
  Eigen::Index worst = 0;
  rowAtParticular(f, r).minCoeff(&worst);
  return static_cast<int>(worst);
}

Formulation formulate(const RobustForceProblem& p, double mu_reduced) {
  Formulation out;
  const Eigen::MatrixXd g = forceGraspMatrix(p);
  out.d = decompose(p, g);
  const int nc = static_cast<int>(p.contacts.size());
  const int L = static_cast<int>(p.wrenches.cols());
  out.particular.noalias() = -out.d.pinv * p.wrenches;

  // Each wrench must be balanced by contact forces at all. Only rank G < 6 can leave one
  // unbalanced: at full rank G G⁺ = I.
  if (out.d.rank < 6) {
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
  }

  out.rows = buildRows(p, mu_reduced, out.d);
  const ForceRows& rows = out.rows;
  Eigen::VectorXd normals(3 * nc);
  for (int i = 0; i < nc; ++i) normals.segment<3>(3 * i) = p.contacts[i].normal;
  out.normals_particular.noalias() = normals.transpose() * out.particular;
  // Worst wrench per row: g·(f0_l + Eλ) ≥ h for all l  ⇔  (gE)λ ≥ h − min_l g·f0_l, one
  // contact's rows at a time (at most 14 × L at the seed's size, where R × L is 60 kB).
  out.lp.b.resize(rows.h.size());
  Eigen::MatrixXd along;
  for (int i = 0; i < nc; ++i) {
    const int r0 = rows.first[i], count = rows.count(i);
    along.noalias() = rows.block.middleRows(r0, count) * out.particular.middleRows(3 * i, 3);
    along.noalias() += rows.s.segment(r0, count) * out.normals_particular;
    out.lp.b.segment(r0, count) = rows.h.segment(r0, count) - along.rowwise().minCoeff();
  }
  const Eigen::RowVectorXd normals_null = normals.transpose() * out.d.null_space;
  out.lp.a = timesRows(rows, out.d.null_space, normals_null);  // R × dim N(G)
  out.lp.c = normals_null.transpose();                         // Σ f_n = cᵀλ + const
  out.lp.rows = rows.id;
  return out;
}

}  // namespace

RobustForceLp formulateRobustForceLp(const RobustForceProblem& problem) {
  validateRobustForceProblem(problem);
  const double mu =
      reducedFriction(problem.friction, problem.contact_uncertainty, problem.curvature_radius);
  if (!(mu > 0.0)) return {};
  Formulation f = formulate(problem, mu);
  for (int r = 0; r < static_cast<int>(f.lp.rows.size()); ++r)
    f.lp.rows[r].wrench = worstWrench(f, r);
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
      out.conflicting.back().wrench = worstWrench(f, r);
      out.reason += (out.conflicting.size() > 1 ? "; " : " ") + describe(out.conflicting.back());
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
    if (lp_->value(r) <= 1e-12) continue;
    out.active.push_back(f.lp.rows[r]);
    out.active.back().wrench = worstWrench(f, r);
  }
  const Eigen::VectorXd internal = f.d.null_space * out.internal_force;
  out.internal_contact_forces = Eigen::Map<const Matrix3X>(internal.data(), 3, nc);
  out.contact_forces = f.particular.colwise() + internal;
  out.force_margin_coefficients = f.d.kappa;
  // Σ f_n of f_l = f0_l + Eλ is Σ f_n of f0_l plus that of the squeeze, cᵀλ.
  out.sum_normal_force = f.normals_particular.maxCoeff() + f.lp.c.dot(out.internal_force);
  return out;
}

WrenchForces wrenchForces(const RobustForceProblem& p, const RobustForceResult& result, int l) {
  const int nc = static_cast<int>(p.contacts.size());
  const double dp = p.contact_uncertainty;
  const double sqrt_mu = std::sqrt(1.0 + p.friction * p.friction);
  WrenchForces w;
  w.forces = Eigen::Map<const Matrix3X>(result.contact_forces.col(l).data(), 3, nc);
  for (int i = 0; i < nc; ++i) w.sum_normal_force += p.contacts[i].normal.dot(w.forces.col(i));
  w.force_margins = result.force_margin_coefficients * w.sum_normal_force;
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

}  // namespace graspd::online
