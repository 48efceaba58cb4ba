// HandConfig: a hand model read from a JSON configuration file (config/hands/*.json): the
// fingers as modified-DH chains with their base transforms, joint limits, stiffness, torque
// limits and link masses; and the fingertip point cloud with its tactile corner sensels.
//
// Units in the files: m, rad (keys ending in _deg are degrees, converted here), kg, N·m/rad,
// N·m. Every error is an InvalidInput naming the file's field; nothing is half-loaded.
#pragma once

#include <string>
#include <vector>

#include "planner_core/finger_kinematics.hpp"
#include "planner_core/fingertip_mapping.hpp"

namespace graspd::config {

struct JointConfig {
  std::string name;
  double lower = 0.0;         // rad
  double upper = 0.0;         // rad
  double stiffness = 0.0;     // N·m/rad
  double torque_limit = 0.0;  // N·m
};

struct HandConfig {
  std::vector<std::string> finger_names;
  std::vector<planner::FingerModel> fingers;  // same chain, each with its base transform
  std::vector<JointConfig> joints;            // per actuated joint of one finger
};

HandConfig loadHandConfig(const std::string& path);
planner::FingertipCloud loadFingertipCloud(const std::string& path);

}  // namespace graspd::config
