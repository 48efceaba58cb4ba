// graspd (GraspService with the real driver plugins) against device servers written from
// docs/protocols.md alone (tests/support/doc_device_servers.hpp), which send what a broken or
// hostile device might: joint angles and torques at the int16 extremes, absurd but finite arm
// states, a zero quaternion, a NaN, tactile frames of another size or beyond the sheet's counts,
// short and long SEQPACKET records, repeated and wrapping sequence numbers. For each: the fault
// and its named cause within its bound (or, for what is only counted, no fault and the count);
// and every command the hand server received — decoded by the server from the document — is
// inside the hand file's joint limits (abduction ±15°, flexion 5…85° and 5…65°).
#include <cmath>
#include <functional>
#include <limits>

#include <catch2/catch.hpp>

#include "graspd_rig.hpp"
#include "support/doc_device_servers.hpp"
#include "support/hand_file_limits.hpp"

namespace {

using graspd::sequencer::GraspState;
using graspd::service::DeviceState;
using graspd::testing::DocHandServer;

using Joints = std::array<double, DocHandServer::kJoints>;

Joints inside() {
  Joints q{};
  for (int j = 0; j < DocHandServer::kJoints; ++j) q[j] = j % 3 == 0 ? 0.0 : 0.2;
  return q;
}

Joints extremes() {  // (3.2767, −3.2768, 3.2767) rad per finger: the int16 extremes of §4's scaling
  Joints q{};
  for (int f = 0; f < 5; ++f) {
    q[3 * f] = 3.2767;
    q[3 * f + 1] = -3.2768;
    q[3 * f + 2] = 3.2767;
  }
  return q;
}

struct HostileRig {
  graspd::testing::ScratchDirectory dir{"hostile"};
  DocHandServer hand{dir.file("hand.sock")};
  graspd::testing::DocArmServer arm;
  graspd::testing::DocTactileServer tactile;
  graspd::testing::EventLog events;
  graspd::config::DaemonConfig config;
  std::unique_ptr<graspd::service::GraspService> daemon;
  std::thread supervisor;

  HostileRig() {
    config = graspd::config::loadDaemonConfig(graspd::testing::configPath("sim/graspd.yaml"));
    using graspd::testing::setParameter;
    setParameter(config.hand_driver, "endpoint", hand.endpoint());
    setParameter(config.arm_driver, "endpoint", arm.endpoint());
    setParameter(config.tactile_driver, "endpoint", tactile.endpoint());
    for (auto* d : {&config.hand_driver, &config.arm_driver, &config.tactile_driver}) setParameter(*d, "stale_after_ms", "300");
    config.record_directory = dir.file("records");
    config.state_directory = dir.file("state");
  }
  void start() {
    auto logger = std::make_shared<spdlog::logger>("hostile", std::make_shared<spdlog::sinks::null_sink_mt>());
    graspd::service::ServiceOptions options;
    options.notify_systemd = false;
    daemon = std::make_unique<graspd::service::GraspService>(config, options, logger);
    daemon->setListener(&events);
    daemon->start();
    supervisor = std::thread([this] { daemon->run(); });
  }
  ~HostileRig() {
    if (!supervisor.joinable()) return;
    daemon->requestStop();
    supervisor.join();
  }
  template <class Pred>
  bool waitStatus(Pred pred, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (pred(daemon->status())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return pred(daemon->status());
  }
  // Seconds until graspd reports FAULT (−1: not within `seconds`).
  double secondsToFault(double seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!waitStatus([](const auto& s) { return s.state == GraspState::Fault; }, seconds)) return -1.0;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Every command the hand received, each joint inside the hand file's limits; the count seen.
  int commandsOutsideLimits(int& received) const {
    const auto all = hand.commands();
    received = static_cast<int>(all.size());
    int outside = 0;
    for (const auto& c : all)
      for (int j = 0; j < DocHandServer::kJoints; ++j)
        if (!graspd::testing::insideHandLimits(j, c[j], 1e-4)) ++outside;  // ±1 LSB of the wire
    return outside;
  }
  std::uint64_t decodeErrors(int device, const std::string& kind) {
    const graspd::service::ServiceStatus s = daemon->status();  // a copy: the loop below reads it
    for (const auto& [k, n] : s.devices[static_cast<std::size_t>(device)].decode_errors)
      if (k == kind) return n;
    return ~0ULL;
  }
};

// One loop cycle plus two supervisor ticks, and slack for a sanitized build beside other tests.
constexpr double kOneCycleBound = 0.25;

}  // namespace

TEST_CASE("A hand that jumps to the int16 extremes is bad_sample within its bound, and no command leaves the limits", "[hostile]") {
  HostileRig rig;
  rig.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(rig.daemon->status().state == GraspState::Idle);
  rig.hand.setState(extremes(), extremes(), Joints{});
  const double after = rig.secondsToFault(5.0);
  REQUIRE(after >= 0.0);
  CHECK(after < kOneCycleBound);
  const std::string cause = rig.daemon->status().cause;
  CHECK_THAT(cause, Catch::StartsWith("bad_sample: hand joint_position[0] (thumb.abduction) = 3.277 rad"));
  CHECK(rig.daemon->status().devices[0].device == "hand");
  std::this_thread::sleep_for(std::chrono::seconds(2));  // 2000 cycles of a hand at its extremes
  int received = 0;
  CHECK(rig.commandsOutsideLimits(received) == 0);
  CHECK(received > 100);  // graspd did command the hand, before and after: not vacuous
}

TEST_CASE("A hand at the int16 extremes from its first sample: graspd starts in FAULT naming it and never commands the hand", "[hostile]") {
  HostileRig rig;
  rig.hand.setState(extremes(), extremes(), Joints{});
  rig.start();
  REQUIRE(rig.waitStatus([](const auto& s) { return s.state == GraspState::Fault; }, 2.0));
  CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("bad_sample: hand joint_position[0]"));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  int received = 0;
  CHECK(rig.commandsOutsideLimits(received) == 0);
  CHECK(received == 0);
  REQUIRE(rig.daemon->command(graspd::service::CommandKind::Reset));  // the cause persists: still FAULT
  std::this_thread::sleep_for(std::chrono::seconds(1));
  CHECK(rig.daemon->status().state == GraspState::Fault);
  CHECK(rig.hand.commands().empty());
}

