// crc32 through zlib (see the header).
#include "wire/crc32.hpp"

#include <zlib.h>

namespace graspd::wire {

std::uint32_t crc32Continue(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept {
  return static_cast<std::uint32_t>(
      ::crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) noexcept { return crc32Continue(0, bytes); }

}  // namespace graspd::wire
