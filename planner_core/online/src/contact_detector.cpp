// Debounced contact detection; see contact_detector.hpp.
#include "planner_online/contact_detector.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

ContactDetector::ContactDetector(Config config) : config_(config) {
  if (!std::isfinite(config_.off_load) || !(config_.off_load >= 0.0))
    throw InvalidInput("off_load", "must be a finite load ≥ 0 (raw units)");
  if (!std::isfinite(config_.on_load) || !(config_.on_load > config_.off_load))
    throw InvalidInput("on_load", "must be finite and > off_load (raw units)");
  if (config_.debounce_frames < 1) throw InvalidInput("debounce_frames", "must be ≥ 1");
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

}  // namespace graspd::online
