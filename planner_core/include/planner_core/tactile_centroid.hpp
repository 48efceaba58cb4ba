// Tactile contact sensing on one fingertip's 4 × 4 active region (seed §6.1, §7.2.1): the
// centre of force of the raw sensels, and a contact detector with hysteresis and debounce so
// that one noisy sensel does not stop a finger.
//
// Array coordinates: x along the columns (index i), y along the rows (index j), in metres, with
// the centre of sensel (i=0, j=0) at the origin: sensel (i, j) sits at (i·pitch_x, j·pitch_y).
// Sensels are raw 8-bit Tekscan values, row-major: sensels[4·j + i].
// Real-time safe: no allocation, no exceptions, constant time.
#pragma once

#include <cstdint>

namespace graspd::planner {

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
CentreOfForce centreOfForce(const std::uint8_t* sensels, std::uint8_t noise_floor,
                            const TactileGeometry& geometry) noexcept;

struct ContactDetectorConfig {
  double on_load = 60.0;  // raw units summed over the region
  double off_load = 25.0;
  int debounce_frames = 3;
};

// Contact when the load stays at or above `on_load` for `debounce_frames` frames in a row;
// released when it stays below `off_load` (< on_load) as long.
class ContactDetector {
 public:
  using Config = ContactDetectorConfig;
  explicit ContactDetector(Config config = Config{}) noexcept : config_(config) {}
  // Feeds one frame's load; returns whether the finger is in contact after it.
  bool update(double load) noexcept;
  bool inContact() const noexcept { return in_contact_; }
  void reset() noexcept {
    in_contact_ = false;
    streak_ = 0;
  }

 private:
  Config config_;
  bool in_contact_ = false;
  int streak_ = 0;  // consecutive frames arguing for a change of state
};

}  // namespace graspd::planner
