// JointLayout: the one layout of per-joint vectors across graspd — joint angles q, motor
// positions θ, joint torques τ, motor commands: finger after finger, finger f's n_a(f)
// actuated joints at [offset(f), offset(f) + jointsOf(f)). The flexible-joint law, contact
// stop, HandModel and the hand drivers all index joints this way.
//
// Fixed size (at most kMaxFingers fingers of at most kMaxJointsPerFinger joints), so it can be
// copied into real-time objects; every accessor is noexcept and constant time. Construction
// validates and throws InvalidInput naming the field.
#pragma once

#include <array>
#include <span>
#include <string>

namespace graspd::online {

class JointLayout {
 public:
  static constexpr int kMaxFingers = 8;
  static constexpr int kMaxJointsPerFinger = 4;  // FingerKinematics::kMaxActuated

  JointLayout() = default;  // no fingers
  // joints_per_finger[f] = n_a(f), each in 1 … kMaxJointsPerFinger, at most kMaxFingers
  // entries. `field` names the configuration entry in error messages.
  explicit JointLayout(std::span<const int> joints_per_finger,
                       const std::string& field = "joints_per_finger");

  int fingerCount() const noexcept { return fingers_; }
  int jointCount() const noexcept { return offsets_[fingers_]; }
  int offset(int finger) const noexcept { return offsets_[finger]; }
  int jointsOf(int finger) const noexcept { return offsets_[finger + 1] - offsets_[finger]; }

  // Finger f's entries of a vector laid out this way (the vector must have jointCount()).
  template <class T>
  std::span<T> fingerSlice(std::span<T> all, int finger) const noexcept {
    return all.subspan(static_cast<std::size_t>(offset(finger)),
                       static_cast<std::size_t>(jointsOf(finger)));
  }

  bool operator==(const JointLayout&) const = default;

 private:
  int fingers_ = 0;
  std::array<int, kMaxFingers + 1> offsets_{};
};

}  // namespace graspd::online
