// The Tekscan bridge protocol (docs/protocols.md, "Tekscan bridge"): the Windows-side bridge
// streams the sensor sheet over TCP in stream frames (wire/stream_frame.hpp) with magic "TKSC".
//
//   type 1  SenselFrame   bridge → graspd   u64 bridge_time_ns, u16 rows, u16 cols,
//                                            u32 reserved (0), rows·cols u8 sensels row-major
//   type 2  BridgeStatus  bridge → graspd   u8 state (0 ok, 1 sensor lost, 2 overload),
//                                            u8 reserved[3], u32 detail
//
// Sensels are the Tekscan raw 8-bit values (0 = no load). bridge_time_ns is the bridge's own
// monotonic clock (not comparable with graspd's; used for rate and gaps only).
// Which sensels form each fingertip's 4 × 4 active region is configuration (FingertipRegion).
// Decoding is allocation-free and never throws.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "wire/stream_frame.hpp"

namespace graspd::wire::tactile {

inline constexpr std::uint32_t kMagic = magicOf("TKSC");
inline constexpr std::uint8_t kTypeSenselFrame = 1;
inline constexpr std::uint8_t kTypeBridgeStatus = 2;
inline constexpr int kMaxRows = 64;
inline constexpr int kMaxCols = 64;
inline constexpr std::size_t kMaxSensels = kMaxRows * kMaxCols;
inline constexpr std::size_t kSenselHeaderBytes = 16;
inline constexpr std::size_t kMaxPayload = kSenselHeaderBytes + kMaxSensels;
inline constexpr std::size_t kStatusPayload = 8;

enum class BridgeState : std::uint8_t { Ok = 0, SensorLost = 1, Overload = 2 };
const char* toString(BridgeState state) noexcept;

struct SenselFrame {
  std::uint64_t bridge_time_ns = 0;
  std::uint32_t sequence = 0;
  int rows = 0;
  int cols = 0;
  std::array<std::uint8_t, kMaxSensels> sensels{};  // first rows·cols used, row-major
};

struct BridgeStatus {
  BridgeState state = BridgeState::Ok;
  std::uint32_t detail = 0;
};

// A fingertip's 4 × 4 active region: sensel (row0 + j, col0 + i) is region sensel 4·j + i.
struct FingertipRegion {
  int row0 = 0;
  int col0 = 0;
};

// Encoders (bridge side and tests).
std::vector<std::uint8_t> encodeSenselFrame(std::uint32_t sequence, std::uint64_t bridge_time_ns,
                                            int rows, int cols, std::span<const std::uint8_t> sensels);
std::vector<std::uint8_t> encodeBridgeStatus(std::uint32_t sequence, const BridgeStatus& status);

// Payload decoders: false (and a counted BadPayload / UnknownType) when the payload does not fit.
bool decodeSenselFrame(const FrameView& frame, SenselFrame& out, DecodeCounters& counters) noexcept;
bool decodeBridgeStatus(const FrameView& frame, BridgeStatus& out, DecodeCounters& counters) noexcept;

// Copies one fingertip's region out of a frame; false when the region does not lie inside it.
bool extractRegion(const SenselFrame& frame, const FingertipRegion& region,
                   std::span<std::uint8_t, 16> out) noexcept;

}  // namespace graspd::wire::tactile
