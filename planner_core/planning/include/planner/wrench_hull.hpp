// WrenchHull: the convex hull co(W) of the primitive wrenches in 6-D, computed with qhull's
// reentrant API (libqhull_r: one qhT per call, no global state, no lock), and the measures read
// off its facets.
//
// Each facet is the half-space  n_f · x + offset_f ≤ 0  with outward unit normal n_f. Measured
// from the ORIGIN of wrench space (never from the hull's centroid): the origin is strictly
// inside iff every offset_f < 0, and the Ferrari–Canny quality is
//     ε = min_f (−offset_f),
// the radius of the largest origin-centred ball inside co(W). Units: those of W.
#pragma once

#include <string>
#include <vector>

#include "planner/online_types.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

struct WrenchHull {
  bool full_dimensional = false;  // false: W spans less than 6-D (no facets, volume 0)
  std::string qhull_message;      // qhull's diagnostic when it did not build a hull
  Matrix6X normals;               // 6 × F outward unit normals
  Eigen::VectorXd offsets;        // F offsets: n_f·x + offset_f = 0 on facet f
  std::vector<std::vector<int>> facet_vertices;  // facet f → column indices of W on it
  double volume = 0.0;                           // 6-D volume of co(W)

  int facetCount() const { return static_cast<int>(offsets.size()); }
  // max_f offset_f: < 0 iff the origin is strictly inside (−ε then); +inf without a hull.
  double largestOffset() const;
  // Ferrari–Canny ε; 0 when the origin is not strictly inside.
  double epsilon() const;
  // Index of the facet nearest the origin (−1 without a hull).
  int nearestFacet() const;
};

WrenchHull computeWrenchHull(const Matrix6X& w);

// Ferrari–Canny ε of co(W) (0 unless the origin is strictly inside), the fast way: SimplicialHull
// for up to 64 wrenches (within ~1e-9 × the largest coordinate of qhull's value), qhull beyond.
double ferrariCannyEpsilon(const Matrix6X& w);

}  // namespace graspd::planner
