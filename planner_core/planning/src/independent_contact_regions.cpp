// Independent contact regions by region growing over the surface graph.
#include "planner/independent_contact_regions.hpp"

#include <cmath>
#include <queue>

#include "planner/deviated_quality.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {

void validate(const SurfaceGraph& surface, const std::vector<int>& nodes, double alpha,
              const IcrUncertainty& u) {
  if (!(alpha > 0.0 && alpha <= 1.0))
    throw InvalidInput("alpha", "must lie in (0, 1]: Q_r = alpha · Q_s");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i] < 0 || nodes[i] >= surface.points.cols()) {
      throw InvalidInput("contact_nodes[" + std::to_string(i) + "]",
                         "must index a node of the surface graph");
    }
  }
  if (!(u.friction_reduction >= 1.0))
    throw InvalidInput("friction_reduction", "must be ≥ 1 (μ_min = μ/k)");
  if (!(u.position_error >= 0.0) || !(u.normal_error >= 0.0)) {
    throw InvalidInput("uncertainty", "position and normal errors must be ≥ 0");
  }
}

}  // namespace

IcrResult independentContactRegions(const SurfaceGraph& surface,
                                    const std::vector<int>& contact_nodes,
                                    const WrenchSpaceOptions& options, double alpha,
                                    const IcrUncertainty& u) {
  validate(surface, contact_nodes, alpha, u);
  WrenchSpaceOptions reduced = options;
  reduced.friction = options.friction / u.friction_reduction;
  reduced.friction = frictionUnderNormalTilt(reduced.friction, u.normal_error);
  if (!(reduced.friction > 0.0))
    throw InvalidInput(
        "uncertainty.normal_error",
        "tilts the normal by at least the friction angle atan(μ/k): no cone is left");

  std::vector<Contact> contacts;
  for (const int n : contact_nodes)
    contacts.push_back({surface.points.col(n), surface.normals.col(n)});
  const PrimitiveWrenches start = buildPrimitiveWrenches(contacts, reduced);
  IcrResult out;
  out.starting_quality = ferrariCannyEpsilon(start.wrenches);
  out.required_quality = alpha * out.starting_quality;
  out.regions.assign(contacts.size(), {});
  out.force_closed = out.starting_quality > 0.0;
  if (!out.force_closed) return out;

  const std::vector<FacetPlane> facets = facetPlanes(computeWrenchHull(start.wrenches));
  std::vector<std::vector<int>> through(start.size());  // facets through each nominal wrench
  for (int k = 0; k < static_cast<int>(facets.size()); ++k)
    for (const int v : facets[k].vertices) through[v].push_back(k);
  // Position uncertainty: the largest torque perturbation of one wrench, projected per facet.
  const double edge_length = reduced.normalization == EdgeNormalization::UnitNormal
                                 ? std::sqrt(1.0 + reduced.friction * reduced.friction)
                                 : 1.0;
  const double torque_shift = u.position_error * edge_length / start.torque_scale;
  std::vector<double> required(facets.size());
  for (std::size_t k = 0; k < facets.size(); ++k) {
    required[k] = out.required_quality + torque_shift * facets[k].normal.tail<3>().norm();
  }

  const int per = start.size() / start.contact_count;
  WrenchSpaceOptions same = reduced;
  same.center = start.center;
  auto qualifies = [&](int contact, int node) {
    const Matrix6X w = contactWrenches({surface.points.col(node), surface.normals.col(node)}, same,
                                       start.torque_scale);
    for (int j = 0; j < per; ++j) {
      for (const int k : through[per * contact + j]) {
        if (facets[k].normal.dot(w.col(j)) < required[k]) return false;
      }
    }
    return true;
  };

  for (std::size_t i = 0; i < contacts.size(); ++i) {
    std::vector<char> seen(surface.points.cols(), 0);
    std::queue<int> open;
    open.push(contact_nodes[i]);
    seen[contact_nodes[i]] = 1;
    out.regions[i].push_back(contact_nodes[i]);
    while (!open.empty()) {
      const int h = open.front();
      open.pop();
      for (const int s : surface.neighbours[h]) {
        if (seen[s]) continue;
        seen[s] = 1;
        if (!qualifies(static_cast<int>(i), s)) continue;
        out.regions[i].push_back(s);
        open.push(s);
      }
    }
  }
  return out;
}

}  // namespace graspd::planner
