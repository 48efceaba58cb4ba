// SimplicialHull: a fast convex hull of at most 64 points in 6-D, for the Ferrari–Canny ε on the
// planner's hot path.
//
// qhull (wrench_hull.hpp) is exact and general, but primitive wrenches are highly degenerate —
// the n_g wrenches of one contact lie in one 2-D plane — and its merging costs milliseconds on
// the seed's 40 wrenches. This hull instead joggles the input by a deterministic perturbation of
// kJoggle × (largest coordinate), after which the points are in general position with
// probability one, every facet is a simplex, and the classical beneath–beyond insertion needs no
// merging. The price: where the exact hull has a non-simplicial facet, the joggle may split it
// into thin simplices, some spanning only a lower-dimensional face of the exact hull, whose
// hyperplane is then any of that face's supporting hyperplanes. Its distance from an interior
// origin is never below the nearest exact facet's, so ε (and the sign of largestOffset) are
// right to about kJoggle × scale — tests hold ε to qhull — but individual facets, and offsets
// when the origin is outside, are not those of the exact hull: use WrenchHull for those.
// Vertex sets are 64-bit masks, hence the size limit. Units: those of the input.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/online_types.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

class SimplicialHull {
 public:
  static constexpr int kMaxPoints = 64;
  static constexpr double kJoggle = 1e-9;

  struct Facet {
    int vertices[6];
    int neighbors[6];    // neighbors[k] shares every vertex but vertices[k]
    Vector6 normal;      // outward, unit
    double offset;       // normal·x + offset = 0 on the facet, < 0 inside
    std::uint64_t mask;  // bit i set iff point i is a vertex
    bool alive;
  };

  // Builds the hull of the columns of `points` (at most kMaxPoints). Returns false when the
  // points do not span 6-D (then there are no facets) or there are too many.
  bool compute(const Matrix6X& points);

  bool fullDimensional() const { return full_dimensional_; }
  // Facets of the final hull (dead facets of intermediate hulls are skipped).
  std::vector<const Facet*> facets() const;
  int facetCount() const;
  // max over facets of offset: < 0 iff the origin is strictly inside (then −ε); +inf without
  // a hull. Its positive values are not the exact hull's (see above).
  double largestOffset() const;
  // Ferrari–Canny ε = −largestOffset() when the origin is strictly inside, else 0.
  double epsilon() const;

 private:
  bool initialSimplex(int simplex[7]);
  bool hyperplane(Facet& f) const;  // from joggled points, oriented away from interior_
  void pencilHyperplane(const Facet& visible, const Facet& hidden, const Vector6& p,
                        Facet& h) const;
  void insert(int point);

  Matrix6X points_;   // joggled copy
  Vector6 interior_;  // strictly inside every facet (centroid of the first simplex)
  std::vector<Facet> facets_;
  std::vector<int> visible_, created_, alive_, order_;
  std::vector<std::uint8_t> is_visible_;
  struct RidgeKey {
    std::uint64_t mask;
    int facet, slot;
  };
  std::vector<RidgeKey> ridges_;
  bool full_dimensional_ = false;
};

}  // namespace graspd::planner
