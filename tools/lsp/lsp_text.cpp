#include "tools/lsp/lsp_text.h"

#include <algorithm>

namespace hudsim::lsp {

const char* encoding_name(PositionEncoding e) { return e == PositionEncoding::Utf8 ? "utf-8" : "utf-16"; }

std::vector<uint32_t> line_starts(std::string_view text) {
  std::vector<uint32_t> starts{0};
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  return starts;
}

namespace {
// The length in bytes of the UTF-8 sequence at `i` (1 for an invalid or truncated one) and the
// number of UTF-16 code units of its code point (1 for an invalid byte, as it becomes U+FFFD).
void sequence_at(std::string_view text, size_t i, size_t& bytes, int& units) {
  const auto c = static_cast<unsigned char>(text[i]);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  bool valid = n > 0 && i + n <= text.size();
  for (size_t k = 1; valid && k < n; ++k) valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
  bytes = valid ? n : 1;
  units = valid && n == 4 ? 2 : 1;
}

size_t line_end(std::string_view text, const std::vector<uint32_t>& starts, size_t line) {
  return line + 1 < starts.size() ? starts[line + 1] - 1 : text.size();  // before the '\n'
}
}  // namespace

Position position_of(std::string_view text, const std::vector<uint32_t>& starts, uint32_t offset, PositionEncoding enc) {
  if (offset > text.size()) offset = static_cast<uint32_t>(text.size());
  const auto it = std::upper_bound(starts.begin(), starts.end(), offset);
  const size_t line = static_cast<size_t>(it - starts.begin()) - 1;
  Position p{static_cast<int>(line), 0};
  if (enc == PositionEncoding::Utf8) {
    p.character = static_cast<int>(offset - starts[line]);
    return p;
  }
  for (size_t i = starts[line]; i < offset;) {
    size_t bytes;
    int units;
    sequence_at(text, i, bytes, units);
    if (i + bytes > offset) break;  // an offset inside a code point counts from its start
    i += bytes;
    p.character += units;
  }
  return p;
}

uint32_t offset_of(std::string_view text, const std::vector<uint32_t>& starts, Position p, PositionEncoding enc) {
  if (p.line < 0) return 0;
  if (static_cast<size_t>(p.line) >= starts.size()) return static_cast<uint32_t>(text.size());
  const size_t line = static_cast<size_t>(p.line);
  const size_t begin = starts[line], end = line_end(text, starts, line);
  if (p.character <= 0) return static_cast<uint32_t>(begin);
  if (enc == PositionEncoding::Utf8) return static_cast<uint32_t>(std::min(begin + static_cast<size_t>(p.character), end));
  size_t i = begin;
  int count = 0;
  while (i < end) {
    size_t bytes;
    int units;
    sequence_at(text, i, bytes, units);
    if (count + units > p.character) break;  // the position splits a surrogate pair
    count += units;
    i += bytes;
    if (count == p.character) break;
  }
  return static_cast<uint32_t>(i);
}

void Text::assign(std::string text) {
  text_ = std::move(text);
  starts_ = line_starts(text_);
}

bool Text::replace(Position from, Position to, std::string_view with, PositionEncoding enc) {
  const uint32_t a = offset(from, enc), b = offset(to, enc);
  if (a > b) return false;
  text_.replace(a, b - a, with);
  // Lines before the edit keep their starts; the rest are recounted from the edit's line.
  const size_t keep = static_cast<size_t>(std::upper_bound(starts_.begin(), starts_.end(), a) - starts_.begin());
  starts_.resize(keep);
  for (size_t i = a; i < text_.size(); ++i)
    if (text_[i] == '\n') starts_.push_back(static_cast<uint32_t>(i + 1));
  return true;
}

}  // namespace hudsim::lsp
