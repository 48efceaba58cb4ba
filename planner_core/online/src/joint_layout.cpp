// The flat joint layout; see joint_layout.hpp.
#include "planner_online/joint_layout.hpp"

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

JointLayout::JointLayout(std::span<const int> joints_per_finger, const std::string& field) {
  if (joints_per_finger.size() > static_cast<std::size_t>(kMaxFingers))
    throw InvalidInput(field, "at most " + std::to_string(kMaxFingers) + " fingers, got " +
                                  std::to_string(joints_per_finger.size()));
  fingers_ = static_cast<int>(joints_per_finger.size());
  for (int f = 0; f < fingers_; ++f) {
    const int n = joints_per_finger[static_cast<std::size_t>(f)];
    if (n < 1 || n > kMaxJointsPerFinger)
      throw InvalidInput(field + "[" + std::to_string(f) + "]",
                         "must be 1 … " + std::to_string(kMaxJointsPerFinger) + " joints, got " +
                             std::to_string(n));
    offsets_[f + 1] = offsets_[f] + n;
  }
}

}  // namespace graspd::online
