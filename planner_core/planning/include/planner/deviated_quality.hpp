// How much quality a grasp keeps when its contacts deviate (seed §5.3 and §7.1.2), computed
// from the hull facets of the nominal grasp with dot products only (issue 3 groundwork).
//
// Facets are the supporting hyperplanes n_k·x = b_k (unit outward n_k, b_k the distance from
// the origin) of co(W) for the nominal primitive wrenches W; a facet "involves" w_ij when w_ij
// is one of its vertices. With w_sj the j-th primitive wrench of deviated point s of contact i
// (same cone edge j, the normal at the deviated point):
//
//   §5.3:   D′ = min_i min_s min_j min_{k ∋ w_ij} n_k·w_sj   (the printed text has max_j: see
//   ZoneRule)
//           the largest distance of hyperplanes parallel to the facets through w_ij such that,
//           for every deviated point, some wrench lies beyond all of them: the quality the grasp
//           keeps whatever the deviation (D′ > 0: still force closed);
//   §7.1.2: for every wrench w_ij and facet k through it,
//           Λ_k = min_s n_k·w_sj  must reach  D_k = max_δ n_k·t_δ  (the task wrenches),
//           so the task wrench set stays inside the deviated grasp's wrench space (the printed
//           loop takes max_j n_k·w_sj, "at least one wrench": ZoneRule::AtLeastOneWrench).
//
// Units: those of the primitive wrenches (torque rows divided by ρ).
#pragma once

#include <vector>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/simplicial_hull.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/contact.hpp"

namespace graspd::planner {

struct FacetPlane {
  Vector6 normal;
  double distance = 0.0;      // b_k = −offset
  std::vector<int> vertices;  // columns of W on the facet
};

std::vector<FacetPlane> facetPlanes(const WrenchHull& hull);
std::vector<FacetPlane> facetPlanes(const SimplicialHull& hull);

// How the wrenches of a deviated point must sit in the search zones S_ij (the facets through the
// nominal w_ij pushed to distance D′). Seed §5.3 prints "at least one primitive wrench of p_s"
// (a max over j); §7.1.2 and Roa–Suárez ask each w_sj to lie in its own zone S_ij (a min over
// j). Only the latter bounds the quality of the deviated grasps (every grasp made of deviated
// points keeps ε ≥ D′, and D′ = ε without deviation); tests/test_deviated_quality.cpp shows a
// counterexample for the printed rule. The sound rule is the default.
enum class ZoneRule { EveryWrench, AtLeastOneWrench };

// deviated[i] holds the S deviated contacts of contact i (their positions and normals).
double deviatedQuality(const PrimitiveWrenches& nominal, const std::vector<FacetPlane>& facets,
                       const std::vector<std::vector<Contact>>& deviated,
                       const WrenchSpaceOptions& options, ZoneRule rule = ZoneRule::EveryWrench);

// The terms of the minima above, one per contact i (row) and deviated point s (column): D′ is
// the smallest of deviatedQualityTerms, the task's worst margin the smallest of
// taskMarginTerms (min over the edges j and facets k through w_ij of Λ − D_k at that point).
// The planner constrains every term, which an optimiser handles far better than their minimum.
Eigen::MatrixXd deviatedQualityTerms(const PrimitiveWrenches& nominal,
                                     const std::vector<FacetPlane>& facets,
                                     const std::vector<std::vector<Contact>>& deviated,
                                     const WrenchSpaceOptions& options,
                                     ZoneRule rule = ZoneRule::EveryWrench);
Eigen::MatrixXd taskMarginTerms(const PrimitiveWrenches& nominal,
                                const std::vector<FacetPlane>& facets,
                                const std::vector<std::vector<Contact>>& deviated,
                                const WrenchSpaceOptions& options, const Matrix6X& task_wrenches,
                                ZoneRule rule = ZoneRule::EveryWrench);

struct TaskRobustness {
  bool holds = false;         // every Λ_k ≥ D_k
  double worst_margin = 0.0;  // min over the checked facets of Λ_k − D_k
  int worst_contact = -1;     // the contact whose facet sets the worst margin
};
TaskRobustness taskRobustness(const PrimitiveWrenches& nominal,
                              const std::vector<FacetPlane>& facets,
                              const std::vector<std::vector<Contact>>& deviated,
                              const WrenchSpaceOptions& options, const Matrix6X& task_wrenches,
                              ZoneRule rule = ZoneRule::EveryWrench);

// Largest fingertip displacement ‖J δq‖ over joint errors |δq_k| ≤ joint_error (rad): the
// maximum of the convex norm is at a vertex of the box, so all 2^n sign patterns are tried.
double contactDeviationRadius(const Eigen::Matrix3Xd& jacobian, double joint_error);

// S points at distance `radius` around a surface point p, evenly spread in the tangent plane
// and projected back onto the surface, as contacts (normals into the object). {O}, m.
std::vector<Contact> deviatedContacts(const ObjectShape& shape, const Vector3& p, double radius,
                                      int count);

}  // namespace graspd::planner
