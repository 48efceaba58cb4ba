// Loading plugins: each failure names the plugin and the cause; no plugin directory is compiled
// into graspd and one where others may write is refused; lifecycle transitions are enforced;
// configure refuses bad parameters naming the key.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "daemon/scratch_directory.hpp"
#include "driver_test_support.hpp"

using namespace graspd;
using drivers::LifecycleState;

TEST_CASE("Plugin loading fails clearly: wrong name, not a plugin, wrong ABI, missing kind", "[drivers]") {
  CHECK_THROWS_WITH(loader::DriverPlugin::load("nosuch", loader::defaultPluginDirectories()),
                    Catch::Contains("driver plugin 'nosuch': no libgraspd_driver_nosuch.so in the plugin directories"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load("/nonexistent/libx.so", {}),
                    Catch::Contains("driver plugin '/nonexistent/libx.so':") && Catch::Contains("No such file"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load(TEST_PLUGIN_NO_SYMBOLS, {}),
                    Catch::Contains("missing symbol graspd_driver_abi_version"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load(TEST_PLUGIN_OLD_ABI, {}),
                    Catch::Contains("built for driver ABI 0, this graspd uses 2; rebuild the plugin"));
  const auto plugin = loader::DriverPlugin::load("tekscan", loader::defaultPluginDirectories());
  CHECK_THROWS_WITH(plugin.create("hand"), Catch::Contains("has no driver of kind 'hand'"));
  CHECK(plugin.create("tactile")->kind() == drivers::DeviceKind::Tactile);
}

TEST_CASE("Lifecycle transitions are enforced and bad parameters are named", "[drivers]") {
  auto driver = testing::loadDriver("tekscan", "tactile");
  CHECK(driver->state() == LifecycleState::Unconfigured);
  CHECK_THAT(driver->activate().message, Catch::Equals("activate is not allowed in state unconfigured"));
  CHECK_THAT(driver->configure({{"regions", "0,0"}}).message, Catch::Equals("parameter endpoint: required, not given"));
  CHECK_THAT(driver->configure({{"endpoint", "localhost"}, {"regions", "0,0"}}).message,
             Catch::Contains("parameter endpoint: expected host:port"));
  CHECK_THAT(driver->configure({{"endpoint", "127.0.0.1:1"}, {"regions", "0,0;x"}}).message,
             Catch::Contains("parameter regions: expected 'row,col;row,col;…'"));
  CHECK_THAT(driver->configure({{"endpoint", "127.0.0.1:1"}, {"regions", "0,0"}, {"stale_after_ms", "-3"}}).message,
             Catch::Contains("parameter stale_after_ms: expected an integer in [1, 60000], got '-3'"));
  CHECK_THAT(driver->configure({{"endpoint", "127.0.0.1:1"}, {"regions", "0,0"}, {"stale_afer_ms", "3"}}).message,
             Catch::Equals("parameter stale_afer_ms: unknown parameter for this driver"));
  CHECK(driver->state() == LifecycleState::Unconfigured);  // nothing half-configured
  REQUIRE(driver->configure({{"endpoint", "127.0.0.1:1"}, {"regions", "0,0"}}).ok);
  CHECK(driver->state() == LifecycleState::Inactive);
  CHECK_FALSE(driver->recover().ok);  // only from fault
  REQUIRE(driver->enterFault("test").ok);
  CHECK(driver->state() == LifecycleState::Fault);
  CHECK(driver->faultCause() == "test");
  REQUIRE(driver->recover().ok);
  CHECK(driver->state() == LifecycleState::Inactive);
  CHECK(driver->shutdown().ok);
  CHECK(driver->state() == LifecycleState::Finalized);
  auto hand = testing::loadDriver("dlr_hit2", "hand");
  CHECK_THAT(hand->configure({{"endpoint", "unix:/tmp/x"}, {"motor_position_base", "0x201"}}).message,
             Catch::Contains("parameter id map: ids overlap: joint_position_base and motor_position_base"));
}

TEST_CASE("No plugin directory is compiled into graspd, and a plugin where others may write is refused naming it", "[drivers]") {
  // The build tree's plugins are found from the executable, not from a path in it.
  std::ifstream in(GRASPD_EXECUTABLE, std::ios::binary);
  const std::string binary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(binary.size() > 100000);
  CHECK(binary.find(GRASPD_BUILD_PLUGIN_DIR) == std::string::npos);
  CHECK(loader::defaultPluginDirectories() == std::vector<std::string>{GRASPD_BUILD_PLUGIN_DIR});

  // A copy of a built plugin in a folder of this test's own.
  testing::ScratchDirectory dir("plugins");
  const std::string plugin = dir.file("libgraspd_driver_tekscan.so");
  std::filesystem::copy_file(std::string(GRASPD_BUILD_PLUGIN_DIR) + "/libgraspd_driver_tekscan.so", plugin);
  REQUIRE(::chmod(dir.path().c_str(), 0755) == 0);
  REQUIRE(::chmod(plugin.c_str(), 0644) == 0);
  CHECK(loader::DriverPlugin::load("tekscan", {dir.path()}).path() == plugin);
  REQUIRE(::chmod(dir.path().c_str(), 0777) == 0);  // anyone may put a library there
  CHECK_THROWS_WITH(loader::DriverPlugin::load("tekscan", {dir.path()}),
                    Catch::Contains("the plugin directory '" + dir.path() + "' may be written by every user"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load(plugin, {}), Catch::Contains("may be written by every user"));
  REQUIRE(::chmod(dir.path().c_str(), 0755) == 0);
  REQUIRE(::chmod(plugin.c_str(), 0666) == 0);  // anyone may replace the library
  CHECK_THROWS_WITH(loader::DriverPlugin::load("tekscan", {dir.path()}),
                    Catch::Contains("the file '" + plugin + "' may be written by every user"));
  REQUIRE(::chmod(plugin.c_str(), 0644) == 0);
  if (::geteuid() == 0) {  // only root can give the folder away
    REQUIRE(::chown(dir.path().c_str(), 4242, 4242) == 0);
    CHECK_THROWS_WITH(loader::DriverPlugin::load("tekscan", {dir.path()}),
                      Catch::Contains("is owned by uid 4242, neither root nor graspd's user"));
    REQUIRE(::chown(dir.path().c_str(), 0, 0) == 0);
  }
}
