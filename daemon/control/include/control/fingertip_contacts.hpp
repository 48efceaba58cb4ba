// FingertipContacts: each finger's tactile contact as the control loop sees it — the centre of
// force of its 4 × 4 region (tactile_centroid.hpp), debounced contact (contact_detector.hpp), and
// the contact point: the fingertip cloud node under the centroid (eq. 6.1, fingertip_mapping.hpp)
// carried into the hand frame by the finger's kinematics at the measured joint angles.
//
// Frames and units: points in {H} and in the fingertip frame (the finger's last DH frame), m;
// centroids in array coordinates, m; loads raw Tekscan units.
// Real-time: construction builds the mapping table (allocates, may throw InvalidInput); the
// update calls are noexcept and allocation-free.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "drivers/tactile_driver.hpp"
#include "planner_online/contact_detector.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/hand_model.hpp"
#include "planner_online/tactile_centroid.hpp"

namespace graspd::control {

struct FingertipContactSettings {
  online::ContactDetectorConfig detector;  // on/off loads and debounce frames
  std::uint8_t noise_floor = 8;            // raw units subtracted from every sensel
  online::TactileGeometry geometry;        // sensel pitch
};

class FingertipContacts {
 public:
  FingertipContacts(const online::HandModel& hand, const online::FingertipCloud& cloud,
                    FingertipContactSettings settings);

  int fingerCount() const noexcept { return static_cast<int>(fingers_.size()); }
  // A new tactile frame: loads, centroids and the debounced contacts.
  void updateTactile(const drivers::TactileSample& sample) noexcept;
  // The finger chains at the measured joint angles, and the contact points under the centroids.
  void updateKinematics(std::span<const double> q) noexcept;
  void resetDetectors() noexcept;

  bool contact(int f) const noexcept { return detectors_[static_cast<std::size_t>(f)].inContact(); }
  const online::CentreOfForce& centre(int f) const noexcept { return centres_[static_cast<std::size_t>(f)]; }
  // The contact point stays at the last frame with a valid centre of force: a light touch that
  // dips under the noise floor keeps its point. pointValid: one was seen since the last reset.
  bool pointValid(int f) const noexcept { return point_seen_[static_cast<std::size_t>(f)] != 0; }
  const online::Vector3& pointInHand(int f) const noexcept { return in_hand_[static_cast<std::size_t>(f)]; }
  const online::Vector3& pointInTip(int f) const noexcept { return in_tip_[static_cast<std::size_t>(f)]; }
  const online::FingerKinematics& finger(int f) const noexcept { return fingers_[static_cast<std::size_t>(f)]; }

 private:
  online::JointLayout layout_;
  FingertipContactSettings settings_;
  std::vector<online::FingerKinematics> fingers_;
  online::FingertipMap map_;
  std::vector<online::ContactDetector> detectors_;
  std::vector<online::CentreOfForce> centres_, last_valid_;
  std::vector<char> point_seen_;
  std::vector<online::Vector3> in_hand_, in_tip_;
};

}  // namespace graspd::control