TEST_CASE("Hand torques at the int16 extreme are beyond the sensors' 3 N·m: bad_sample naming the joint", "[hostile]") {
  HostileRig rig;
  rig.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  Joints tau{};
  tau[7] = -3.2768;
  rig.hand.setState(inside(), inside(), tau);
  const double after = rig.secondsToFault(5.0);
  REQUIRE(after >= 0.0);
  CHECK(after < kOneCycleBound);
  CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("bad_sample: hand joint_torque[7] (middle.flexion_1) = -3.277 N·m"));
  int received = 0;
  CHECK(rig.commandsOutsideLimits(received) == 0);
}

TEST_CASE("Absurd but finite arm states and a zero quaternion are bad_sample naming the field, a NaN is refused by the decoder", "[hostile]") {
  struct Case {
    const char* what;
    std::array<double, 3> position;
    std::array<double, 4> orientation;
    std::array<double, 7> joints;
    const char* cause;
  };
  const Case cases[] = {
      {"a pose at 1e300 m", {1e300, 0.0, 0.45}, {1, 0, 0, 0}, {}, "bad_sample: arm pose.position 1e+300 m from the workspace centre"},
      {"a joint at 1e6 rad", {0.3, 0.0, 0.45}, {1, 0, 0, 0}, {0, 0, 0, 1e6, 0, 0, 0}, "bad_sample: arm joints[3] = 1e+06 rad"},
      {"the zero quaternion", {0.3, 0.0, 0.45}, {0, 0, 0, 0}, {}, "bad_sample: arm pose.orientation has norm 0"},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.what) {
      HostileRig rig;
      rig.start();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      rig.arm.setState(c.position, c.orientation, c.joints);
      const double after = rig.secondsToFault(5.0);
      REQUIRE(after >= 0.0);
      CHECK(after < kOneCycleBound);  // the arm's 200 Hz frame, then one cycle
      CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith(c.cause));
      int received = 0;
      CHECK(rig.commandsOutsideLimits(received) == 0);
    }
  }
  SECTION("a NaN position: every frame dropped as bad_payload, the link stale, arm_link naming it") {
    HostileRig rig;
    rig.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    rig.arm.setState({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.45}, {1, 0, 0, 0}, {});
    const double after = rig.secondsToFault(5.0);
    REQUIRE(after >= 0.0);
    CHECK(after < 0.3 + kOneCycleBound);  // stale_after_ms 300
    CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("arm_link: arm link stale"));
    CHECK(rig.decodeErrors(1, "bad_payload") > 10);
  }
}

TEST_CASE("Tactile frames of another size, or with counts beyond the sheet's, are bad_sample", "[hostile]") {
  SECTION("a 64 x 64 frame from an 8 x 20 sheet") {
    HostileRig rig;
    rig.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    rig.tactile.setFrame(64, 64, 0);
    REQUIRE(rig.secondsToFault(5.0) >= 0.0);
    CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("bad_sample: tactile rows = 64, expected 8"));
    int received = 0;
    CHECK(rig.commandsOutsideLimits(received) == 0);
  }
  SECTION("counts of 255 from a sheet that reports at most 250") {
    HostileRig rig;
    rig.config.plausibility.tactile_max_count = 250;
    rig.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    rig.tactile.setFrame(8, 20, 255);
    const double after = rig.secondsToFault(5.0);
    REQUIRE(after >= 0.0);
    CHECK(after < kOneCycleBound);
    CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("bad_sample: tactile sensel[0] = 255 counts, beyond the sheet's 250"));
    int received = 0;
    CHECK(rig.commandsOutsideLimits(received) == 0);
  }
}

