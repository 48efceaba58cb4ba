// Loads the plugin built outside the tree (tests/drivers/external_plugin, against the installed
// package) through graspd's loader and runs it through its lifecycle. Usage:
// test_external_plugin PATH_TO_PLUGIN
#include <cstdio>

#include "drivers/tactile_driver.hpp"
#include "loader/plugin_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    auto driver = graspd::loader::DriverPlugin::load(argv[1], {}).create("tactile");
    if (!driver->configure({{"level", "42"}}).ok || !driver->activate().ok) return 1;
    graspd::drivers::TactileSample sample;
    const auto status = static_cast<graspd::drivers::TactileDriver&>(*driver).read(sample);
    std::printf("external plugin: %s, fingertip 0 sensel 0 = %d\n", graspd::drivers::toString(status), sample.fingertips[0][0]);
    return status == graspd::drivers::CycleStatus::Ok && sample.fingertips[0][15] == 42 ? 0 : 1;
  } catch (const std::exception& e) {
    std::printf("%s\n", e.what());
    return 1;
  }
}
