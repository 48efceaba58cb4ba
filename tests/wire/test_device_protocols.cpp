// The three device protocols: round trips of every frame type, scaling worked by hand, and the
// malformed payloads each counted (tactile sizes, arm lengths and NaNs, CAN ids, DLCs and cycles).
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>
#include <linux/can/error.h>

#include "wire/arm_protocol.hpp"
#include "wire/can_protocol.hpp"
#include "wire/tactile_protocol.hpp"

using namespace graspd::wire;

namespace {

// Decodes one encoded frame through the framing layer.
template <typename Decode>
bool decodeOne(std::uint32_t magic, std::size_t max_payload, const std::vector<std::uint8_t>& bytes, DecodeCounters& counters, Decode decode) {
  FrameDecoder decoder(magic, max_payload);
  bool ok = false;
  decoder.feed(bytes, [&](const FrameView& f) { ok = decode(f, counters); });
  for (std::size_t k = 0; k < kDecodeErrorKinds; ++k) counters.errors[k] += decoder.counters().errors[k];
  return ok;
}

}  // namespace

TEST_CASE("Tactile frames round-trip and regions are cut as configured", "[wire]") {
  std::vector<std::uint8_t> sensels(8 * 20);
  for (std::size_t i = 0; i < sensels.size(); ++i) sensels[i] = static_cast<std::uint8_t>(i);
  tactile::SenselFrame frame;
  DecodeCounters counters;
  REQUIRE(decodeOne(tactile::kMagic, tactile::kMaxPayload, tactile::encodeSenselFrame(5, 123456789, 8, 20, sensels), counters,
                    [&](const FrameView& f, DecodeCounters& c) { return tactile::decodeSenselFrame(f, frame, c); }));
  CHECK(frame.rows == 8);
  CHECK(frame.cols == 20);
  CHECK(frame.bridge_time_ns == 123456789);
  CHECK(frame.sequence == 5);
  std::array<std::uint8_t, 16> region{};
  REQUIRE(tactile::extractRegion(frame, {2, 4}, region));
  // Region sensel 4·j + i is sheet sensel (2 + j, 4 + i), i.e. index (2 + j)·20 + 4 + i.
  CHECK(region[0] == 44);
  CHECK(region[3] == 47);
  CHECK(region[4] == 64);
  CHECK(region[15] == 107);
  CHECK_FALSE(tactile::extractRegion(frame, {5, 0}, region));   // rows 5..8 of 8: outside
  CHECK_FALSE(tactile::extractRegion(frame, {0, 17}, region));
}

TEST_CASE("Tactile payloads that do not fit are counted as bad payloads", "[wire]") {
  tactile::SenselFrame frame;
  auto decode = [&](std::vector<std::uint8_t> bytes) {
    DecodeCounters counters;
    const bool ok = decodeOne(tactile::kMagic, tactile::kMaxPayload, bytes, counters,
                              [&](const FrameView& f, DecodeCounters& c) { return tactile::decodeSenselFrame(f, frame, c); });
    return std::pair{ok, counters};
  };
  // rows × cols disagreeing with the sensel count.
  auto [ok1, c1] = decode(tactile::encodeSenselFrame(1, 0, 8, 20, std::vector<std::uint8_t>(150)));
  CHECK_FALSE(ok1);
  CHECK(c1.of(DecodeError::BadPayload) == 1);
  // 65 rows: beyond the maximum sheet.
  auto [ok2, c2] = decode(tactile::encodeSenselFrame(1, 0, 65, 1, std::vector<std::uint8_t>(65)));
  CHECK_FALSE(ok2);
  CHECK(c2.of(DecodeError::BadPayload) == 1);
  // A status frame where a sensel frame was expected.
  auto [ok3, c3] = decode(tactile::encodeBridgeStatus(1, {tactile::BridgeState::SensorLost, 3}));
  CHECK_FALSE(ok3);
  CHECK(c3.of(DecodeError::UnknownType) == 1);
  tactile::BridgeStatus status;
  DecodeCounters counters;
  CHECK(decodeOne(tactile::kMagic, tactile::kMaxPayload, tactile::encodeBridgeStatus(2, {tactile::BridgeState::Overload, 9}), counters,
                  [&](const FrameView& f, DecodeCounters& c) { return tactile::decodeBridgeStatus(f, status, c); }));
  CHECK(status.state == tactile::BridgeState::Overload);
  CHECK(status.detail == 9);
}

