// Each driver against the simulated world over real sockets on loopback: connect, stream,
// command, lose and regain the link, stale detection within its bound, and each injected fault
// seen as the documented status. Per-cycle calls are checked allocation-free.
#include <sys/socket.h>

#include <array>
#include <cmath>

#include <catch2/catch.hpp>

#include "driver_test_support.hpp"
#include "support/allocation_guard.hpp"
#include "wire/arm_protocol.hpp"

using namespace graspd;
using drivers::CycleStatus;
using testing::counter;
using testing::waitFor;

namespace {

constexpr int kConnectMs = 3000;  // generous: CI machines are shared and sanitised

drivers::TactileDriver& tactile(loader::DriverHandle& d) { return static_cast<drivers::TactileDriver&>(*d); }
drivers::ArmDriver& arm(loader::DriverHandle& d) { return static_cast<drivers::ArmDriver&>(*d); }
drivers::HandDriver& hand(loader::DriverHandle& d) { return static_cast<drivers::HandDriver&>(*d); }

}  // namespace

TEST_CASE("Tekscan driver: streams, goes stale within its bound, reconnects, counts corruption, faults", "[drivers][integration]") {
  mocks::MockWorld world(testing::privateWorldConfig());
  world.start();
  auto driver = testing::loadDriver("tekscan", "tactile");
  REQUIRE(driver->configure({{"endpoint", world.tactileEndpoint()}, {"regions", "2,0;2,4;2,8;2,12;2,16"},
                             {"stale_after_ms", "50"}, {"reconnect_initial_ms", "10"}, {"reconnect_max_ms", "100"}}).ok);
  REQUIRE(driver->activate().ok);
  auto sample = std::make_unique<drivers::TactileSample>();
  auto status = [&] { return tactile(driver).read(*sample); };
  REQUIRE(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  CHECK(sample->rows == 8);
  CHECK(sample->cols == 20);
  CHECK(sample->fingertip_count == 5);
  {
    graspd::testing::AllocationGuard guard;
    for (int i = 0; i < 100; ++i) (void)tactile(driver).read(*sample);
    CHECK(guard.allocations() == 0);
  }
  SECTION("silence: Stale within stale_after_ms plus one frame period and scheduling slack") {
    REQUIRE(world.inject("silence tactile on") == "ok");
    const double waited = waitFor([&] { return status() == CycleStatus::Stale; }, 1000);
    CHECK(waited >= 0);
    CHECK(waited <= 50 + 5 + 60);
    REQUIRE(world.inject("silence tactile off") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, 1000) >= 0);
  }
  SECTION("disconnect: Stale, then a reconnect with back-off brings Ok back") {
    REQUIRE(world.inject("disconnect tactile 300") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Stale; }, 1000) >= 0);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
    CHECK(counter(driver->diagnostics(), "connects") >= 2);
    CHECK(counter(driver->diagnostics(), "disconnects") >= 1);
  }
  SECTION("corrupted bytes are counted, good frames keep flowing") {
    REQUIRE(world.inject("corrupt tactile 0.3") == "ok");
    CHECK(waitFor([&] {
            const auto d = driver->diagnostics();
            return counter(d, "bad_crc") + counter(d, "bad_magic") + counter(d, "bad_version") + counter(d, "oversize_length") >= 5;
          }, 3000) >= 0);
    CHECK(status() == CycleStatus::Ok);
    REQUIRE(world.inject("corrupt tactile 0") == "ok");
  }
  SECTION("dropped frames show as counted sequence gaps") {
    REQUIRE(world.inject("drop tactile 0.3") == "ok");
    CHECK(waitFor([&] { return counter(driver->diagnostics(), "sequence_gap") >= 3; }, 3000) >= 0);
    CHECK(status() == CycleStatus::Ok);  // at 200 Hz, a lost frame is not a 50 ms silence
  }
  SECTION("a delayed stream is a silence of the delay at its onset, then flows again") {
    REQUIRE(world.inject("delay tactile 200") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Stale; }, 1000) >= 0);
    // The receive stamp is graspd's own: once the late frames arrive, data is fresh again
    // (the bridge's clock cannot be compared with graspd's, see docs/protocols.md).
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, 1000) >= 0);
  }
  SECTION("a truncated frame drops the connection; the driver reconnects") {
    const auto connects = counter(driver->diagnostics(), "connects");
    REQUIRE(world.inject("truncate tactile") == "ok");
    CHECK(waitFor([&] { return counter(driver->diagnostics(), "connects") > connects && status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  }
  SECTION("a bridge status other than ok is a Fault until recover") {
    REQUIRE(world.inject("bridge_status sensor_lost") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Fault; }, 1000) >= 0);
    CHECK_THAT(driver->diagnostics().fault, Catch::Contains("bridge reports sensor_lost"));
    REQUIRE(driver->enterFault("tactile: bridge sensor lost").ok);
    CHECK(status() == CycleStatus::Fault);  // not active
    REQUIRE(driver->recover().ok);
    REQUIRE(driver->activate().ok);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  }
  CHECK(driver->shutdown().ok);
}

