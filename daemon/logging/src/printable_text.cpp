// Printable text for logs and status; see printable_text.hpp.
#include "logging/printable_text.hpp"

#include <cstdint>
#include <cstdio>

namespace graspd::logging {

namespace {

// The length of the well-formed, printable UTF-8 character at text[i], or 0 when the bytes
// there are not one (RFC 3629's table of well-formed sequences).
std::size_t printableCharacter(std::string_view text, std::size_t i) noexcept {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t b0 = byte(i);
  if (b0 < 0x80) return b0 >= 0x20 && b0 != 0x7F ? 1 : 0;
  std::size_t n = 0;
  std::uint32_t code = 0;
  std::uint8_t low = 0x80, high = 0xBF;  // the second byte's range
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2, code = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3, code = b0 & 0x0Fu;
    if (b0 == 0xE0) low = 0xA0;   // no overlong forms
    if (b0 == 0xED) high = 0x9F;  // no surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4, code = b0 & 0x07u;
    if (b0 == 0xF0) low = 0x90;
    if (b0 == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const std::uint8_t b = byte(i + k);
    if (k == 1 ? (b < low || b > high) : (b < 0x80 || b > 0xBF)) return 0;
    code = (code << 6) | (b & 0x3Fu);
  }
  if (code >= 0x80 && code <= 0x9F) return 0;       // C1 controls
  if (code == 0x2028 || code == 0x2029) return 0;   // line and paragraph separators
  return n;
}

}  // namespace

bool isPrintableUtf8(std::string_view text) noexcept {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = printableCharacter(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t n = printableCharacter(text, i);
    if (i + (n == 0 ? 1 : n) > max_bytes) break;
    if (n == 0) {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned>(static_cast<std::uint8_t>(text[i])));
      out += escaped;
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  if (i < text.size()) out += "… (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace graspd::logging
