// The centre of force of one fingertip's 4 × 4 active tactile region (seed §6.1, §7.2.1): where
// on the array the object presses, and how hard (contact_detector.hpp debounces the load).
//
// Array coordinates: x along the columns (index i), y along the rows (index j), in metres, with
// the centre of sensel (i=0, j=0) at the origin: sensel (i, j) sits at (i·pitch_x, j·pitch_y).
// Sensels are raw 8-bit Tekscan values, row-major: sensels[4·j + i], exactly kSensels of them.
// Real-time safe: no allocation, no exceptions, constant time.
#pragma once

#include <cstdint>
#include <span>

namespace graspd::online {

inline constexpr int kSensels = 16;  // the 4 × 4 active region

struct TactileGeometry {
  double pitch_x = 0.0038;  // m between column centres (assumed Tekscan 4256e spacing)
  double pitch_y = 0.0038;  // m between row centres
};

struct CentreOfForce {
  double x = 0.0;      // m, array coordinates
  double y = 0.0;      // m
  double load = 0.0;   // Σ (p_ij − floor)⁺, raw units
  bool valid = false;  // false when no sensel is above the noise floor
};

// x = Σ_i x_i Σ_j p_ij / Σ p,  y = Σ_j y_j Σ_i p_ij / Σ p  with p_ij = max(raw − floor, 0).
[[nodiscard]] CentreOfForce centreOfForce(std::span<const std::uint8_t, kSensels> sensels,
                                          std::uint8_t noise_floor,
                                          const TactileGeometry& geometry) noexcept;

}  // namespace graspd::online