TEST_CASE("PA10 driver: state streams, a pose command moves the arm at its speed limit, faults and disconnects", "[drivers][integration]") {
  mocks::MockWorld world(testing::privateWorldConfig());
  world.start();
  auto driver = testing::loadDriver("pa10", "arm");
  REQUIRE(driver->configure({{"endpoint", world.armEndpoint()}, {"stale_after_ms", "50"}, {"reconnect_initial_ms", "10"}}).ok);
  REQUIRE(driver->activate().ok);
  drivers::ArmSample sample;
  auto status = [&] { return arm(driver).read(sample); };
  REQUIRE(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  CHECK(sample.pose.position[0] == Approx(0.30));  // the config's start pose
  {
    graspd::testing::AllocationGuard guard;
    for (int i = 0; i < 100; ++i) (void)arm(driver).read(sample);
    CHECK(arm(driver).hold() == CycleStatus::Ok);
    CHECK(guard.allocations() == 0);
  }
  SECTION("a pose command arrives at the target no faster than max_speed") {
    drivers::WristPose target;
    target.position = {0.30, 0.05, 0.45};  // 5 cm away
    const std::int64_t start = rt::monotonicNowNs();
    REQUIRE(arm(driver).commandPose(target, 0.25, 1.0) == CycleStatus::Ok);
    REQUIRE(waitFor([&] { return status() == CycleStatus::Ok && std::fabs(sample.pose.position[1] - 0.05) < 1e-9 &&
                                 sample.mode == drivers::ArmMode::Holding; }, 3000) >= 0);
    const double elapsed = static_cast<double>(rt::monotonicNowNs() - start) * 1e-9;
    CHECK(elapsed >= 0.05 / 0.25 * 0.95);  // 0.2 s at 0.25 m/s, less one state period of slack
    CHECK(sample.command_sequence >= 1);
    CHECK(arm(driver).stop() == CycleStatus::Ok);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && sample.mode == drivers::ArmMode::Stopped; }, 1000) >= 0);
  }
  SECTION("bad commands are refused without being sent") {
    drivers::WristPose bad;
    bad.orientation = {1, 1, 0, 0};  // not a unit quaternion
    CHECK(arm(driver).commandPose(bad, 0.1, 0.5) == CycleStatus::InvalidCommand);
    CHECK(arm(driver).commandPose(drivers::WristPose{}, 0.0, 0.5) == CycleStatus::InvalidCommand);
    std::array<drivers::TrajectoryPoint, 2> backwards = {drivers::TrajectoryPoint{1.0, {}}, drivers::TrajectoryPoint{0.5, {}}};
    CHECK(arm(driver).commandTrajectory(backwards) == CycleStatus::InvalidCommand);
  }
  SECTION("a trajectory is followed to its last point") {
    std::array<drivers::TrajectoryPoint, 2> points{};
    points[0] = {0.1, {{0.31, 0.0, 0.45}, {1, 0, 0, 0}}};
    points[1] = {0.2, {{0.32, 0.0, 0.45}, {1, 0, 0, 0}}};
    REQUIRE(arm(driver).commandTrajectory(points) == CycleStatus::Ok);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && std::fabs(sample.pose.position[0] - 0.32) < 1e-6; }, 3000) >= 0);
  }
  SECTION("an arm fault is a Fault naming its code") {
    REQUIRE(world.inject("arm_fault 7") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Fault; }, 1000) >= 0);
    CHECK_THAT(driver->diagnostics().fault, Catch::Contains("fault code 7"));
    // Reset on the arm's side, recover on graspd's: the arm answers commands again.
    REQUIRE(world.inject("clear") == "ok");
    REQUIRE(driver->enterFault("arm: fault code 7").ok);
    REQUIRE(driver->recover().ok);
    REQUIRE(driver->activate().ok);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && sample.mode == drivers::ArmMode::Stopped; }, kConnectMs) >= 0);
    CHECK(waitFor([&] { return arm(driver).hold() == CycleStatus::Ok; }, kConnectMs) >= 0);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && sample.mode == drivers::ArmMode::Holding; }, 1000) >= 0);
  }
  SECTION("silence: Stale within stale_after_ms (50 ms) and slack") {
    REQUIRE(world.inject("silence arm on") == "ok");
    const double waited = waitFor([&] { return status() == CycleStatus::Stale; }, 1000);
    CHECK(waited >= 0);
    CHECK(waited <= 50 + 5 + 60);
  }
  SECTION("a disconnect is Stale, commands are refused, and it reconnects") {
    REQUIRE(world.inject("disconnect arm 300") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Stale; }, 1000) >= 0);
    std::string trace;
    const double refused = waitFor([&] {
      const auto s = arm(driver).hold();
      trace += toString(s)[0];
      return s == CycleStatus::Stale;
    }, 500);
    INFO(trace << " connects " << counter(driver->diagnostics(), "connects") << " disconnects " << counter(driver->diagnostics(), "disconnects"));
    CHECK(refused >= 0);
    // The server accepts and drops at once while refusing: back-off, not a reconnect storm
    // (10, 20, 40, 80, 160 ms … is about 6 attempts in the 300 ms).
    CHECK(counter(driver->diagnostics(), "connects") < 12);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  }
  CHECK(driver->shutdown().ok);
}

