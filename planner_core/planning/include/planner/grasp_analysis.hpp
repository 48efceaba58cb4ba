// GraspAnalysis: everything planner_core says about one set of contacts, in one call. This is
// what `graspctl analyze` runs; planners call the pieces directly.
//
// Frames and units: {N}, SI. Wrench-space quantities (epsilon, volume, q_distance and its
// gradient, sigma_min_G, primitive wrenches) use torque rows divided by the torque scale ρ
// (m); the gradient is ∂d_Q/∂p_i in (wrench units)/m with normals, ρ and c held fixed.
#pragma once

#include <optional>
#include <vector>

#include "planner/force_closure.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/q_distance.hpp"
#include "planner/q_set.hpp"

namespace graspd::planner {

struct GraspAnalysisRequest {
  std::vector<Contact> contacts;
  WrenchSpaceOptions wrench_space;
  std::optional<QSet> q_set;      // default QSet::regularSimplex()
  std::optional<Vector6> resist;  // external wrench (N, N·m about c) for the Σ f_n measure
};

struct GraspAnalysis {
  PrimitiveWrenches wrenches;
  ForceClosureVerdicts verdicts;
  bool force_closure = false;   // the Q-distance verdict (c), the one a planner optimises
  double rank_lp_margin = 0.0;  // test (a)'s t*
  int rank_g = 0;
  double epsilon = 0.0;  // Ferrari–Canny, 0 unless force closed
  double volume = 0.0;   // of co(W); 0 when the hull is flat (fewer than 6 dimensions)
  int hull_facets = 0;
  bool hull_full_dimensional = false;           // co(W) spans 6-D (false for too few contacts)
  QDistanceResult q_distance;                   // d_Q⁻ if force closed, else d_Q⁺
  std::optional<Matrix3X> q_distance_gradient;  // 3 × n_c, when differentiable
  double sigma_min_g = 0.0;                     // of the torque-scaled G
  std::optional<double> min_normal_force_sum;   // when `resist` was given and can be resisted
};

// Validates the request (throws InvalidInput naming the field) and analyses it. Any grasp with
// at least one contact is analysed: one that cannot be force closed (too few contacts, a flat
// hull) gets force_closure false, ε = 0, volume 0 and d_Q⁺ with its gradient.
GraspAnalysis analyzeGrasp(const GraspAnalysisRequest& request);

}  // namespace graspd::planner
