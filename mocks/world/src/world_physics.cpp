// The physics back end the world config names (see world_physics.hpp).
#include "mocks/world_physics.hpp"

#include "mocks/mujoco_simulation.hpp"
#include "mocks/world_simulation.hpp"

namespace graspd::mocks {

std::unique_ptr<WorldPhysics> makeWorldPhysics(const WorldConfig& config) {
  if (config.engine == PhysicsEngine::Mujoco) return std::make_unique<MujocoSimulation>(config);
  return std::make_unique<WorldSimulation>(config);
}

}  // namespace graspd::mocks
