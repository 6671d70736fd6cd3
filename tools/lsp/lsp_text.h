// Positions in a text as the Language Server Protocol counts them: a zero-based line and a
// character offset in the negotiated position encoding (UTF-8 bytes, or UTF-16 code units, the
// protocol's default). Lines end at '\n' (a '\r' before it belongs to its line, as in the
// content language's own line numbers). Invalid UTF-8 counts one unit per byte.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::lsp {

enum class PositionEncoding { Utf8, Utf16 };
const char* encoding_name(PositionEncoding e);  // "utf-8", "utf-16"

struct Position {
  int line = 0;
  int character = 0;
  bool operator==(const Position&) const = default;
};

// Byte offsets of each line's first character.
std::vector<uint32_t> line_starts(std::string_view text);

// The position of a byte offset (clamped to the text).
Position position_of(std::string_view text, const std::vector<uint32_t>& starts, uint32_t offset, PositionEncoding enc);
// The byte offset of a position. A line past the end gives the text's end; a character past the end
// of its line gives the line's end (before its '\n'), as the protocol asks; a character inside a
// multi-unit code point gives that code point's start.
uint32_t offset_of(std::string_view text, const std::vector<uint32_t>& starts, Position p, PositionEncoding enc);

// A document's text with its line index, edited by ranges (incremental sync).
class Text {
 public:
  Text() = default;
  explicit Text(std::string text) { assign(std::move(text)); }
  void assign(std::string text);
  // Replaces [from, to) (positions in `enc`) by `with`; false when from is after to.
  bool replace(Position from, Position to, std::string_view with, PositionEncoding enc);
  const std::string& str() const { return text_; }
  const std::vector<uint32_t>& starts() const { return starts_; }
  Position position(uint32_t offset, PositionEncoding enc) const { return position_of(text_, starts_, offset, enc); }
  uint32_t offset(Position p, PositionEncoding enc) const { return offset_of(text_, starts_, p, enc); }

 private:
  std::string text_;
  std::vector<uint32_t> starts_{0};
};

}  // namespace hudsim::lsp
