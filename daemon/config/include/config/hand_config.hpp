// HandConfig: a hand model read from a YAML or JSON configuration file (config/hands/*.yaml):
// the fingers as modified-DH chains with their base transforms, joint limits, stiffness, torque
// limits, link masses, the link and palm sample points and the abduction ordering the planner
// keeps; and the fingertip point cloud with its tactile corner sensels (JSON).
//
// Units in the files: m, rad (keys ending in _deg are degrees, converted here), kg, N·m/rad,
// N·m. Every error is an InvalidInput naming the file's field; nothing is half-loaded.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner_online/finger_kinematics.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/hand_model.hpp"

namespace graspd::config {

struct JointConfig {
  std::string name;
  double lower = 0.0;         // rad
  double upper = 0.0;         // rad
  double stiffness = 0.0;     // N·m/rad
  double torque_limit = 0.0;  // N·m
};

// What the hand's sensors and motors can do, for the loop's checks (`sensors` in the hand file).
struct HandSensorConfig {
  double torque_range = 3.0;          // N·m: |τ| the joint torque sensors measure (beyond: bad_sample)
  double motor_tracking_error = 0.0873;  // rad (5°): a motor this far from its command …
  double link_tracking_error = 0.349;    // rad (20°): … or a free link this far from its motor …
  double tracking_time = 0.3;            // s: … for this long is a tracking fault naming the joint
};

struct HandConfig {
  online::HandModel model;          // fingers (same chain, each with its base), limits, points
  std::vector<JointConfig> joints;  // per actuated joint of one finger
  HandSensorConfig sensors;
  // The fingertip's surface point cloud (`fingertip_cloud`, a path relative to the hand file),
  // shared by the tactile mapping; its contact centroid is the chain's `tip`.
  std::optional<online::FingertipCloud> fingertip_cloud;
};

HandConfig loadHandConfig(const std::string& path);
online::FingertipCloud loadFingertipCloud(const std::string& path);

// Every actuated joint's torque limit (N·m), finger by finger in the hand's joint order.
std::vector<double> jointTorqueLimits(const HandConfig& hand);

}  // namespace graspd::config
