// The default mock world (config/sim/mock_world.yaml) with endpoints private to this test process,
// so tests running in parallel never share a socket; its physics the given engine.
#pragma once

#include <unistd.h>

#include <atomic>
#include <string>

#include "mocks/world_config.hpp"
#include "support/config_paths.hpp"

namespace graspd::testing {

inline mocks::WorldConfig privateWorldConfig(mocks::PhysicsEngine engine = mocks::PhysicsEngine::Penalty) {
  static std::atomic<int> counter{0};
  mocks::WorldConfig config = mocks::loadWorldConfig(std::string(GRASPD_SOURCE_DIR) + "/config/sim/mock_world.yaml");
  config.engine = engine;
  config.endpoints.hand = "unix:/tmp/graspd-test-hand-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".sock";
  config.endpoints.arm = config.endpoints.tactile = config.endpoints.control = "127.0.0.1:0";
  return config;
}

}  // namespace graspd::testing
