// docs/protocols.md's worked examples are what the encoders produce, byte for byte: each
// ```hex NAME / ```can NAME block of the document is parsed and compared with the frame built
// here from the values the document states.
#include <fstream>
#include <map>
#include <sstream>

#include <catch2/catch.hpp>

#include "wire/arm_protocol.hpp"
#include "wire/can_protocol.hpp"
#include "wire/tactile_protocol.hpp"

using namespace graspd::wire;

namespace {

std::map<std::string, std::string> documentBlocks() {
  std::ifstream in(std::string(GRASPD_SOURCE_DIR) + "/docs/protocols.md");
  std::map<std::string, std::string> blocks;
  std::string line, name;
  while (std::getline(in, line)) {
    if (name.empty() && (line.rfind("```hex ", 0) == 0 || line.rfind("```can ", 0) == 0)) {
      name = line.substr(7);
      blocks[name];
    } else if (!name.empty() && line == "```") {
      name.clear();
    } else if (!name.empty()) {
      blocks[name] += line + "\n";
    }
  }
  return blocks;
}

std::string hex(const std::vector<std::uint8_t>& bytes) {
  std::ostringstream out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    char b[4];
    std::snprintf(b, sizeof b, "%02x", bytes[i]);
    out << b << ((i % 16 == 15 || i + 1 == bytes.size()) ? "\n" : " ");
  }
  return out.str();
}

std::string candump(const can_frame& f) {
  char text[40];
  int n = std::snprintf(text, sizeof text, "%03X#", f.can_id);
  for (int i = 0; i < f.can_dlc; ++i) n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), "%02X", f.data[i]);
  return std::string(text) + "\n";
}

}  // namespace

TEST_CASE("docs/protocols.md's TCP examples are the encoders' bytes", "[wire][docs]") {
  const auto blocks = documentBlocks();
  std::vector<std::uint8_t> sensels(16);
  for (int i = 0; i < 16; ++i) sensels[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(16 * i);
  CHECK(blocks.at("tactile_sensel_frame") == hex(tactile::encodeSenselFrame(1, 1'000'000'000ULL, 4, 4, sensels)));
  CHECK(blocks.at("tactile_bridge_status") == hex(tactile::encodeBridgeStatus(2, {tactile::BridgeState::SensorLost, 3})));
  CHECK(blocks.at("arm_pose_command") == hex(arm::encodePoseCommand(1, {{{0.5, 0.0, 0.3}, {1, 0, 0, 0}}, 0.1, 0.5})));
  arm::Trajectory trajectory;
  trajectory.count = 1;
  trajectory.waypoints[0] = {2.0, {{0.5, 0.1, 0.3}, {1, 0, 0, 0}}};
  CHECK(blocks.at("arm_trajectory") == hex(arm::encodeTrajectory(2, trajectory)));
  CHECK(blocks.at("arm_stop") == hex(arm::encodeStop(3)));
  CHECK(blocks.at("arm_hold") == hex(arm::encodeHold(4)));
  arm::ArmState state;
  state.arm_time_ns = 123456789;
  state.mode = arm::ArmMode::Holding;
  state.command_sequence = 1;
  state.pose = {{0.5, 0, 0.3}, {1, 0, 0, 0}};
  CHECK(blocks.at("arm_state") == hex(arm::encodeArmState(7, state)));
}

TEST_CASE("docs/protocols.md's CAN examples are the encoders' frames", "[wire][docs]") {
  const auto blocks = documentBlocks();
  const can::CanIdMap map;
  can_frame f{};
  const std::array<double, 3> theta = {0.5, 0.25, -0.1};
  REQUIRE(can::encodeCommand(map, 1, theta, 3, can::kCommandEnable, f));
  CHECK(blocks.at("can_command") == candump(f));
  std::string status;
  const std::array<double, 3> q = {0.1745, 0.5236, 0.7854}, tau = {0.05, -0.12, 0.3};
  REQUIRE(can::encodeStatus(map, can::StatusKind::JointPosition, 1, q, 42, can::kStatusFingerOk, f));
  status += candump(f);
  REQUIRE(can::encodeStatus(map, can::StatusKind::MotorPosition, 1, q, 42, can::kStatusFingerOk, f));
  status += candump(f);
  REQUIRE(can::encodeStatus(map, can::StatusKind::JointTorque, 1, tau, 42, can::kStatusFingerOk, f));
  status += candump(f);
  CHECK(blocks.at("can_status") == status);
  CHECK(blocks.at("can_heartbeat_and_fault") ==
        candump(can::encodeHeartbeat(map, {can::HandState::Operational, 0, 258})) + candump(can::encodeHostHeartbeat(map, 513)) +
            candump(can::encodeFault(map, {2, 3, 0x1234})));
}
