// Loading plugins: each failure names the plugin and the cause; lifecycle transitions are
// enforced; configure refuses bad parameters naming the key.
#include <catch2/catch.hpp>

#include "driver_test_support.hpp"

using namespace graspd;
using drivers::LifecycleState;

TEST_CASE("Plugin loading fails clearly: wrong name, not a plugin, wrong ABI, missing kind", "[drivers]") {
  CHECK_THROWS_WITH(loader::DriverPlugin::load("nosuch", {loader::defaultPluginDirectory()}),
                    Catch::Contains("driver plugin 'nosuch': no libgraspd_driver_nosuch.so in the plugin directories"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load("/nonexistent/libx.so", {}),
                    Catch::Contains("driver plugin '/nonexistent/libx.so':") && Catch::Contains("No such file"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load(TEST_PLUGIN_NO_SYMBOLS, {}),
                    Catch::Contains("missing symbol graspd_driver_abi_version"));
  CHECK_THROWS_WITH(loader::DriverPlugin::load(TEST_PLUGIN_OLD_ABI, {}),
                    Catch::Contains("built for driver ABI 0, this graspd uses 2; rebuild the plugin"));
  const auto plugin = loader::DriverPlugin::load("tekscan", {loader::defaultPluginDirectory()});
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
