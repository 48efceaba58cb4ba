// Centre of force and debounced contact detection.
#include "planner_core/tactile_centroid.hpp"

namespace graspd::planner {

CentreOfForce centreOfForce(const std::uint8_t* sensels, std::uint8_t noise_floor,
                            const TactileGeometry& g) noexcept {
  double total = 0.0, sx = 0.0, sy = 0.0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const int raw = sensels[4 * j + i];
      const double p = raw > noise_floor ? raw - noise_floor : 0.0;
      total += p;
      sx += i * p;
      sy += j * p;
    }
  }
  CentreOfForce c;
  c.load = total;
  if (total > 0.0) {
    c.valid = true;
    c.x = g.pitch_x * sx / total;
    c.y = g.pitch_y * sy / total;
  }
  return c;
}

bool ContactDetector::update(double load) noexcept {
  const bool arguing = in_contact_ ? load < config_.off_load : load >= config_.on_load;
  streak_ = arguing ? streak_ + 1 : 0;
  if (streak_ >= config_.debounce_frames) {
    in_contact_ = !in_contact_;
    streak_ = 0;
  }
  return in_contact_;
}

}  // namespace graspd::planner
