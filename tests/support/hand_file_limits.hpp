// The DLR/HIT II's joint limits as config/hands/dlr_hit2.yaml writes them, typed in here by hand
// (degrees, converted here) so that tests check commands against the file's numbers, not against
// what graspd's own reader made of them: abduction −15…15°, flexion_1 5…85°, flexion_2 5…65°.
// Joint j of the hand is joint j % 3 of its finger.
#pragma once

#include <cmath>

namespace graspd::testing {

inline constexpr double kDeg = M_PI / 180.0;
inline constexpr double kHandLower[3] = {-15 * kDeg, 5 * kDeg, 5 * kDeg};
inline constexpr double kHandUpper[3] = {15 * kDeg, 85 * kDeg, 65 * kDeg};

// Whether hand joint j's command lies inside the file's limits, within `slack` rad.
inline bool insideHandLimits(int j, double command, double slack = 1e-12) {
  return command >= kHandLower[j % 3] - slack && command <= kHandUpper[j % 3] + slack;
}

}  // namespace graspd::testing
