// Centre of force of the tactile region; see tactile_centroid.hpp.
#include "planner_online/tactile_centroid.hpp"

namespace graspd::online {

CentreOfForce centreOfForce(std::span<const std::uint8_t, kSensels> sensels,
                            std::uint8_t noise_floor, const TactileGeometry& g) noexcept {
  double total = 0.0, sx = 0.0, sy = 0.0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const int raw = sensels[static_cast<std::size_t>(4 * j + i)];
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

}  // namespace graspd::online
