// UTF-8 in the content language: sources are UTF-8; what the lexer accepts in strings and what every
// JSON rendering of a diagnostic writes are checked here (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hudsim::dsl {

// The UTF-8 byte-order mark, accepted (and skipped) at the start of a source file.
inline constexpr std::string_view kUtf8Bom = "\xef\xbb\xbf";

// Length (1-4) of the valid UTF-8 sequence starting at s[i], or 0 when the bytes there are not one;
// the code point goes to `cp` when it is valid.
std::size_t utf8_sequence(std::string_view s, std::size_t i, std::uint32_t& cp);
// `s` with every byte that starts no valid sequence replaced by U+FFFD.
std::string valid_utf8(std::string_view s);
// The body of a JSON string literal for `s` (no quotes): '"', '\\' and control characters
// escaped, invalid UTF-8 replaced by U+FFFD; the result is always valid JSON text.
std::string json_escape(std::string_view s);

}  // namespace hudsim::dsl
