#include "dsl/dsl_diag.h"

#include "dsl/dsl_utf8.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>

#include <algorithm>

namespace hudsim::dsl {

SourceFile::SourceFile(std::string path_, std::string text_) : path(std::move(path_)), text(std::move(text_)) {
  line_starts.push_back(0);
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(i + 1);
}

void SourceFile::line_col(uint32_t offset, int& line, int& col) const {
  if (offset > text.size()) offset = static_cast<uint32_t>(text.size());
  auto it = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
  size_t index = static_cast<size_t>(it - line_starts.begin()) - 1;
  line = static_cast<int>(index) + 1;
  col = 1;
  // A byte-order mark before the first line is no column.
  const uint32_t from = index == 0 && std::string_view(text).starts_with(kUtf8Bom) && offset >= kUtf8Bom.size()
                            ? static_cast<uint32_t>(kUtf8Bom.size())
                            : line_starts[index];
  // A column per code point; each byte that is not UTF-8 counts as one (as the snippet shows it).
  const std::string_view t(text);
  for (uint32_t i = from; i < offset; ++col) {
    uint32_t cp = 0;
    const size_t n = utf8_sequence(t, i, cp);
    i += n == 0 ? 1 : static_cast<uint32_t>(n);
  }
}

std::string_view SourceFile::line_text(int line) const {
  if (line < 1 || static_cast<size_t>(line) > line_starts.size()) return {};
  uint32_t begin = line_starts[static_cast<size_t>(line) - 1];
  if (line == 1 && std::string_view(text).starts_with(kUtf8Bom)) begin = static_cast<uint32_t>(kUtf8Bom.size());
  uint32_t end = begin;
  while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
  return std::string_view(text).substr(begin, end - begin);
}

int SourceManager::add(std::string path, std::string text) {
  files_.emplace_back(std::move(path), std::move(text));
  return static_cast<int>(files_.size()) - 1;
}

Diagnostic& Diagnostic::note(std::string text, SourceRange where) {
  notes.push_back({DiagNote::Kind::Note, std::move(text), where});
  return *this;
}
Diagnostic& Diagnostic::help(std::string text) {
  notes.push_back({DiagNote::Kind::Help, std::move(text), {}});
  return *this;
}

const std::vector<DiagCode>& diagnostic_codes() {
  static const std::vector<DiagCode> codes = {
      {"E001", "cannot read file"},
      {"E002", "missing or malformed header line `hudsim <version> <kind>`"},
      {"E003", "unsupported language version"},
      {"E004", "unknown content kind"},
      {"E005", "unexpected character"},
      {"E006", "unterminated string"},
      {"E007", "malformed number"},
      {"E008", "malformed colour"},
      {"E009", "unexpected token"},
      {"E010", "unknown unit"},
      {"E011", "dimension mismatch"},
      {"E012", "unknown key"},
      {"E013", "missing required key"},
      {"E014", "duplicate key"},
      {"E015", "wrong value type"},
      {"E016", "value not among the allowed values"},
      {"E017", "key never read by the loader"},
      {"E018", "imported file not found"},
      {"E019", "import cycle"},
      {"E020", "imported file of the wrong kind"},
      {"E021", "wrong number of positional values"},
      {"E022", "unknown name"},
      {"E023", "unknown signal"},
      {"E024", "signal unit incompatible"},
      {"E025", "value out of bounds"},
      {"E026", "input too deeply nested or too large"},
      {"E027", "duplicate name"},
      {"E028", "condition refers to itself"},
      {"E029", "invalid value"},
      {"E030", "entry written in a form its key does not take"},
      {"E031", "expected a condition"},
      {"E032", "unknown gauge"},
      {"E033", "missing import"},
      {"E034", "inverted hysteresis"},
      {"E035", "inverted range"},
      {"E036", "referenced file missing or unreadable"},
      {"E037", "unknown value path"},
      {"E038", "empty sweep"},
      {"E039", "zip axes of unequal length"},
      {"E040", "not a finite number"},
      {"E041", "refused by the model builder"},
      {"E042", "joint graph without a path to the ground"},
      {"E043", "closed loop cannot be assembled"},
      {"E044", "not a readable image"},
      {"E045", "area of zero or negative size"},
      {"E046", "refused by the machine's builders"},
      {"W101", "condition is never true"},
      {"W102", "condition is always true"},
      {"W103", "task unreachable"},
      {"W104", "task can never finish"},
      {"W105", "no task advances the goal"},
      {"W106", "breakdown without a message"},
      {"W107", "gauge outside the windshield"},
      {"W108", "overlapping gauges"},
      {"W109", "windshield cluttered"},
      {"W110", "gauge band outside its range or overlapping another band"},
      {"W111", "ticks do not divide the range"},
      {"W112", "mark outside the range"},
      {"W113", "characters smaller than 16 arcmin or strokes thinner than a display pixel"},
      {"W114", "contrast below 4.5:1 over a worst-case background"},
      {"W115", "more than 4 colours"},
      {"W116", "blink rate outside 0.8..5 Hz or above 3 flashes per second"},
      {"W117", "red without a second cue"},
      {"W118", "banners in one slot that can hold at once at the same priority"},
      {"W119", "messages of two rules that can hold at once"},
      {"W120", "highlight of a gauge that is hidden or not drawn then"},
      {"W121", "a task shows and hides the same gauge"},
      {"W122", "deadband as wide as the signal's range"},
      {"W123", "a breakdown and its HUD banner disagree"},
      {"W124", "device input bound to more than one control"},
      {"W125", "driving control without a keyboard binding"},
      {"E055", "control character or invalid UTF-8 in a string"},
      {"E056", "not a readable content file (a folder, a device, or over the size limit)"},
  };
  return codes;
}

namespace {

// What makes two reports the same diagnostic: code, place and message.
std::string identity(const std::string& code, SourceRange where, const std::string& message) {
  return fmt::format("{}\x1f{}\x1f{}\x1f{}\x1f{}", code, where.file, where.begin, where.end, message);
}

}  // namespace

Diagnostic* Diagnostics::duplicate(const std::string& code, SourceRange where, const std::string& message) {
  // One hash lookup per report: a file of many thousand errors stays linear.
  if (!seen_.insert(identity(code, where, message)).second) {
    discarded_ = Diagnostic{};
    return &discarded_;
  }
  return nullptr;
}

Diagnostic& Diagnostics::error(std::string code, SourceRange where, std::string message) {
  if (Diagnostic* d = duplicate(code, where, message)) return *d;
  ++errors_;
  list_.push_back({Severity::Error, std::move(code), std::move(message), where, {}, {}});
  return list_.back();
}

Diagnostic& Diagnostics::warning(std::string code, SourceRange where, std::string message) {
  if (Diagnostic* d = duplicate(code, where, message)) return *d;
  ++warnings_;
  list_.push_back({Severity::Warning, std::move(code), std::move(message), where, {}, {}});
  return list_.back();
}

void Diagnostics::roll_back(std::size_t count) {
  while (list_.size() > count) {
    const Diagnostic& d = list_.back();
    seen_.erase(identity(d.code, d.range, d.message));
    --(d.severity == Severity::Error ? errors_ : warnings_);
    list_.pop_back();
  }
}

void Diagnostics::promote_warnings() {
  for (auto& d : list_)
    if (d.severity == Severity::Warning) {
      d.severity = Severity::Error;
      --warnings_;
      ++errors_;
    }
}

namespace {
// The codes a `hudlint: allow` comment on this line names (empty: none).
std::vector<std::string> allowed_codes(std::string_view line, bool alone) {
  std::vector<std::string> codes;
  size_t c = line.find("//");
  if (c == std::string_view::npos) return codes;
  if (alone && line.substr(0, c).find_first_not_of(" \t") != std::string_view::npos) return codes;
  std::string_view comment = line.substr(c + 2);
  size_t k = comment.find("hudlint: allow");
  if (k == std::string_view::npos) return codes;
  comment.remove_prefix(k + 14);
  size_t i = 0;
  while (i < comment.size()) {
    while (i < comment.size() && (comment[i] == ' ' || comment[i] == ',' || comment[i] == '\t')) ++i;
    size_t b = i;
    while (i < comment.size() && std::isalnum(static_cast<unsigned char>(comment[i]))) ++i;
    if (i == b) break;
    codes.emplace_back(comment.substr(b, i - b));
  }
  return codes;
}
}  // namespace

int Diagnostics::apply_suppressions() {
  std::deque<Diagnostic> kept;
  int dropped = 0;
  for (auto& d : list_) {
    bool silenced = false;
    if (d.severity == Severity::Warning && d.range.valid()) {
      const SourceFile& f = sources_->file(d.range.file);
      int line = 0, col = 0;
      f.line_col(d.range.begin, line, col);
      auto names = [&](int l, bool alone) {
        if (l < 1) return false;
        for (const auto& c : allowed_codes(f.line_text(l), alone))
          if (c == d.code) return true;
        return false;
      };
      silenced = names(line, false) || names(line - 1, true);
    }
    if (silenced) {
      ++dropped;
      --warnings_;
    } else {
      kept.push_back(std::move(d));
    }
  }
  list_ = std::move(kept);
  return dropped;
}

std::vector<const Diagnostic*> Diagnostics::sorted() const {
  std::vector<const Diagnostic*> out;
  for (const auto& d : list_) out.push_back(&d);
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if (a->range.file != b->range.file) return a->range.file < b->range.file;
    return a->range.begin < b->range.begin;
  });
  return out;
}

