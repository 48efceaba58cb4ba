// Degrees at the edges: graspd is SI inside (angles in rad); hand files, goals, plan documents
// and displays speak degrees. The two factors, each the nearest double to π/180 and 180/π.
// Real-time safe (constants).
#pragma once

#include <numbers>

namespace graspd::online {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;  // rad per °
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;  // ° per rad

}  // namespace graspd::online
