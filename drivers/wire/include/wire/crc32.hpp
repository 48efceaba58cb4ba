// CRC-32 of the TCP frames: the IEEE 802.3 / ISO-HDLC polynomial (reflected 0xEDB88320, init
// and final XOR 0xFFFFFFFF; check value 0xCBF43926 for "123456789"), computed by zlib's
// crc32() — the same function Windows-side bridges get from zlib or from
// RtlComputeCrc32. Real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace graspd::wire {

std::uint32_t crc32(std::span<const std::uint8_t> bytes) noexcept;
// Continues a CRC over more bytes (start with crc32 of the first part).
std::uint32_t crc32Continue(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept;

}  // namespace graspd::wire
