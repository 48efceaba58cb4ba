// Little-endian reads and writes of fixed-width fields at a byte offset — every graspd wire
// format is little-endian (the PA10 and Tekscan hosts and the CAN payloads alike). memcpy-based:
// no alignment assumptions, no undefined behaviour on any input. Real-time safe.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace graspd::wire {

static_assert(std::endian::native == std::endian::little,
              "graspd's wire code assumes a little-endian host (x86-64, arm64)");

template <typename T>
inline T getLe(const std::uint8_t* bytes) noexcept {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

template <typename T>
inline void putLe(std::uint8_t* bytes, T value) noexcept {
  std::memcpy(bytes, &value, sizeof(T));
}

}  // namespace graspd::wire
