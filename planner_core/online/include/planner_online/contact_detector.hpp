// ContactDetector: debounced, hysteretic contact detection on one fingertip's tactile load
// (the Σ of centreOfForce, tactile_centroid.hpp), so that one noisy frame does not stop a
// finger (seed §6.1 step 3, §7.2.2).
//
//   contact  once load ≥ on_load  for debounce_frames frames in a row;
//   released once load < off_load for debounce_frames frames in a row   (off_load < on_load).
//
// Units: raw Tekscan load units (Σ of 8-bit sensel values above the noise floor), frames.
// Real-time safe: the constructor validates the configuration and throws InvalidInput naming
// the field; update() is noexcept, constant time and allocation-free.
#pragma once

namespace graspd::online {

struct ContactDetectorConfig {
  // Raw units summed over the 4 × 4 region. ASSUMED nominal values: the seed gives no
  // thresholds; tune them per sensor from its idle and touching loads.
  double on_load = 60.0;
  double off_load = 25.0;   // < on_load: the hysteresis band keeps a light touch in contact
  int debounce_frames = 3;  // ≥ 1 frames; each frame of debounce adds one frame of latency
};

class ContactDetector {
 public:
  using Config = ContactDetectorConfig;
  explicit ContactDetector(Config config = Config{});

  // Feeds one frame's load; returns whether the finger is in contact after it. A non-finite
  // load argues for neither state (the streak restarts).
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

}  // namespace graspd::online
