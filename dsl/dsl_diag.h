// Source files, source ranges and the diagnostics engine of the content language.
//
// A diagnostic renders as a good compiler's does:
//   scenarios/x.scenario:3:3: error[E012]: unknown key 'sorce' in 'gauge'
//     3 |   sorce = engine.speed
//       |   ^^^^^
//   help: did you mean 'source'?
//   note: expected one of: at, range, size, source
// Several diagnostics are collected in one run and printed in file order.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace hudsim::dsl {

// One loaded text file. Line and column are computed only when a diagnostic is reported.
struct SourceFile {
  std::string path;   // as given / as resolved from an import (what diagnostics print)
  std::string text;
  std::vector<uint32_t> line_starts;  // byte offset of each line's first character

  SourceFile(std::string path_, std::string text_);
  // 1-based line and column (columns count UTF-8 code points) of a byte offset.
  void line_col(uint32_t offset, int& line, int& col) const;
  std::string_view line_text(int line) const;  // without the newline
};

// A half-open byte range [begin, end) in one file of a SourceManager. file < 0: no location.
struct SourceRange {
  int32_t file = -1;
  uint32_t begin = 0;
  uint32_t end = 0;
  bool valid() const { return file >= 0; }
  SourceRange to(const SourceRange& last) const { return {file, begin, last.end > begin ? last.end : end}; }
};

// Owns every file of one load (the root and its imports). Indices are stable.
class SourceManager {
 public:
  int add(std::string path, std::string text);
  const SourceFile& file(int index) const { return files_[static_cast<size_t>(index)]; }
  int size() const { return static_cast<int>(files_.size()); }

 private:
  std::deque<SourceFile> files_;
};

enum class Severity { Error, Warning };

struct DiagNote {
  enum class Kind { Note, Help } kind = Kind::Note;
  std::string text;
  SourceRange range;  // optional: a located note prints its own source line
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;     // "E012" (errors) or "W101" (warnings)
  std::string message;
  SourceRange range;
  std::string file;  // printed when there is no range (a file that could not be read)
  std::vector<DiagNote> notes;

  Diagnostic& note(std::string text, SourceRange where = {});
  Diagnostic& help(std::string text);
};

// The table of every diagnostic code: used for SARIF rules, the reference and the golden tests.
struct DiagCode {
  const char* code;
  const char* title;
};
const std::vector<DiagCode>& diagnostic_codes();

// Collects diagnostics. References returned by error()/warning() stay valid (deque).
class Diagnostics {
 public:
  explicit Diagnostics(const SourceManager& sources) : sources_(&sources) {}

  Diagnostic& error(std::string code, SourceRange where, std::string message);
  Diagnostic& warning(std::string code, SourceRange where, std::string message);

  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }
  const std::deque<Diagnostic>& all() const { return list_; }
  // Diagnostics in file order (file index, then offset), stable for equal positions.
  std::vector<const Diagnostic*> sorted() const;
  // Takes back the diagnostics reported after the first `count` (a pass that is run again).
  void roll_back(std::size_t count);
  // Warnings become errors (hudlint --strict).
  void promote_warnings();
  // Drops the warnings an author silenced where they occur: a comment `// hudlint: allow W108`
  // (several codes: `allow W108, W119`) at the end of the warning's line or alone on the line above.
  // Errors cannot be silenced. Returns how many warnings were dropped.
  int apply_suppressions();

  // Renderings. `text`: compiler style; `json`: an array with one object per diagnostic;
  // `sarif`: a SARIF 2.1.0 log with one run.
  std::string render_text() const;
  std::string render_json() const;
  std::string render_sarif(std::string_view tool_name, std::string_view tool_version) const;
  std::string render_one(const Diagnostic& d) const;

  const SourceManager& sources() const { return *sources_; }

 private:
  const SourceManager* sources_;
  Diagnostic* duplicate(const std::string& code, SourceRange where, const std::string& message);
  std::deque<Diagnostic> list_;
  std::unordered_set<std::string> seen_;  // code, place and message of every diagnostic reported
  Diagnostic discarded_;  // returned for a repeated diagnostic (same code, place and message)
  int errors_ = 0;
  int warnings_ = 0;
};

// Levenshtein distance, for "did you mean" suggestions.
int edit_distance(std::string_view a, std::string_view b);
// The nearest candidate within a small distance, or empty.
std::string_view nearest(std::string_view word, const std::vector<std::string_view>& candidates);
// Adds "did you mean" (when one is near) and a note listing the candidates ("the signals are: ...",
// sorted, at most 40 then "and N more") to a diagnostic about an unknown `word`.
void suggest(Diagnostic& d, std::string_view word, std::vector<std::string_view> candidates, std::string_view what);

}  // namespace hudsim::dsl
