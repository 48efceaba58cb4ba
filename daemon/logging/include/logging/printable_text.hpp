// PrintableText: text from outside graspd (goal ids, file names a client chose) made safe to
// put into a log line, a status field or a record: at most `max_bytes` of it, every byte that
// is not printable UTF-8 written as \xNN (a newline or an escape code cannot forge a log line
// or move a terminal's cursor), and what was cut said with its length.
//
// isPrintableUtf8 is the check graspd's DDS adapter applies to ids before it takes a goal:
// well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF) with no control
// character (C0, DEL, C1) and no line or paragraph separator (U+2028, U+2029).
// Any thread; allocates (not for the control loop). Never throws.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace graspd::logging {

bool isPrintableUtf8(std::string_view text) noexcept;

// The first max_bytes of text (cut at a character boundary), escaped as above, plus
// "… (N bytes)" when it was longer.
std::string printable(std::string_view text, std::size_t max_bytes = 128);

}  // namespace graspd::logging