namespace {

// A source line as the terminal shows it: a tab as a space, a control character or a byte that is
// not UTF-8 as U+FFFD (one column each, as line_col counts them).
std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    uint32_t cp = 0;
    const size_t n = utf8_sequence(text, i, cp);
    if (n == 0) {
      out += "\xef\xbf\xbd";
      ++i;
      continue;
    }
    if (cp == '\t') out += ' ';
    else if (cp < 0x20 || cp == 0x7f) out += "\xef\xbf\xbd";
    else out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

// Prints "  3 |   text" and "    |   ^^^^" for a range (clipped to its first line).
void render_snippet(std::string& out, const SourceFile& f, SourceRange r) {
  int line = 0, col = 0;
  f.line_col(r.begin, line, col);
  std::string_view text = f.line_text(line);
  std::string number = std::to_string(line);
  std::string pad(number.size(), ' ');
  // Underline: columns from col to the range end on this line (at least one caret).
  int end_line = 0, end_col = 0;
  f.line_col(r.end, end_line, end_col);
  int width = 1;
  if (end_line == line && end_col > col) width = end_col - col;
  if (end_line > line) {
    int line_cols = 1;
    for (size_t i = 0; i < text.size(); ++line_cols) {
      uint32_t cp = 0;
      const size_t n = utf8_sequence(text, i, cp);
      i += n == 0 ? 1 : n;
    }
    width = std::max(1, line_cols - col);
  }
  // A very long line (a generated condition of thousands of terms) shows a window around the
  // column, marked with "...", so that one diagnostic stays one screen line.
  constexpr int kBefore = 60, kAfter = 100;
  if (text.size() > static_cast<size_t>(kBefore + kAfter + 40)) {
    auto lead = [&](size_t i) { return i >= text.size() || (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80; };
    size_t at = 0;
    for (int c = 1; at < text.size() && c < col; ++at)
      if (lead(at + 1)) ++c;
    size_t from = 0, cols_before = 0;
    for (size_t i = at; i > 0 && cols_before < static_cast<size_t>(kBefore); --i)
      if (lead(i - 1)) {
        from = i - 1;
        ++cols_before;
      }
    if (cols_before < static_cast<size_t>(kBefore)) from = 0;
    size_t to = at;
    for (int c = 0; to < text.size() && c < kAfter; ++to)
      if (lead(to + 1)) ++c;
    std::string_view window = text.substr(from, to - from);
    bool cut_front = from > 0, cut_back = to < text.size();
    text = window;
    col = static_cast<int>(cols_before) + 1 + (cut_front ? 3 : 0);
    width = std::min(width, kAfter);
    std::string shown = cut_front ? "..." : "";
    shown += printable(text);
    if (cut_back) shown += "...";
    out += fmt::format(" {} | {}\n", number, shown);
  } else {
    out += fmt::format(" {} | {}\n", number, printable(text));
  }
  out += fmt::format(" {} | {}{}\n", pad, std::string(static_cast<size_t>(col - 1), ' '),
                     std::string(static_cast<size_t>(width), '^'));
}

std::string location(const SourceManager& sm, SourceRange r) {
  if (!r.valid() || r.file >= sm.size()) return "hudsim";
  const SourceFile& f = sm.file(r.file);
  int line = 0, col = 0;
  f.line_col(r.begin, line, col);
  return fmt::format("{}:{}:{}", f.path, line, col);
}

const char* severity_name(Severity s) { return s == Severity::Error ? "error" : "warning"; }

}  // namespace

std::string Diagnostics::render_one(const Diagnostic& d) const {
  std::string where = !d.range.valid() && !d.file.empty() ? d.file : location(*sources_, d.range);
  std::string out = fmt::format("{}: {}[{}]: {}\n", where, severity_name(d.severity),
                                d.code, d.message);
  if (d.range.valid() && d.range.file < sources_->size()) render_snippet(out, sources_->file(d.range.file), d.range);
  for (const auto& n : d.notes) {
    const char* kind = n.kind == DiagNote::Kind::Help ? "help" : "note";
    if (n.range.valid() && n.range.file < sources_->size()) {
      out += fmt::format("{}: {}: {}\n", location(*sources_, n.range), kind, n.text);
      render_snippet(out, sources_->file(n.range.file), n.range);
    } else {
      out += fmt::format("{}: {}\n", kind, n.text);
    }
  }
  return out;
}

std::string Diagnostics::render_text() const {
  std::string out;
  for (const Diagnostic* d : sorted()) out += render_one(*d);
  return out;
}

std::string Diagnostics::render_json() const {
  std::string out = "[";
  bool first = true;
  for (const Diagnostic* d : sorted()) {
    int line = 0, col = 0, end_line = 0, end_col = 0;
    std::string file = d->file;
    if (d->range.valid() && d->range.file < sources_->size()) {
      const SourceFile& f = sources_->file(d->range.file);
      f.line_col(d->range.begin, line, col);
      f.line_col(d->range.end, end_line, end_col);
      file = f.path;
    }
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += fmt::format(
        R"({{"file": "{}", "line": {}, "col": {}, "end_line": {}, "end_col": {}, "severity": "{}", "code": "{}", "message": "{}", "notes": [)",
        json_escape(file), line, col, end_line, end_col, severity_name(d->severity), d->code, json_escape(d->message));
    for (size_t i = 0; i < d->notes.size(); ++i) {
      const auto& n = d->notes[i];
      out += fmt::format("{}\"{}: {}\"", i ? ", " : "", n.kind == DiagNote::Kind::Help ? "help" : "note",
                         json_escape(n.text));
    }
    out += "]}";
  }
  out += first ? "]\n" : "\n]\n";
  return out;
}

std::string Diagnostics::render_sarif(std::string_view tool_name, std::string_view tool_version) const {
  std::string out;
  out += "{\n  \"$schema\": \"https://json.schemastore.org/sarif-2.1.0.json\",\n  \"version\": \"2.1.0\",\n";
  out += "  \"runs\": [{\n    \"tool\": {\"driver\": {";
  out += fmt::format("\"name\": \"{}\", \"version\": \"{}\", \"rules\": [", json_escape(tool_name),
                     json_escape(tool_version));
  const auto& codes = diagnostic_codes();
  for (size_t i = 0; i < codes.size(); ++i)
    out += fmt::format("{}\n      {{\"id\": \"{}\", \"shortDescription\": {{\"text\": \"{}\"}}}}", i ? "," : "",
                       codes[i].code, json_escape(codes[i].title));
  out += "]}},\n    \"results\": [";
  bool first = true;
  for (const Diagnostic* d : sorted()) {
    out += first ? "\n      " : ",\n      ";
    first = false;
    std::string message = d->message;
    for (const auto& n : d->notes)
      message += fmt::format("\n{}: {}", n.kind == DiagNote::Kind::Help ? "help" : "note", n.text);
    out += fmt::format(R"({{"ruleId": "{}", "level": "{}", "message": {{"text": "{}"}})", d->code,
                       severity_name(d->severity), json_escape(message));
    if (d->range.valid() && d->range.file < sources_->size()) {
      const SourceFile& f = sources_->file(d->range.file);
      int line = 0, col = 0, end_line = 0, end_col = 0;
      f.line_col(d->range.begin, line, col);
      f.line_col(d->range.end, end_line, end_col);
      if (end_line < line || (end_line == line && end_col <= col)) {
        end_line = line;
        end_col = col + 1;
      }
      out += fmt::format(
          R"(, "locations": [{{"physicalLocation": {{"artifactLocation": {{"uri": "{}"}}, "region": {{"startLine": {}, "startColumn": {}, "endLine": {}, "endColumn": {}}}}}}}])",
          json_escape(f.path), line, col, end_line, end_col);
    }
    out += "}";
  }
  out += first ? "]\n  }]\n}\n" : "\n    ]\n  }]\n}\n";
  return out;
}

// Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
// adjacent characters cost 1 each ("wrold" is 1 away from "world"). Three rows on the stack: no
// allocation (nearest() runs it over every candidate of every unknown name).
int edit_distance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  if (n > 64 || m > 64) return static_cast<int>(std::max(n, m));
  int rows[3][65];
  int *before = rows[0], *prev = rows[1], *cur = rows[2];  // rows i-2, i-1, i
  for (size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    int* t = before;
    before = prev;
    prev = cur;
    cur = t;
  }
  return prev[m];
}

std::string_view nearest(std::string_view word, const std::vector<std::string_view>& candidates) {
  const int limit = std::max<int>(1, static_cast<int>(word.size()) / 3);
  std::string_view best;
  int best_distance = 1 << 30;
  for (auto c : candidates) {
    // The distance is at least the difference in length: skip what cannot be near enough.
    const int apart = std::abs(static_cast<int>(c.size()) - static_cast<int>(word.size()));
    if (apart > limit || apart >= best_distance) continue;
    int d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best_distance <= limit ? best : std::string_view{};
}

}  // namespace hudsim::dsl

namespace hudsim::dsl {
void suggest(Diagnostic& d, std::string_view word, std::vector<std::string_view> candidates, std::string_view what) {
  if (candidates.empty()) return;
  auto near = nearest(word, candidates);
  if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  constexpr size_t kMax = 40;
  std::string list;
  for (size_t i = 0; i < std::min(kMax, candidates.size()); ++i) list += (i ? ", " : "") + std::string(candidates[i]);
  if (candidates.size() > kMax) list += fmt::format(" and {} more", candidates.size() - kMax);
  d.note(fmt::format("the {} are: {}", what, list));
}
}  // namespace hudsim::dsl
