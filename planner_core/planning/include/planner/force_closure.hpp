// Force closure, three independent ways (seed §2.6.1, §3.1.2–3.1.3). A grasp is force closed iff
// 0 ∈ int co(W). The three tests share no code beyond the contact frames, so tests can make
// them check each other:
//   (a) rank + LP: rank G = 6 and some λ with Gλ = 0 lies strictly inside every linearised
//       cone, written as half-spaces (FrictionCone::faceInequalities): max t s.t. Gλ = 0,
//       Σ f_n = 1, every face row ≥ t (GLPK);
//   (b) hull: every facet of the qhull hull of W has the origin strictly on its inner side;
//   (c) Q-distance: d_Q(0, co(W)) < 0 (DenseSimplex).
#pragma once

#include <vector>

#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/q_distance.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/contact.hpp"

namespace graspd::planner {

// Margin below which a test calls the origin "on the boundary", i.e. not force closed.
inline constexpr double kForceClosureTolerance = 1e-9;

struct RankLpTest {
  int rank_g = 0;
  double margin = 0.0;  // optimal t (N): > 0 iff a strictly interior internal force exists
  bool forceClosed() const { return rank_g == 6 && margin > kForceClosureTolerance; }
};

// (a). Validates its input like buildPrimitiveWrenches (throws InvalidInput); uses the same
// torque scale rule so margins are in the same units as (b) and (c).
RankLpTest forceClosureByRankAndLp(const std::vector<Contact>& contacts,
                                   const WrenchSpaceOptions& options);
// (b).
bool forceClosureByHull(const WrenchHull& hull);
// (c).
bool forceClosureByQDistance(const QDistanceResult& d);

struct ForceClosureVerdicts {
  bool rank_lp = false;
  bool hull = false;
  bool q_distance = false;
  bool agree() const { return rank_lp == hull && hull == q_distance; }
};

}  // namespace graspd::planner
