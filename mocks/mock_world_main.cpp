// mock_world: the simulated world as a process.
//   mock_world --config FILE [--engine penalty|mujoco]     run the world
//   mock_world --config FILE --write-model OUT.xml         write the MuJoCo model and exit
// Running, it prints what its thread got of its priority, its endpoints, one per line ("hand
// unix:/…", "arm 127.0.0.1:PORT", "tactile …", "control …"), its engine, then "ready", and runs
// until SIGINT or SIGTERM. --engine overrides the config's physics.engine. The written model
// (mjcf_model.hpp) is what the MuJoCo engine compiles: MuJoCo's own `simulate` opens it.
#include <csignal>
#include <cstdio>
#include <exception>
#include <fstream>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "mocks/mjcf_model.hpp"
#include "mocks/mock_world.hpp"

namespace {
volatile std::sig_atomic_t stop_requested = 0;
void onSignal(int) { stop_requested = 1; }

int writeModel(const graspd::mocks::WorldConfig& config, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  out << graspd::mocks::mjcfFromWorld(config);
  out.close();
  if (!out) {
    std::fprintf(stderr, "mock_world: --write-model: cannot write '%s'\n", path.c_str());
    return 1;
  }
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app("mock_world: the simulated hand, arm, object and tactile sheet, on graspd's three protocols");
  std::string config_path, engine, model_path;
  app.add_option("--config", config_path, "the world's YAML file (config/sim/mock_world.yaml)")->required();
  app.add_option("--engine", engine, "the physics engine, over the config's physics.engine")->check(CLI::IsMember({"penalty", "mujoco"}));
  app.add_option("--write-model", model_path, "write the scene's MuJoCo model (MJCF) to this file and exit");
  CLI11_PARSE(app, argc, argv);
  try {
    graspd::mocks::WorldConfig config = graspd::mocks::loadWorldConfig(config_path);
    if (!engine.empty()) config.engine = engine == "mujoco" ? graspd::mocks::PhysicsEngine::Mujoco : graspd::mocks::PhysicsEngine::Penalty;
    if (!model_path.empty()) return writeModel(config, model_path);
    graspd::mocks::MockWorld world(config);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    world.start();
    for (int waited = 0; world.schedulingReport().empty() && waited < 1000; ++waited) usleep(1000);
    std::printf("scheduling %s\n", world.schedulingReport().c_str());
    std::printf("hand %s\narm %s\ntactile %s\ncontrol %s\nengine %s\nready\n", world.handEndpoint().c_str(),
                world.armEndpoint().c_str(), world.tactileEndpoint().c_str(), world.controlEndpoint().c_str(),
                std::string(graspd::mocks::toString(config.engine)).c_str());
    std::fflush(stdout);
    while (stop_requested == 0) pause();
    world.stop();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mock_world: %s\n", e.what());
    return 1;
  }
}
