#include "dsl/dsl_check.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {

namespace {

// The byte offset of a 1-based line and column (columns count code points) in a source file.
bool offset_of(const SourceFile& f, int line, int column, uint32_t& out) {
  if (line < 1 || static_cast<size_t>(line) > f.line_starts.size() || column < 1) return false;
  uint32_t at = f.line_starts[static_cast<size_t>(line) - 1];
  for (int c = 1; c < column && at < f.text.size() && f.text[at] != '\n';) {
    ++at;
    if (at >= f.text.size() || (static_cast<unsigned char>(f.text[at]) & 0xC0) != 0x80) ++c;
  }
  out = at;
  return true;
}

const Entry* entry_at(const std::vector<Entry>& entries, uint32_t offset) {
  for (const Entry& e : entries) {
    if (e.range.begin == offset || e.key_range.begin == offset) return &e;
    if (e.range.begin <= offset && offset < e.range.end)
      if (const Entry* inner = entry_at(e.children, offset)) return inner;
  }
  return nullptr;
}

void check_expr(Diagnostics& diags, const Expr& x) {
  if (x.kind == ExprKind::Number && !std::isfinite(x.number)) {
    std::string_view literal;
    if (x.range.valid()) {
      const SourceFile& f = diags.sources().file(x.range.file);
      if (x.range.begin <= x.range.end && x.range.end <= f.text.size())
        literal = std::string_view(f.text).substr(x.range.begin, x.range.end - x.range.begin);
    }
    const bool written_finite = std::isfinite(x.written);
    Diagnostic& d = diags.error(
        "E040", x.range,
        std::isnan(x.number)
            ? fmt::format("`{}` is not a finite number: its unit's arithmetic gives NaN", literal)
            : fmt::format("`{}` is not a finite number: it is {}inf in SI units", literal, x.number > 0 ? "+" : "-"));
    if (written_finite && x.has_unit && !std::isnan(x.number))
      d.note(fmt::format("{} {} is beyond the largest number a double holds (about 1.8e308) once converted to SI",
                         x.written, x.text));
    d.help("write the value in a unit of its own size; an infinite or undefined value cannot be simulated");
    return;
  }
  for (const Expr& a : x.args) check_expr(diags, a);
}

void check_entry(Diagnostics& diags, const Entry& e) {
  for (const Expr& l : e.labels) check_expr(diags, l);
  if (e.has_value) check_expr(diags, e.value);
  if (e.has_when) check_expr(diags, *e.when);
  for (const Entry& c : e.children) check_entry(diags, c);
}

}  // namespace

void check_finite_numbers(Diagnostics& diags, const File& file) {
  for (const Entry& e : file.entries) check_entry(diags, e);
}

BuildFinding finding_from_message(std::string_view message, std::string_view code) {
  BuildFinding f;
  f.code = std::string(code);
  std::string_view rest = message;
  // "path:line:col: message"
  for (size_t colon = rest.find(':'); colon != std::string_view::npos; colon = rest.find(':', colon + 1)) {
    size_t p = colon + 1;
    auto digits = [&](int& value) {
      const size_t start = p;
      value = 0;
      while (p < rest.size() && std::isdigit(static_cast<unsigned char>(rest[p])) && p - start < 9)
        value = value * 10 + (rest[p++] - '0');
      return p > start;
    };
    int line = 0, column = 0;
    if (!digits(line) || p >= rest.size() || rest[p] != ':') continue;
    ++p;
    if (!digits(column) || p + 1 >= rest.size() || rest[p] != ':' || rest[p + 1] != ' ') continue;
    // The path runs from the last ": " before it ("x.machine: hydraulics: x.machine:3:5: ...").
    const size_t start = rest.rfind(": ", colon);
    f.where.file = std::string(rest.substr(start == std::string_view::npos ? 0 : start + 2,
                                           colon - (start == std::string_view::npos ? 0 : start + 2)));
    f.where.line = line;
    f.where.column = column;
    rest = rest.substr(p + 2);
    break;
  }
  // "path: message" (a content file named without a position)
  if (f.where.line == 0) {
    const size_t colon = rest.find(": ");
    if (colon != std::string_view::npos) {
      const std::string_view head = rest.substr(0, colon);
      for (std::string_view kind : content_kinds())
        if (head.size() > kind.size() + 1 && head.substr(head.size() - kind.size()) == kind &&
            head[head.size() - kind.size() - 1] == '.') {
          f.file = std::string(head);
          rest = rest.substr(colon + 2);
          break;
        }
    }
  }
  if (rest.rfind("error: ", 0) == 0) rest.remove_prefix(7);
  f.message = std::string(rest);
  return f;
}

SourceRange range_of(const Session& session, const SourceRef& where, std::string_view key) {
  if (where.line <= 0) return {};
  for (int i = 0; i < session.sources.size(); ++i) {
    const SourceFile& f = session.sources.file(i);
    if (f.path != where.file) continue;
    uint32_t offset = 0;
    if (!offset_of(f, where.line, where.column, offset)) return {};
    const int file_index = session.loaded_of_source(i);
    const Entry* e = file_index >= 0 ? entry_at(session.loaded(file_index).ast.entries, offset) : nullptr;
    if (!e) return session.range_at(where.file, where.line, where.column);
    if (!key.empty())
      for (const Entry& c : e->children)
        if (c.key == key) return c.has_value ? c.value.range : c.range;
    // The key is not written (its default applies) or the finding is about the whole entry: the
    // entry's key word and its labels (`joint a revolute`).
    SourceRange r = e->key_range;
    if (!e->labels.empty()) r = r.to(e->labels.back().range);
    return r;
  }
  return {};
}

Diagnostic& report_finding(Session& session, const BuildFinding& finding) {
  const SourceRange at = range_of(session, finding.where, finding.key);
  std::string message = finding.message;
  if (!at.valid() && finding.where.line > 0)  // a file outside the session: keep its position in the text
    message = fmt::format("{}:{}:{}: {}", finding.where.file, finding.where.line, finding.where.column, message);
  Diagnostic& d = session.diags.error(finding.code.empty() ? "E041" : finding.code, at, message);
  if (!at.valid()) d.file = finding.where.line > 0 ? finding.where.file : finding.file;
  if (!finding.key.empty() && at.valid()) {
    // Say so when the key is not written: the finding is about its default.
    bool written = false;
    const SourceRange key_range = range_of(session, finding.where, {});
    written = !(key_range.begin == at.begin && key_range.end == at.end);
    if (!written) d.note(fmt::format("`{}` is not written here: its default applies", finding.key));
  }
  for (const BuildNote& n : finding.notes) d.note(n.text, range_of(session, n.where, n.key));
  if (!finding.help.empty()) d.help(finding.help);
  return d;
}

void check_tree(Session& session, const ContentTree& tree, int root, const CheckOptions& checks) {
  const int before = session.diags.error_count();
  LintContext context{session, tree, root};
  run_lints(context);
  if (session.diags.error_count() != before || !checks.build) return;
  std::vector<BuildFinding> findings;
  checks.build(session, tree, root, findings);
  for (const BuildFinding& f : findings) report_finding(session, f);
}

int load_and_check(Session& session, const std::string& path, ContentTree& tree, const CheckOptions& checks) {
  const int before = session.diags.error_count();
  const int index = load_any(session, path, tree);
  if (index >= 0 && session.diags.error_count() == before) check_tree(session, tree, index, checks);
  session.diags.apply_suppressions();
  return index;
}

}  // namespace hudsim::dsl
