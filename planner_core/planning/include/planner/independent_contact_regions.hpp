// Independent contact regions (seed ch. 4, Roa–Suárez), planner groundwork: from a force-closed
// grasp whose contacts sit on nodes of a discretised surface, the regions of nodes around each
// contact such that any choice of one node per region is force closed with quality ≥ Q_r.
//
// Search zones: for the nominal wrench w_ij, S_ij = {x : n_k·x ≥ R_k for every facet k through
// w_ij}, the facets of the starting hull pushed parallel to themselves to distance R_k = Q_r
// (plus the position-uncertainty shift below). A node qualifies for contact i when each of its
// primitive wrenches w_sj lies in the zone S_ij of the same cone edge — the rule that bounds the
// quality of every landed grasp (see docs/deviated-quality.md; the seed's "∃ j" reading does not)
// — and regions grow over the surface graph from the contact's node through qualifying nodes.
//
// Uncertainty (§4.3), combinable:
//   friction:        the candidates' cones use μ_min = μ/k (ICR_min);
//   contact position: every hyperplane shifts to R_k = Q_r + Δτ ‖e_k,τ‖, Δτ = Δp ‖s‖/ρ the
//                    largest torque perturbation of a wrench, e_k,τ the torque half of the normal;
//   normal direction: the candidates' cones shrink to the minimal cone, μ = tan(atan μ − θ).
// Units: those of the primitive wrenches; lengths m, angles rad.
#pragma once

#include <vector>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"

namespace graspd::planner {

struct IcrUncertainty {
  double friction_reduction = 1.0;  // k ≥ 1: candidates use μ/k
  double position_error = 0.0;      // Δp, m
  double normal_error = 0.0;        // θ, rad
};

struct IcrResult {
  bool force_closed = false;      // the starting grasp (with the reduced friction) is force closed
  double starting_quality = 0.0;  // Q_s = ε of the starting grasp
  double required_quality = 0.0;  // Q_r
  std::vector<std::vector<int>> regions;  // per contact, graph nodes (the contact's own node first)
};

// `contact_nodes[i]` is the graph node of contact i; Q_r = alpha · Q_s with 0 < alpha ≤ 1.
// Throws InvalidInput for alpha outside (0, 1], a node index out of range, k < 1, or an error
// that leaves no friction cone.
IcrResult independentContactRegions(const SurfaceGraph& surface,
                                    const std::vector<int>& contact_nodes,
                                    const WrenchSpaceOptions& options, double alpha,
                                    const IcrUncertainty& uncertainty = {});

}  // namespace graspd::planner
