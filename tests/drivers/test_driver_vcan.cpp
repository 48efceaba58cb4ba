// The DLR/HIT II driver on a real SocketCAN interface (vcan0) when the machine has one: the
// same encoder, decoder and I/O code as over SOCK_SEQPACKET. Without vcan0 (no vcan module or
// no privileges, as on CI) the test says so and CTest reports it skipped.
#include <net/if.h>

#include <cstdio>

#include <catch2/catch.hpp>

#include "driver_test_support.hpp"

using namespace graspd;

TEST_CASE("DLR/HIT II driver over vcan0", "[drivers][vcan]") {
  if (if_nametoindex("vcan0") == 0) {
    std::printf("vcan0 unavailable: skipped (modprobe vcan; ip link add vcan0 type vcan; ip link set vcan0 up)\n");
    return;
  }
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.endpoints.hand = "vcan0";
  mocks::MockWorld world(config);
  world.start();
  auto driver = testing::loadDriver("dlr_hit2", "hand");
  REQUIRE(driver->configure({{"endpoint", "vcan0"}}).ok);
  REQUIRE(driver->activate().ok);
  drivers::HandSample sample;
  auto& hand = static_cast<drivers::HandDriver&>(*driver);
  CHECK(testing::waitFor([&] { return hand.read(sample) == drivers::CycleStatus::Ok; }, 3000) >= 0);
  CHECK(sample.joint_count == 15);
  REQUIRE(world.inject("can_error") == "ok");
  CHECK(testing::waitFor([&] { return hand.read(sample) == drivers::CycleStatus::Fault; }, 1000) >= 0);
  CHECK(driver->shutdown().ok);
}
