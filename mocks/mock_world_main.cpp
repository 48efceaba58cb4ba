// mock_world: the simulated world as a process. Usage: mock_world --config FILE
// Prints its endpoints, one per line ("hand unix:/…", "arm 127.0.0.1:PORT", "tactile …",
// "control …"), then "ready", and runs until SIGINT or SIGTERM.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <exception>

#include "mocks/mock_world.hpp"

namespace {
volatile std::sig_atomic_t stop_requested = 0;
void onSignal(int) { stop_requested = 1; }
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::strcmp(argv[1], "--config") != 0) {
    std::fprintf(stderr, "usage: mock_world --config FILE\n");
    return 2;
  }
  try {
    const graspd::mocks::WorldConfig config = graspd::mocks::loadWorldConfig(argv[2]);
    graspd::mocks::MockWorld world(config);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    world.start();
    for (int waited = 0; world.schedulingReport().empty() && waited < 1000; ++waited) usleep(1000);
    std::printf("scheduling %s\n", world.schedulingReport().c_str());
    std::printf("hand %s\narm %s\ntactile %s\ncontrol %s\nready\n", world.handEndpoint().c_str(),
                world.armEndpoint().c_str(), world.tactileEndpoint().c_str(), world.controlEndpoint().c_str());
    std::fflush(stdout);
    while (stop_requested == 0) pause();
    world.stop();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mock_world: %s\n", e.what());
    return 1;
  }
}
