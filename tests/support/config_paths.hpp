// Paths of the repository's configuration files, for tests.
#pragma once

#include <string>

namespace graspd::testing {

inline std::string configPath(const std::string& relative) {
  return std::string(GRASPD_SOURCE_DIR) + "/config/" + relative;
}

}  // namespace graspd::testing
