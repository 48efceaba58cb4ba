// The DLR/HIT II CAN protocol (docs/protocols.md, "DLR/HIT II over CAN"): classic CAN 2.0A
// frames (11-bit ids, ≤ 8 data bytes, little-endian), per finger f (0 … fingers−1):
//
//   id                        dir          DLC  data
//   command_base + f          graspd→hand  8    i16 θ₁, θ₂, θ₃ (motor angles), u8 sequence, u8 flags
//   joint_position_base + f   hand→graspd  8    i16 q₁, q₂, q₃ (link angles), u8 cycle, u8 status
//   motor_position_base + f   hand→graspd  8    i16 θ₁, θ₂, θ₃, u8 cycle, u8 status
//   joint_torque_base + f     hand→graspd  8    i16 τ₁, τ₂, τ₃ (spring torques), u8 cycle, u8 status
//   heartbeat                 hand→graspd  4    u8 state, u8 error, u16 counter
//   host_heartbeat            graspd→hand  2    u16 counter
//   fault                     hand→graspd  4    u8 finger (0xFF: hand), u8 code, u16 detail
// plus SocketCAN error frames (CAN_ERR_FLAG in can_id) from the controller.
//
// Scaling: angles 1e-4 rad per LSB (±3.2767 rad), torques 1e-4 N·m per LSB (±3.2767 N·m).
// A status cycle is the 3·fingers status frames that carry the same cycle number; the hand sends
// one cycle per millisecond. HandStatusAssembler collects them and publishes a cycle only when it
// is complete; a cycle cut short by the next is counted (incomplete_cycle) and dropped.
// Everything here is allocation-free and never throws.
#pragma once

#include <linux/can.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace graspd::wire::can {

inline constexpr int kMaxFingers = 8;
inline constexpr int kJointsPerFinger = 3;
inline constexpr double kAngleLsb = 1e-4;   // rad
inline constexpr double kTorqueLsb = 1e-4;  // N·m
inline constexpr double kMaxScaled = 32767 * 1e-4;

// The ids, in configuration (drivers' "id_map"). Each base covers [base, base + fingers).
struct CanIdMap {
  std::uint32_t command_base = 0x100;
  std::uint32_t joint_position_base = 0x200;
  std::uint32_t motor_position_base = 0x210;
  std::uint32_t joint_torque_base = 0x220;
  std::uint32_t heartbeat = 0x700;
  std::uint32_t host_heartbeat = 0x701;
  std::uint32_t fault = 0x080;
  int fingers = 5;
};
// Empty when valid; otherwise names the field ("fingers must be 1..8", "ids overlap: …").
std::string validateIdMap(const CanIdMap& map);

enum class StatusKind : std::uint8_t { JointPosition, MotorPosition, JointTorque };
enum class HandState : std::uint8_t { Init = 0, Operational = 1, Fault = 2 };
const char* toString(HandState state) noexcept;

// Command flags and status bits.
inline constexpr std::uint8_t kCommandEnable = 0x01;
inline constexpr std::uint8_t kStatusFingerOk = 0x01;
inline constexpr std::uint8_t kStatusAtLimit = 0x02;
inline constexpr std::uint8_t kStatusOverTorque = 0x04;

enum class CanDecodeError : std::uint8_t {
  UnknownId,        // an id the map does not know (or an extended/RTR frame)
  BadDlc,           // wrong data length for the id
  IncompleteCycle,  // a status cycle replaced before all its frames arrived
  SequenceGap,      // complete cycles whose numbers skip
  ErrorFrame,       // a SocketCAN error frame
  BadValue,         // a field out of its range (hand state, command angle)
};
inline constexpr int kCanDecodeErrorKinds = 6;
const char* toString(CanDecodeError error) noexcept;