TEST_CASE("DLR/HIT II driver over SOCK_SEQPACKET: status cycles, motor commands, stale, CAN faults, reconnect", "[drivers][integration]") {
  const mocks::WorldConfig config = testing::privateWorldConfig();
  auto world = std::make_unique<mocks::MockWorld>(config);
  world->start();
  auto driver = testing::loadDriver("dlr_hit2", "hand");
  REQUIRE(driver->configure({{"endpoint", world->handEndpoint()}, {"stale_after_ms", "10"}, {"reconnect_initial_ms", "10"},
                             {"reconnect_max_ms", "50"}}).ok);
  REQUIRE(driver->activate().ok);
  drivers::HandSample sample;
  auto status = [&] { return hand(driver).read(sample); };
  REQUIRE(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  REQUIRE(sample.joint_count == 15);
  // The hand starts open: every link at its lower limit (within the 1e-4 rad wire resolution).
  CHECK(sample.joint_position[1] == Approx(config.hand.model.lower[0](1)).margin(1e-4));
  SECTION("motor commands reach the hand's motors") {
    std::vector<double> command(sample.motor_position.begin(), sample.motor_position.begin() + 15);
    command[4] += 0.2;  // index flexion 1
    {
      graspd::testing::AllocationGuard guard;
      CHECK(hand(driver).write(command) == CycleStatus::Ok);
      (void)hand(driver).read(sample);
      CHECK(guard.allocations() == 0);
    }
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && std::fabs(sample.motor_position[4] - command[4]) < 2e-4; }, 2000) >= 0);
    CHECK(world->snapshot().hand_commands >= 5);  // one frame per finger
    CHECK(hand(driver).write(std::vector<double>(14, 0.0)) == CycleStatus::InvalidCommand);
    command[0] = std::nan("");
    CHECK(hand(driver).write(command) == CycleStatus::InvalidCommand);
  }
  SECTION("a frozen joint stops following its motor: the spring torque K(θ − q) grows") {
    REQUIRE(world->inject("freeze 4 on") == "ok");  // in effect once answered
    // The link where it froze: a sample taken after the freeze (before it, the link was still
    // settling by a few 1e-4 rad).
    const std::uint32_t before = sample.sequence;
    REQUIRE(waitFor([&] { return status() == CycleStatus::Ok && sample.sequence > before + 2; }, 1000) >= 0);
    std::vector<double> command(sample.motor_position.begin(), sample.motor_position.begin() + 15);
    const double q_frozen = sample.joint_position[4];
    // The spring already holds the link against gravity by a few 1e-3 N·m (a clean-clone CI run
    // froze it at -2.6e-3): the command adds K·Δθ to that, it does not replace it.
    const double tau_frozen = sample.joint_torque[4];
    command[4] += 0.3;
    REQUIRE(hand(driver).write(command) == CycleStatus::Ok);
    // The motor arrives (2 rad/s: 0.15 s), the link stays: τ grows by K·0.3 = 0.6 N·m (K = 2 N·m/rad).
    CHECK(waitFor([&] { return status() == CycleStatus::Ok && std::fabs(sample.motor_position[4] - command[4]) < 2e-4; }, 2000) >= 0);
    CHECK(sample.joint_position[4] == Approx(q_frozen).margin(2e-4));
    // Margin: θ within 2e-4 rad and q within 2e-4 rad at K = 2 (8e-4 N·m), two torque LSBs (2e-4 N·m).
    CHECK(sample.joint_torque[4] - tau_frozen == Approx(2.0 * 0.3).margin(1e-3));
  }
  SECTION("silence: Stale within stale_after_ms (10 ms) and slack") {
    REQUIRE(world->inject("silence hand on") == "ok");
    const double waited = waitFor([&] { return status() == CycleStatus::Stale; }, 1000);
    CHECK(waited >= 0);
    CHECK(waited <= 10 + 60);
    REQUIRE(world->inject("silence hand off") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, 1000) >= 0);
  }
  SECTION("a CAN error frame is a Fault; after recover the hand streams again") {
    REQUIRE(world->inject("can_error") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Fault; }, 1000) >= 0);
    CHECK_THAT(driver->diagnostics().fault, Catch::Contains("CAN error frame, class 0x040"));
    CHECK(counter(driver->diagnostics(), "error_frame") == 1);
    REQUIRE(driver->enterFault("hand: CAN bus-off").ok);
    REQUIRE(driver->recover().ok);
    REQUIRE(driver->activate().ok);
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
  }
  SECTION("a hand fault frame is a Fault naming its code") {
    REQUIRE(world->inject("hand_fault 3") == "ok");
    CHECK(waitFor([&] { return status() == CycleStatus::Fault; }, 1000) >= 0);
    CHECK_THAT(driver->diagnostics().fault, Catch::Contains("code 3"));
  }
  SECTION("the hand side restarts: Stale, then the driver reconnects") {
    world.reset();
    CHECK(waitFor([&] { return status() == CycleStatus::Stale; }, 1000) >= 0);
    world = std::make_unique<mocks::MockWorld>(config);
    world->start();
    CHECK(waitFor([&] { return status() == CycleStatus::Ok; }, kConnectMs) >= 0);
    CHECK(counter(driver->diagnostics(), "connects") >= 2);
  }
  CHECK(driver->shutdown().ok);
}

