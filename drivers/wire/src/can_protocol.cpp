// DLR/HIT II CAN frames and the status-cycle assembler (see the header).
#include "wire/can_protocol.hpp"

#include <cmath>
#include <cstring>

#include "wire/byte_order.hpp"

namespace graspd::wire::can {
namespace {

bool inRange(std::uint32_t id, std::uint32_t base, int fingers) {
  return id >= base && id < base + static_cast<std::uint32_t>(fingers);
}

bool scale(double value, double lsb, std::int16_t& out) noexcept {
  if (!std::isfinite(value) || std::fabs(value) > kMaxScaled + 0.5 * lsb) return false;
  out = static_cast<std::int16_t>(std::lround(value / lsb));
  return true;
}

bool encodeTriple(std::uint32_t id, std::span<const double, kJointsPerFinger> values, double lsb,
                  std::uint8_t b6, std::uint8_t b7, can_frame& out) noexcept {
  std::array<std::int16_t, kJointsPerFinger> raw{};
  for (int j = 0; j < kJointsPerFinger; ++j)
    if (!scale(values[static_cast<std::size_t>(j)], lsb, raw[static_cast<std::size_t>(j)])) return false;
  std::memset(&out, 0, sizeof out);
  out.can_id = id;
  out.can_dlc = 8;
  for (int j = 0; j < kJointsPerFinger; ++j) putLe<std::int16_t>(out.data + 2 * j, raw[static_cast<std::size_t>(j)]);
  out.data[6] = b6;
  out.data[7] = b7;
  return true;
}

can_frame plainFrame(std::uint32_t id, std::uint8_t dlc) noexcept {
  can_frame f;
  std::memset(&f, 0, sizeof f);
  f.can_id = id;
  f.can_dlc = dlc;
  return f;
}

}  // namespace

std::string validateIdMap(const CanIdMap& map) {
  if (map.fingers < 1 || map.fingers > kMaxFingers) return "fingers must be 1..8, got " + std::to_string(map.fingers);
  struct Range { const char* name; std::uint32_t first; std::uint32_t count; };
  const auto n = static_cast<std::uint32_t>(map.fingers);
  const Range ranges[] = {{"command_base", map.command_base, n},
                          {"joint_position_base", map.joint_position_base, n},
                          {"motor_position_base", map.motor_position_base, n},
                          {"joint_torque_base", map.joint_torque_base, n},
                          {"heartbeat", map.heartbeat, 1},
                          {"host_heartbeat", map.host_heartbeat, 1},
                          {"fault", map.fault, 1}};
  for (const auto& r : ranges)
    if (r.first + r.count - 1 > CAN_SFF_MASK) return std::string(r.name) + " must leave its ids within 11 bits (≤ 0x7FF)";
  for (std::size_t a = 0; a < std::size(ranges); ++a)
    for (std::size_t b = a + 1; b < std::size(ranges); ++b)
      if (ranges[a].first < ranges[b].first + ranges[b].count && ranges[b].first < ranges[a].first + ranges[a].count)
        return std::string("ids overlap: ") + ranges[a].name + " and " + ranges[b].name;
  return {};
}

const char* toString(HandState state) noexcept {
  switch (state) {
    case HandState::Init: return "init";
    case HandState::Operational: return "operational";
    case HandState::Fault: return "fault";
  }
  return "unknown";
}

const char* toString(CanDecodeError error) noexcept {
  switch (error) {
    case CanDecodeError::UnknownId: return "unknown_id";
    case CanDecodeError::BadDlc: return "bad_dlc";
    case CanDecodeError::IncompleteCycle: return "incomplete_cycle";
    case CanDecodeError::SequenceGap: return "sequence_gap";
    case CanDecodeError::ErrorFrame: return "error_frame";
    case CanDecodeError::BadValue: return "bad_value";
  }
  return "unknown";
}

bool encodeCommand(const CanIdMap& map, int finger, std::span<const double, kJointsPerFinger> theta,
                   std::uint8_t sequence, std::uint8_t flags, can_frame& out) noexcept {
  if (finger < 0 || finger >= map.fingers) return false;
  return encodeTriple(map.command_base + static_cast<std::uint32_t>(finger), theta, kAngleLsb, sequence, flags, out);
}

bool encodeStatus(const CanIdMap& map, StatusKind kind, int finger,
                  std::span<const double, kJointsPerFinger> values, std::uint8_t cycle,
                  std::uint8_t status, can_frame& out) noexcept {
  if (finger < 0 || finger >= map.fingers) return false;
  const std::uint32_t base = kind == StatusKind::JointPosition   ? map.joint_position_base
                             : kind == StatusKind::MotorPosition ? map.motor_position_base
                                                                 : map.joint_torque_base;
  const double lsb = kind == StatusKind::JointTorque ? kTorqueLsb : kAngleLsb;
  return encodeTriple(base + static_cast<std::uint32_t>(finger), values, lsb, cycle, status, out);
}

can_frame encodeHeartbeat(const CanIdMap& map, const HandHeartbeat& heartbeat) noexcept {
  can_frame f = plainFrame(map.heartbeat, 4);
  f.data[0] = static_cast<std::uint8_t>(heartbeat.state);
  f.data[1] = heartbeat.error;
  putLe<std::uint16_t>(f.data + 2, heartbeat.counter);
  return f;
}

can_frame encodeHostHeartbeat(const CanIdMap& map, std::uint16_t counter) noexcept {
  can_frame f = plainFrame(map.host_heartbeat, 2);
  putLe<std::uint16_t>(f.data, counter);
  return f;
}

can_frame encodeFault(const CanIdMap& map, const HandFault& fault) noexcept {
  can_frame f = plainFrame(map.fault, 4);
  f.data[0] = fault.finger;
  f.data[1] = fault.code;
  putLe<std::uint16_t>(f.data + 2, fault.detail);
  return f;
}

void HandStatusAssembler::reset() noexcept {
  received_mask_ = 0;
  pending_started_ = false;
  have_cycle_ = false;
}

HandFrameEvent HandStatusAssembler::accept(const can_frame& frame) noexcept {
  ++counters_.frames;
  if ((frame.can_id & CAN_ERR_FLAG) != 0) {
    counters_.count(CanDecodeError::ErrorFrame);
    error_class_ = frame.can_id & CAN_ERR_MASK;
    return HandFrameEvent::ErrorFrame;
  }
  if ((frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0) {
    counters_.count(CanDecodeError::UnknownId);
    return HandFrameEvent::Rejected;
  }
  const std::uint32_t id = frame.can_id & CAN_SFF_MASK;
  const int fingers = map_.fingers;
  if (inRange(id, map_.joint_position_base, fingers))
    return acceptStatus(StatusKind::JointPosition, static_cast<int>(id - map_.joint_position_base), frame);
  if (inRange(id, map_.motor_position_base, fingers))
    return acceptStatus(StatusKind::MotorPosition, static_cast<int>(id - map_.motor_position_base), frame);
  if (inRange(id, map_.joint_torque_base, fingers))
    return acceptStatus(StatusKind::JointTorque, static_cast<int>(id - map_.joint_torque_base), frame);
  if (id == map_.heartbeat) {
    if (frame.can_dlc != 4) { counters_.count(CanDecodeError::BadDlc); return HandFrameEvent::Rejected; }
    if (frame.data[0] > static_cast<std::uint8_t>(HandState::Fault)) {
      counters_.count(CanDecodeError::BadValue);
      return HandFrameEvent::Rejected;
    }
    heartbeat_ = {static_cast<HandState>(frame.data[0]), frame.data[1], getLe<std::uint16_t>(frame.data + 2)};
    return HandFrameEvent::Heartbeat;
  }
  if (id == map_.fault) {
    if (frame.can_dlc != 4) { counters_.count(CanDecodeError::BadDlc); return HandFrameEvent::Rejected; }
    fault_ = {frame.data[0], frame.data[1], getLe<std::uint16_t>(frame.data + 2)};
    return HandFrameEvent::Fault;
  }
  counters_.count(CanDecodeError::UnknownId);
  return HandFrameEvent::Rejected;
}

HandFrameEvent HandStatusAssembler::acceptStatus(StatusKind kind, int finger, const can_frame& frame) noexcept {
  if (frame.can_dlc != 8) {
    counters_.count(CanDecodeError::BadDlc);
    return HandFrameEvent::Rejected;
  }
  const std::uint8_t cycle = frame.data[6];
  if (!pending_started_ || cycle != pending_.cycle) {
    if (pending_started_ && received_mask_ != 0) counters_.count(CanDecodeError::IncompleteCycle);
    pending_started_ = true;
    pending_.cycle = cycle;
    pending_.fingers = map_.fingers;
    pending_.status.fill(0);
    received_mask_ = 0;
  }
  auto& target = kind == StatusKind::JointPosition   ? pending_.joint_position
                 : kind == StatusKind::MotorPosition ? pending_.motor_position
                                                     : pending_.joint_torque;
  const double lsb = kind == StatusKind::JointTorque ? kTorqueLsb : kAngleLsb;
  for (int j = 0; j < kJointsPerFinger; ++j)
    target[static_cast<std::size_t>(finger)][static_cast<std::size_t>(j)] = getLe<std::int16_t>(frame.data + 2 * j) * lsb;
  pending_.status[static_cast<std::size_t>(finger)] |= frame.data[7];
  received_mask_ |= 1U << (3 * finger + static_cast<int>(kind));
  const std::uint32_t all = (1U << (3 * map_.fingers)) - 1;
  if (received_mask_ != all) return HandFrameEvent::None;
  if (have_cycle_ && static_cast<std::uint8_t>(complete_.cycle + 1) != cycle) counters_.count(CanDecodeError::SequenceGap);
  complete_ = pending_;
  have_cycle_ = true;
  received_mask_ = 0;
  pending_started_ = false;
  ++counters_.cycles;
  return HandFrameEvent::CycleComplete;
}

bool decodeCommand(const CanIdMap& map, const can_frame& frame, FingerCommand& out, CanCounters& counters) noexcept {
  ++counters.frames;
  if ((frame.can_id & (CAN_ERR_FLAG | CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0 ||
      !inRange(frame.can_id, map.command_base, map.fingers)) {
    counters.count(CanDecodeError::UnknownId);
    return false;
  }
  if (frame.can_dlc != 8) {
    counters.count(CanDecodeError::BadDlc);
    return false;
  }
  out.finger = static_cast<int>(frame.can_id - map.command_base);
  for (int j = 0; j < kJointsPerFinger; ++j)
    out.theta[static_cast<std::size_t>(j)] = getLe<std::int16_t>(frame.data + 2 * j) * kAngleLsb;
  out.sequence = frame.data[6];
  out.flags = frame.data[7];
  return true;
}

bool isHostHeartbeat(const CanIdMap& map, const can_frame& frame) noexcept {
  return (frame.can_id & (CAN_ERR_FLAG | CAN_EFF_FLAG | CAN_RTR_FLAG)) == 0 && frame.can_id == map.host_heartbeat;
}

}  // namespace graspd::wire::can
