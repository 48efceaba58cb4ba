// One-call grasp analysis.
#include "planner/grasp_analysis.hpp"

#include "planner/quality_measures.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/grasp_matrix.hpp"
#include "planner_online/grasp_properties.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

GraspAnalysis analyzeGrasp(const GraspAnalysisRequest& request) {
  if (request.resist && !request.resist->allFinite()) {
    throw InvalidInput("resist", "must be six finite numbers (N, N·m)");
  }
  GraspAnalysis out;
  out.wrenches = buildPrimitiveWrenches(request.contacts, request.wrench_space);
  WrenchSpaceOptions resolved = request.wrench_space;
  resolved.torque_scale = out.wrenches.torque_scale;
  const std::vector<Contact> contacts = validateContacts(request.contacts);

  const RankLpTest rank_lp = forceClosureByRankAndLp(contacts, resolved);
  out.rank_g = rank_lp.rank_g;
  out.rank_lp_margin = rank_lp.margin;

  const WrenchHull hull = computeWrenchHull(out.wrenches.wrenches);
  out.hull_facets = hull.facetCount();
  out.volume = hull.volume;
  out.hull_full_dimensional = hull.full_dimensional;

  QDistanceSolver solver(request.q_set.value_or(QSet::regularSimplex()));
  out.q_distance = solver.distance(out.wrenches.wrenches, Vector6::Zero(), /*with_gradient=*/true);
  if (out.q_distance.differentiability == Differentiability::Differentiable) {
    out.q_distance_gradient = positionGradient(out.wrenches, out.q_distance.wrench_gradient);
  }

  out.verdicts.rank_lp = rank_lp.forceClosed();
  out.verdicts.hull = forceClosureByHull(hull);
  out.verdicts.q_distance = forceClosureByQDistance(out.q_distance);
  out.force_closure = out.verdicts.q_distance;
  out.epsilon = out.force_closure ? ferrariCannyEpsilon(out.wrenches.wrenches) : 0.0;

  const Eigen::MatrixXd g = graspMatrix(contacts, resolved.center, resolved.model);
  out.sigma_min_g = smallestSingularValue(scaleTorqueRows(g, out.wrenches.torque_scale));
  if (request.resist)
    out.min_normal_force_sum = minimumNormalForceSum(out.wrenches, *request.resist);
  return out;
}

}  // namespace graspd::planner
