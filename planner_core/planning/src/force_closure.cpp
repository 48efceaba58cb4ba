// The three force-closure tests.
#include "planner/force_closure.hpp"

#include <limits>

#include "planner/glpk_lp.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/grasp_matrix.hpp"
#include "planner_online/grasp_properties.hpp"

namespace graspd::planner {

RankLpTest forceClosureByRankAndLp(const std::vector<Contact>& raw_contacts,
                                   const WrenchSpaceOptions& options) {
  const std::vector<Contact> contacts = validateContacts(raw_contacts);
  validateWrenchSpaceOptions(contacts, options);
  const double rho =
      options.torque_scale ? *options.torque_scale : defaultTorqueScale(contacts, options.center);
  const Eigen::MatrixXd g =
      scaleTorqueRows(graspMatrix(contacts, options.center, options.model), rho);

  RankLpTest out;
  out.rank_g = numericalRank(g);

  const int nc = static_cast<int>(contacts.size());
  const int li = transmittedComponents(options.model);
  const int faces_per_contact = options.model == ContactModel::Frictionless ? 1
                                : options.model == ContactModel::HardFinger
                                    ? options.cone_edges
                                    : options.cone_edges + 2;
  const int l = li * nc;
  const int t_col = l;
  GeneralLp lp = GeneralLp::zeros(7 + faces_per_contact * nc, l + 1);
  const double inf = std::numeric_limits<double>::infinity();
  lp.col_lower.setConstant(-inf);
  lp.col_upper[t_col] = 1.0;  // t is bounded by the normalisation anyway; this keeps the LP bounded
  lp.cost[t_col] = 1.0;
  lp.maximize = true;
  lp.a.topLeftCorner(6, l) = g;                        // Gλ = 0
  for (int i = 0; i < nc; ++i) lp.a(6, li * i) = 1.0;  // Σ f_n = 1
  lp.row_lower[6] = lp.row_upper[6] = 1.0;

  const Eigen::MatrixX3d cone_faces =
      FrictionCone::faceInequalities(options.friction, options.cone_edges);
  int row = 7;
  for (int i = 0; i < nc; ++i) {
    const int base = li * i;
    auto add_face = [&](const Eigen::VectorXd& coefficients) {
      lp.a.block(row, base, 1, coefficients.size()) = coefficients.transpose();
      lp.a(row, t_col) = -1.0;
      lp.row_lower[row] = 0.0;
      lp.row_upper[row] = inf;
      ++row;
    };
    if (options.model == ContactModel::Frictionless) {
      add_face(Eigen::VectorXd::Ones(1));  // f_n ≥ t
      continue;
    }
    for (int j = 0; j < options.cone_edges; ++j) add_face(cone_faces.row(j).transpose());
    if (options.model == ContactModel::SoftFinger) {
      // (γ f_n ± m_n)/ρ ≥ t: the torsion interval, in force units like the other faces.
      Eigen::VectorXd torsion(4);
      torsion << options.torsion / rho, 0.0, 0.0, 1.0 / rho;
      add_face(torsion);
      torsion[3] = -1.0 / rho;
      add_face(torsion);
    }
  }
  const GeneralLpSolution sol = solveWithGlpk(lp);
  out.margin = sol.status == GeneralLpSolution::Status::Optimal ? sol.objective : -inf;
  return out;
}

bool forceClosureByHull(const WrenchHull& hull) {
  return hull.full_dimensional && hull.largestOffset() < -kForceClosureTolerance;
}

bool forceClosureByQDistance(const QDistanceResult& d) {
  return d.solved && d.inside && d.value < -kForceClosureTolerance;
}

}  // namespace graspd::planner