TEST_CASE("The control socket answers state and refuses unknown commands", "[mocks][integration]") {
  mocks::MockWorld world(testing::privateWorldConfig());
  world.start();
  const auto [host, port] = transport::parseHostPort(world.controlEndpoint());
  auto link = transport::connectTcp(host, port, 1000);
  REQUIRE(link.fd.valid());
  auto ask = [&](const std::string& line) {
    const std::string text = line + "\n";
    REQUIRE(transport::sendAll(link.fd.get(), std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), 500));
    std::string reply;
    char c = 0;
    while (transport::waitReadable(link.fd.get(), 1000) == 1 && ::recv(link.fd.get(), &c, 1, 0) == 1 && c != '\n') reply += c;
    return reply;
  };
  CHECK_THAT(ask("state"), Catch::StartsWith("{\"engine\":\"penalty\",\"time\":") && Catch::Contains("\"object_position\":[0.55") &&
                               Catch::Contains("\"hand_part_contacts\":{\"with_object\":0,\"with_table\":0}"));
  CHECK(ask("bogus") == "error: unknown command 'bogus'");
  CHECK(ask("freeze 99 on") == "error: freeze JOINT on|off (JOINT 0..14)");
  CHECK(ask("push 0 0 1 0 0 0 0.1") == "ok");
}

TEST_CASE("The mock arm counts and ignores bad command frames", "[mocks][integration]") {
  mocks::MockWorld world(testing::privateWorldConfig());
  world.start();
  const auto [host, port] = transport::parseHostPort(world.armEndpoint());
  auto link = transport::connectTcp(host, port, 1000);
  REQUIRE(link.fd.valid());
  wire::arm::PoseCommand pose{{{0.3, 0.0, 0.45}, {1, 0, 0, 0}}, -1.0, 0.5};  // a negative speed limit
  auto bad_payload = wire::arm::encodePoseCommand(1, pose);
  auto bad_crc = wire::arm::encodeStop(2);
  bad_crc[17] ^= 0x01;
  for (const auto& bytes : {bad_payload, bad_crc}) REQUIRE(transport::sendAll(link.fd.get(), bytes, 500));
  CHECK(waitFor([&] { return world.snapshot().arm_bad_commands >= 2; }, 2000) >= 0);
  CHECK(world.snapshot().arm_commands == 0);
}
