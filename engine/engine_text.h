// Small text helpers shared by the engine's file formats (input files, recordings):
// located errors `file:line:col: error: message`, exact number parsing, "did you mean" hints.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::engine {

// A located error in a text file. what() is the full message `file:line:col: error: message`
// (line and col are 1-based; 0 means "the whole file" and is left out).
class TextError : public std::runtime_error {
 public:
  TextError(std::string file, int line, int col, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int col() const { return col_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int col_;
  std::string message_;
};

// One field of a split line: its text (trimmed) and its 1-based column in the line.
struct TextField {
  std::string_view text;
  int col = 1;
};

// Removes a trailing '\r' and a '#' comment; returns the rest (not trimmed).
std::string_view strip_comment(std::string_view line);
std::string_view trim(std::string_view s);
// Splits on `sep`, trimming each field; columns are 1-based positions of the trimmed text.
void split_fields(std::string_view line, char sep, std::vector<TextField>& out);
// Splits on runs of blanks (space, tab).
void split_words(std::string_view line, std::vector<TextField>& out);

// Parses the whole text as a double (decimal or hex float). Round-trips with format_exact().
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);
// Shortest text that parses back to exactly `v` (bit-identical, including -0.0).
std::string format_exact(double v);

// The candidate closest to `word` by edit distance, if close enough to be a plausible typo.
std::optional<std::string_view> closest_match(std::string_view word, std::span<const std::string_view> candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace hudsim::engine
