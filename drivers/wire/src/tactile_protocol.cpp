// Tekscan bridge frames (see the header).
#include "wire/tactile_protocol.hpp"

#include <cstring>

#include "wire/byte_order.hpp"

namespace graspd::wire::tactile {

const char* toString(BridgeState state) noexcept {
  switch (state) {
    case BridgeState::Ok: return "ok";
    case BridgeState::SensorLost: return "sensor_lost";
    case BridgeState::Overload: return "overload";
  }
  return "unknown";
}

std::vector<std::uint8_t> encodeSenselFrame(std::uint32_t sequence, std::uint64_t bridge_time_ns,
                                            int rows, int cols, std::span<const std::uint8_t> sensels) {
  std::vector<std::uint8_t> payload(kSenselHeaderBytes + sensels.size());
  putLe<std::uint64_t>(payload.data(), bridge_time_ns);
  putLe<std::uint16_t>(payload.data() + 8, static_cast<std::uint16_t>(rows));
  putLe<std::uint16_t>(payload.data() + 10, static_cast<std::uint16_t>(cols));
  putLe<std::uint32_t>(payload.data() + 12, 0);
  if (!sensels.empty()) std::memcpy(payload.data() + kSenselHeaderBytes, sensels.data(), sensels.size());
  return encodeFrame(kMagic, kTypeSenselFrame, sequence, payload);
}

std::vector<std::uint8_t> encodeBridgeStatus(std::uint32_t sequence, const BridgeStatus& status) {
  std::array<std::uint8_t, kStatusPayload> payload{};
  payload[0] = static_cast<std::uint8_t>(status.state);
  putLe<std::uint32_t>(payload.data() + 4, status.detail);
  return encodeFrame(kMagic, kTypeBridgeStatus, sequence, payload);
}

bool decodeSenselFrame(const FrameView& frame, SenselFrame& out, DecodeCounters& counters) noexcept {
  if (frame.type != kTypeSenselFrame) {
    counters.count(DecodeError::UnknownType);
    return false;
  }
  const auto& p = frame.payload;
  if (p.size() < kSenselHeaderBytes) {
    counters.count(DecodeError::BadPayload);
    return false;
  }
  const int rows = getLe<std::uint16_t>(p.data() + 8);
  const int cols = getLe<std::uint16_t>(p.data() + 10);
  const std::size_t count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (rows < 1 || rows > kMaxRows || cols < 1 || cols > kMaxCols || p.size() != kSenselHeaderBytes + count) {
    counters.count(DecodeError::BadPayload);
    return false;
  }
  out.bridge_time_ns = getLe<std::uint64_t>(p.data());
  out.sequence = frame.sequence;
  out.rows = rows;
  out.cols = cols;
  std::memcpy(out.sensels.data(), p.data() + kSenselHeaderBytes, count);
  return true;
}

bool decodeBridgeStatus(const FrameView& frame, BridgeStatus& out, DecodeCounters& counters) noexcept {
  if (frame.type != kTypeBridgeStatus) {
    counters.count(DecodeError::UnknownType);
    return false;
  }
  if (frame.payload.size() != kStatusPayload || frame.payload[0] > 2) {
    counters.count(DecodeError::BadPayload);
    return false;
  }
  out.state = static_cast<BridgeState>(frame.payload[0]);
  out.detail = getLe<std::uint32_t>(frame.payload.data() + 4);
  return true;
}

bool extractRegion(const SenselFrame& frame, const FingertipRegion& region,
                   std::span<std::uint8_t, 16> out) noexcept {
  if (region.row0 < 0 || region.col0 < 0 || region.row0 + 4 > frame.rows || region.col0 + 4 > frame.cols)
    return false;
  for (int j = 0; j < 4; ++j)
    std::memcpy(out.data() + 4 * j,
                frame.sensels.data() + static_cast<std::size_t>((region.row0 + j) * frame.cols + region.col0), 4);
  return true;
}

}  // namespace graspd::wire::tactile