TEST_CASE("Short and long SEQPACKET records are counted by kind, and the hand link goes on", "[hostile]") {
  HostileRig rig;
  rig.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (int k = 0; k < 3; ++k) rig.hand.sendRawOnce(std::vector<std::uint8_t>(5, 0xAA));
  for (int k = 0; k < 2; ++k) rig.hand.sendRawOnce(std::vector<std::uint8_t>(40, 0xBB));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto s = rig.daemon->status();
  CHECK(s.state == GraspState::Idle);
  CHECK(s.devices[0].state == DeviceState::Ok);
  CHECK(rig.decodeErrors(0, "short_record") == 3);
  CHECK(rig.decodeErrors(0, "long_record") == 2);
}

TEST_CASE("Repeated TCP sequence numbers are counted as repeats, never as 4.29e9 missed frames, a wrap is no gap", "[hostile]") {
  SECTION("a bridge whose every frame repeats the sequence: dropped, then the link goes stale") {
    HostileRig rig;
    rig.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    rig.arm.setRepeatSequence(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    CHECK(rig.decodeErrors(1, "sequence_repeat") > 5);
    CHECK(rig.decodeErrors(1, "missed_frames") == 0);
    REQUIRE(rig.secondsToFault(5.0) >= 0.0);
    CHECK_THAT(rig.daemon->status().cause, Catch::StartsWith("arm_link: arm link stale"));
  }
  SECTION("sequences from 2^32 - 256 across the wrap") {
    HostileRig rig;
    rig.arm.setFirstSequence(0xFFFFFF00u);
    rig.tactile.setFirstSequence(0xFFFFFF00u);
    rig.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));  // 400 frames at 200 Hz: past the wrap
    CHECK(rig.daemon->status().state == GraspState::Idle);
    for (int device : {1, 2}) {
      CAPTURE(device);
      CHECK(rig.decodeErrors(device, "sequence_gap") == 0);
      CHECK(rig.decodeErrors(device, "missed_frames") == 0);
      CHECK(rig.decodeErrors(device, "sequence_repeat") == 0);
    }
  }
}

TEST_CASE("The PA10 driver numbers its commands from 1 on every new connection", "[hostile]") {
  // docs/protocols.md §1 and §3: the sequence is per sender and connection, and the arm echoes it.
  graspd::testing::DocArmServer arm;
  auto driver = graspd::loader::DriverPlugin::load("pa10", graspd::loader::defaultPluginDirectories()).create("arm");
  REQUIRE(driver->configure({{"endpoint", arm.endpoint()}, {"reconnect_initial_ms", "10"}}).ok);
  REQUIRE(driver->activate().ok);
  auto& pa10 = dynamic_cast<graspd::drivers::ArmDriver&>(*driver);
  graspd::drivers::ArmSample sample;
  auto connected_and_fresh = [&] { return pa10.read(sample) == graspd::drivers::CycleStatus::Ok; };
  auto wait = [](const std::function<bool()>& condition) {
    for (int k = 0; k < 3000 && !condition(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return condition();
  };
  REQUIRE(wait(connected_and_fresh));
  graspd::drivers::WristPose pose;
  pose.position = {0.3, 0.0, 0.45};
  REQUIRE(pa10.commandPose(pose, 0.1, 0.5) == graspd::drivers::CycleStatus::Ok);
  REQUIRE(pa10.stop() == graspd::drivers::CycleStatus::Ok);
  REQUIRE(wait([&] { const auto r = arm.received(); return !r.empty() && r.back().size() == 2; }));
  arm.dropClient();
  REQUIRE(wait([&] { return arm.received().size() == 2; }));  // graspd reconnected
  // The old connection's last sample may still be fresh while the driver's new connection is
  // not yet up: hold() says Stale and sends nothing until it is.
  bool sent = false;  // wait() asks its condition once more at the end: send one Hold only
  REQUIRE(wait([&] { return sent = sent || pa10.hold() == graspd::drivers::CycleStatus::Ok; }));
  REQUIRE(wait([&] { const auto r = arm.received(); return r.size() == 2 && r.back().size() == 1; }));
  const auto r = arm.received();
  // First connection: PoseCommand (type 1) as 1, Stop (3) as 2; second: Hold (4) as 1 again.
  CHECK(r[0] == std::vector<std::pair<std::uint8_t, std::uint32_t>>{{1, 1u}, {3, 2u}});
  CHECK(r[1] == std::vector<std::pair<std::uint8_t, std::uint32_t>>{{4, 1u}});
  CHECK(driver->shutdown().ok);
}
