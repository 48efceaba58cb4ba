// SampleCheck: is a driver's sample inside the device's model? Every sample is checked before
// the loop uses it (design.md, "Samples are checked before use"); a value outside is a
// `bad_sample` fault naming the device, the field, the index and the value (docs/faults.md,
// "Plausibility of samples", quotes these bounds):
//
//   hand     joint count = the hand model's; link angles q and motor angles θ finite and inside
//            the hand file's joint limits widened by angle_tolerance; torques τ finite and
//            |τ| ≤ torque_range (the torque sensors' range)
//   arm      joint angles finite and inside the arm's joint limits; the wrist position finite
//            and within limits.workspace's radius + workspace_margin of its centre; the
//            orientation a unit quaternion, |‖q‖ − 1| ≤ quaternion_tolerance
//   tactile  the frame's rows and columns those of the sheet (when configured), as many
//            fingertip regions as the hand has fingers, every fingertip sensel ≤ max_count
//
// Units: rad, N·m, m, raw tactile counts. Frames: the arm's pose in {W}.
// Real-time: every check is noexcept, allocation-free and O(joints + sensels of the regions).
#pragma once

#include <array>

#include "control/loop_interface.hpp"
#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"

namespace graspd::control {

struct SampleBounds {
  int joints = 0;                     // the hand model's joint count
  JointArray lower{}, upper{};        // rad, the hand file's joint limits
  double angle_tolerance = 0.05235987755982988;  // rad (3°): encoders and motors may read a little past a
                                      //   limit (joint error 1.5°, the motor's spring deflection)
  double torque_range = 3.0;          // N·m, what the joint torque sensors can measure
  int arm_joints = drivers::kMaxArmJoints;
  // rad; by default one turn each way (the configuration gives the arm's own)
  std::array<double, drivers::kMaxArmJoints> arm_lower{-6.3, -6.3, -6.3, -6.3, -6.3, -6.3, -6.3};
  std::array<double, drivers::kMaxArmJoints> arm_upper{6.3, 6.3, 6.3, 6.3, 6.3, 6.3, 6.3};
  std::array<double, 3> workspace_center{0.0, 0.0, 0.3};  // m, {W}
  double workspace_reach = 1.0;       // m: limits.workspace's radius + the margin
  double quaternion_tolerance = 1e-3; // |‖q‖ − 1|
  int tactile_rows = 0, tactile_cols = 0;  // the sheet's size; 0: not checked
  int fingers = 0;                    // fingertip regions expected
  int tactile_max_count = 255;        // raw counts a sensel can report
};

class SampleCheck {
 public:
  // Throws online::InvalidInput naming the field for bounds that are not finite or ordered.
  explicit SampleCheck(const SampleBounds& bounds);

  // Each returns a detail with field None when the sample is inside the model.
  [[nodiscard]] FaultDetail checkHand(const drivers::HandSample& sample) const noexcept;
  [[nodiscard]] FaultDetail checkArm(const drivers::ArmSample& sample) const noexcept;
  [[nodiscard]] FaultDetail checkTactile(const drivers::TactileSample& sample) const noexcept;
  const SampleBounds& bounds() const noexcept { return bounds_; }

 private:
  SampleBounds bounds_;
};

}  // namespace graspd::control
