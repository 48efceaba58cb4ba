// What graspd writes of outside text to its log (logging/printable_text.hpp,
// logging/log_rate_limit.hpp): ids checked as printable UTF-8 against the byte sequences RFC 3629
// calls ill-formed, written out by hand; escaped and cut so that they cannot forge a line; and
// a burst of refusals held to a few lines a second with the rest counted.
#include <catch2/catch.hpp>

#include <string>

#include "logging/log_rate_limit.hpp"
#include "logging/printable_text.hpp"

TEST_CASE("Printable UTF-8: well-formed characters pass, controls and ill-formed sequences do not") {
  using graspd::logging::isPrintableUtf8;
  CHECK(isPrintableUtf8("seed-1_a.b"));
  CHECK(isPrintableUtf8("Greifer \xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA4\x96"));  // é, €, U+1F916
  CHECK(isPrintableUtf8(""));
  for (const char* bad : {"a\nb", "a\rb", "\x1b[2J", "tab\t", "del\x7f",
                          "\xC2\x85",           // U+0085, a C1 control (NEL)
                          "\xE2\x80\xA8",       // U+2028, line separator
                          "\xC0\xAF",           // overlong '/'
                          "\xE0\x80\xAF",       // overlong '/', three bytes
                          "\xED\xA0\x80",       // U+D800, a surrogate
                          "\xF4\x90\x80\x80",   // U+110000, beyond Unicode
                          "\xE2\x82",           // cut short
                          "\xFF", "\x80"}) {
    const std::string text(bad);
    CAPTURE(graspd::logging::printable(text));
    CHECK_FALSE(isPrintableUtf8(text));
  }
  CHECK_FALSE(isPrintableUtf8(std::string("nul\0x", 5)));
}

TEST_CASE("An id in a log line is escaped and cut: it cannot forge a line or move the cursor") {
  using graspd::logging::printable;
  CHECK(printable("seed") == "seed");
  CHECK(printable("a\nINFO forged") == "a\\x0AINFO forged");
  CHECK(printable("\x1b[2J") == "\\x1B[2J");
  CHECK(printable("\xC3\xA9") == "\xC3\xA9");
  const std::string long_id(1 << 20, 'x');
  const std::string cut = printable(long_id);
  CHECK(cut == std::string(128, 'x') + "… (1048576 bytes)");
  // A character is never cut in half at the bound.
  CHECK(printable(std::string(127, 'x') + "\xC3\xA9", 128) == std::string(127, 'x') + "… (129 bytes)");
}

TEST_CASE("A burst of lines is held to its rate, and what was held back is counted for the next second") {
  graspd::logging::LogRateLimit limit(10);
  std::uint64_t held = 0;
  int written = 0;
  const std::int64_t t0 = 5'000'000'000;
  for (int k = 0; k < 10'000; ++k) written += limit.allow(t0 + k * 50'000, held) ? 1 : 0;  // 0.5 s of lines
  CHECK(written == 10);
  CHECK(held == 0);
  CHECK(limit.allow(t0 + 1'000'000'000, held));  // a new second: writes again, and says how many
  CHECK(held == 9'990);
  CHECK(limit.allow(t0 + 2'500'000'000, held));
  CHECK(held == 0);
}