TEST_CASE("Arm commands and state round-trip, bad ones are counted", "[wire]") {
  arm::ArmState state;
  state.arm_time_ns = 42;
  state.mode = arm::ArmMode::Holding;
  state.command_sequence = 17;
  state.pose = {{0.5, -0.1, 0.3}, {0.0, 1.0, 0.0, 0.0}};
  state.joints = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  arm::ArmState decoded;
  DecodeCounters counters;
  REQUIRE(decodeOne(arm::kMagic, arm::kMaxPayload, arm::encodeArmState(9, state), counters,
                    [&](const FrameView& f, DecodeCounters& c) { return arm::decodeArmState(f, decoded, c); }));
  CHECK(decoded.mode == arm::ArmMode::Holding);
  CHECK(decoded.command_sequence == 17);
  CHECK(decoded.pose.position[1] == -0.1);
  CHECK(decoded.pose.orientation[1] == 1.0);
  CHECK(decoded.joints[6] == 0.7);
  CHECK(decoded.sequence == 9);

  arm::Trajectory trajectory;
  trajectory.count = 3;
  for (int i = 0; i < 3; ++i) trajectory.waypoints[static_cast<std::size_t>(i)] = {0.5 * (i + 1), {{0.1 * i, 0, 0.4}, {1, 0, 0, 0}}};
  arm::Command command;
  REQUIRE(decodeOne(arm::kMagic, arm::kMaxPayload, arm::encodeTrajectory(3, trajectory), counters,
                    [&](const FrameView& f, DecodeCounters& c) { return arm::decodeCommand(f, command, c); }));
  CHECK(command.type == arm::kTypeTrajectory);
  CHECK(command.trajectory.count == 3);
  CHECK(command.trajectory.waypoints[2].time_from_start == 1.5);
  CHECK(command.trajectory.waypoints[2].pose.position[0] == Approx(0.2));

  arm::PoseCommand pose{{{std::numeric_limits<double>::quiet_NaN(), 0, 0}, {1, 0, 0, 0}}, 0.1, 0.5};
  DecodeCounters bad;
  CHECK_FALSE(decodeOne(arm::kMagic, arm::kMaxPayload, arm::encodePoseCommand(4, pose), bad,
                        [&](const FrameView& f, DecodeCounters& c) { return arm::decodeCommand(f, command, c); }));
  CHECK(bad.of(DecodeError::BadPayload) == 1);
  pose.pose.position[0] = 0.0;
  pose.max_speed = 0.0;  // a speed limit must be > 0
  CHECK_FALSE(decodeOne(arm::kMagic, arm::kMaxPayload, arm::encodePoseCommand(5, pose), bad,
                        [&](const FrameView& f, DecodeCounters& c) { return arm::decodeCommand(f, command, c); }));
  CHECK(bad.of(DecodeError::BadPayload) == 2);
  CHECK_FALSE(decodeOne(arm::kMagic, arm::kMaxPayload, encodeFrame(arm::kMagic, 99, 6, {}), bad,
                        [&](const FrameView& f, DecodeCounters& c) { return arm::decodeCommand(f, command, c); }));
  CHECK(bad.of(DecodeError::UnknownType) == 1);
}

TEST_CASE("CAN command frames carry the documented bytes", "[wire]") {
  can::CanIdMap map;
  const std::array<double, 3> theta = {0.5, -0.25, 1.0};
  can_frame frame{};
  REQUIRE(can::encodeCommand(map, 2, theta, 7, can::kCommandEnable, frame));
  CHECK(frame.can_id == 0x102);
  CHECK(frame.can_dlc == 8);
  // 0.5 rad / 1e-4 = 5000 = 0x1388; −0.25 rad = −2500 = 0xF63C; 1.0 rad = 10000 = 0x2710.
  const std::array<std::uint8_t, 8> expected = {0x88, 0x13, 0x3C, 0xF6, 0x10, 0x27, 7, 1};
  CHECK(std::equal(expected.begin(), expected.end(), frame.data));
  const std::array<double, 3> too_far = {3.3, 0, 0};
  CHECK_FALSE(can::encodeCommand(map, 0, too_far, 0, 0, frame));
  can::FingerCommand decoded;
  can::CanCounters counters;
  REQUIRE(can::encodeCommand(map, 4, theta, 9, 1, frame));
  REQUIRE(can::decodeCommand(map, frame, decoded, counters));
  CHECK(decoded.finger == 4);
  CHECK(decoded.theta[1] == Approx(-0.25).margin(1e-12));
}