struct CanCounters {
  std::array<std::uint64_t, kCanDecodeErrorKinds> errors{};
  std::uint64_t frames = 0;
  std::uint64_t cycles = 0;
  void count(CanDecodeError e) noexcept { ++errors[static_cast<std::size_t>(e)]; }
  std::uint64_t of(CanDecodeError e) const noexcept { return errors[static_cast<std::size_t>(e)]; }
};

struct HandStatusCycle {
  std::uint8_t cycle = 0;
  int fingers = 0;
  // [finger][joint], SI
  std::array<std::array<double, kJointsPerFinger>, kMaxFingers> joint_position{};
  std::array<std::array<double, kJointsPerFinger>, kMaxFingers> motor_position{};
  std::array<std::array<double, kJointsPerFinger>, kMaxFingers> joint_torque{};
  std::array<std::uint8_t, kMaxFingers> status{};  // OR of the finger's three status bytes
};

struct HandHeartbeat {
  HandState state = HandState::Init;
  std::uint8_t error = 0;
  std::uint16_t counter = 0;
};

struct HandFault {
  std::uint8_t finger = 0xFF;
  std::uint8_t code = 0;
  std::uint16_t detail = 0;
};

// Encoders. Angles/torques beyond ±kMaxScaled or not finite: false and out untouched.
bool encodeCommand(const CanIdMap& map, int finger, std::span<const double, kJointsPerFinger> theta,
                   std::uint8_t sequence, std::uint8_t flags, can_frame& out) noexcept;
bool encodeStatus(const CanIdMap& map, StatusKind kind, int finger,
                  std::span<const double, kJointsPerFinger> values, std::uint8_t cycle,
                  std::uint8_t status, can_frame& out) noexcept;
can_frame encodeHeartbeat(const CanIdMap& map, const HandHeartbeat& heartbeat) noexcept;
can_frame encodeHostHeartbeat(const CanIdMap& map, std::uint16_t counter) noexcept;
can_frame encodeFault(const CanIdMap& map, const HandFault& fault) noexcept;

// What one received frame turned out to be.
enum class HandFrameEvent { None, CycleComplete, Heartbeat, Fault, ErrorFrame, Rejected };

// graspd's side: assembles status cycles, tracks heartbeat and faults.
class HandStatusAssembler {
 public:
  explicit HandStatusAssembler(const CanIdMap& map) noexcept : map_(map) {}
  HandFrameEvent accept(const can_frame& frame) noexcept;
  const HandStatusCycle& lastCycle() const noexcept { return complete_; }
  const HandHeartbeat& lastHeartbeat() const noexcept { return heartbeat_; }
  const HandFault& lastFault() const noexcept { return fault_; }
  std::uint32_t lastErrorClass() const noexcept { return error_class_; }  // CAN_ERR_* bits
  const CanCounters& counters() const noexcept { return counters_; }
  void reset() noexcept;

 private:
  HandFrameEvent acceptStatus(StatusKind kind, int finger, const can_frame& frame) noexcept;
  CanIdMap map_;
  HandStatusCycle pending_;
  HandStatusCycle complete_;
  std::uint32_t received_mask_ = 0;  // bit 3·finger + kind of the pending cycle
  bool pending_started_ = false;
  bool have_cycle_ = false;
  HandHeartbeat heartbeat_;
  HandFault fault_;
  std::uint32_t error_class_ = 0;
  CanCounters counters_;
};

// The hand's side (mock_world, a site's firmware test): one finger command.
struct FingerCommand {
  int finger = 0;
  std::array<double, kJointsPerFinger> theta{};
  std::uint8_t sequence = 0;
  std::uint8_t flags = 0;
};
// True for a valid command frame of the map (out filled); false otherwise (counted).
bool decodeCommand(const CanIdMap& map, const can_frame& frame, FingerCommand& out,
                   CanCounters& counters) noexcept;
// True for the host heartbeat id.
bool isHostHeartbeat(const CanIdMap& map, const can_frame& frame) noexcept;

}  // namespace graspd::wire::can
