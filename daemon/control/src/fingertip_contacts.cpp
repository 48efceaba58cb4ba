// Each finger's tactile contact for the control loop; see fingertip_contacts.hpp.
#include "control/fingertip_contacts.hpp"

#include <algorithm>

namespace graspd::control {

FingertipContacts::FingertipContacts(const online::HandModel& hand,
                                     const online::FingertipCloud& cloud,
                                     FingertipContactSettings settings)
    : layout_(hand.jointLayout()), settings_(settings), map_(cloud) {
  for (const online::FingerModel& model : hand.fingers) fingers_.emplace_back(model);
  detectors_.assign(fingers_.size(), online::ContactDetector(settings.detector));
  centres_.assign(fingers_.size(), online::CentreOfForce{});
  last_valid_ = centres_;
  point_seen_.assign(fingers_.size(), 0);
  in_hand_.assign(fingers_.size(), online::Vector3::Zero());
  in_tip_.assign(fingers_.size(), online::Vector3::Zero());
}

void FingertipContacts::updateTactile(const drivers::TactileSample& sample) noexcept {
  const int n = std::min(fingerCount(), sample.fingertip_count);
  for (int f = 0; f < n; ++f) {
    const auto k = static_cast<std::size_t>(f);
    centres_[k] = online::centreOfForce(std::span<const std::uint8_t, online::kSensels>(sample.fingertips[k]),
                                        settings_.noise_floor, settings_.geometry);
    (void)detectors_[k].update(centres_[k].load);
    if (centres_[k].valid) {
      last_valid_[k] = centres_[k];
      point_seen_[k] = 1;
    }
  }
}

void FingertipContacts::updateKinematics(std::span<const double> q) noexcept {
  for (int f = 0; f < fingerCount(); ++f) {
    const auto k = static_cast<std::size_t>(f);
    (void)fingers_[k].update(layout_.fingerSlice(q, f));
    const online::CentreOfForce& c = last_valid_[k];
    in_tip_[k] = map_.nodePosition(map_.nodeFor(c.x, c.y));
    in_hand_[k] = online::contactPointInHand(fingers_[k], map_, c.x, c.y);
  }
}

void FingertipContacts::resetDetectors() noexcept {
  for (online::ContactDetector& d : detectors_) d.reset();
  std::fill(point_seen_.begin(), point_seen_.end(), 0);
}

}  // namespace graspd::control