TEST_CASE("The CAN assembler publishes only complete cycles and counts every bad frame", "[wire]") {
  can::CanIdMap map;
  map.fingers = 2;
  can::HandStatusAssembler assembler(map);
  auto cycle_frames = [&](std::uint8_t cycle, double base) {
    std::vector<can_frame> frames;
    for (int f = 0; f < 2; ++f)
      for (auto kind : {can::StatusKind::JointPosition, can::StatusKind::MotorPosition, can::StatusKind::JointTorque}) {
        const std::array<double, 3> v = {base + f, base + f + 0.1, base + f + 0.2};
        can_frame frame{};
        REQUIRE(can::encodeStatus(map, kind, f, v, cycle, can::kStatusFingerOk, frame));
        frames.push_back(frame);
      }
    return frames;
  };
  auto frames = cycle_frames(1, 0.3);
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) CHECK(assembler.accept(frames[i]) == can::HandFrameEvent::None);
  CHECK(assembler.accept(frames.back()) == can::HandFrameEvent::CycleComplete);
  CHECK(assembler.lastCycle().joint_position[1][2] == Approx(1.5).margin(1e-4));
  CHECK(assembler.lastCycle().joint_torque[0][1] == Approx(0.4).margin(1e-4));
  // Cycle 2 cut short by cycle 3: counted, not published.
  auto partial = cycle_frames(2, 0.0);
  for (int i = 0; i < 3; ++i) (void)assembler.accept(partial[static_cast<std::size_t>(i)]);
  for (const auto& f : cycle_frames(3, 0.7)) (void)assembler.accept(f);
  CHECK(assembler.counters().of(can::CanDecodeError::IncompleteCycle) == 1);
  CHECK(assembler.counters().of(can::CanDecodeError::SequenceGap) == 1);  // 1 → 3
  CHECK(assembler.lastCycle().cycle == 3);
  // Unknown id, wrong DLC, an extended id, an error frame, a heartbeat with a bad state.
  can_frame odd{};
  odd.can_id = 0x555;
  odd.can_dlc = 8;
  CHECK(assembler.accept(odd) == can::HandFrameEvent::Rejected);
  odd = cycle_frames(4, 0)[0];
  odd.can_dlc = 6;
  CHECK(assembler.accept(odd) == can::HandFrameEvent::Rejected);
  odd.can_id = 0x200 | CAN_EFF_FLAG;
  odd.can_dlc = 8;
  CHECK(assembler.accept(odd) == can::HandFrameEvent::Rejected);
  can_frame error{};
  error.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  error.can_dlc = CAN_ERR_DLC;
  CHECK(assembler.accept(error) == can::HandFrameEvent::ErrorFrame);
  CHECK(assembler.lastErrorClass() == CAN_ERR_BUSOFF);
  can_frame heartbeat = can::encodeHeartbeat(map, {can::HandState::Operational, 0, 5});
  heartbeat.data[0] = 9;
  CHECK(assembler.accept(heartbeat) == can::HandFrameEvent::Rejected);
  const auto& c = assembler.counters();
  CHECK(c.of(can::CanDecodeError::UnknownId) == 2);
  CHECK(c.of(can::CanDecodeError::BadDlc) == 1);
  CHECK(c.of(can::CanDecodeError::ErrorFrame) == 1);
  CHECK(c.of(can::CanDecodeError::BadValue) == 1);
  CHECK(assembler.accept(can::encodeFault(map, {1, 3, 77})) == can::HandFrameEvent::Fault);
  CHECK(assembler.lastFault().detail == 77);
}

TEST_CASE("CAN id maps are validated", "[wire]") {
  can::CanIdMap map;
  CHECK(can::validateIdMap(map).empty());
  map.motor_position_base = 0x203;  // overlaps joint positions 0x200–0x204
  CHECK_THAT(can::validateIdMap(map), Catch::Contains("ids overlap: joint_position_base and motor_position_base"));
  map = {};
  map.fingers = 9;
  CHECK_THAT(can::validateIdMap(map), Catch::Contains("fingers must be 1..8"));
  map = {};
  map.fault = 0x800;
  CHECK_THAT(can::validateIdMap(map), Catch::Contains("fault must leave its ids within 11 bits"));
}
