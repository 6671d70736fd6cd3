#include "tools/lsp/lsp_completion.h"

#include <fmt/format.h>

#include <cctype>
#include <set>
#include <string_view>

#include "dsl/dsl.h"
#include "dsl/dsl_editor.h"

namespace hudsim::lsp {

using nlohmann::json;

namespace {

// CompletionItemKind of the protocol.
enum ItemKind { kFunction = 3, kVariable = 6, kProperty = 10, kUnit = 11, kValue = 12, kEnumMember = 20, kStruct = 22 };

bool word_char(unsigned char c) { return std::isalnum(c) || c == '_' || c == '.' || c == '%' || c >= 0x80; }
bool ident_char(unsigned char c) { return std::isalnum(c) || c == '_' || c == '.'; }

std::string_view rtrim(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The identifier (names may hold dots) that ends `s`, or empty.
std::string_view last_ident(std::string_view s) {
  size_t i = s.size();
  while (i > 0 && ident_char(static_cast<unsigned char>(s[i - 1]))) --i;
  std::string_view word = s.substr(i);
  return !word.empty() && !std::isdigit(static_cast<unsigned char>(word[0])) ? word : std::string_view{};
}

// Does `s` end in a number (123, 0.5, 1e3, 0..2500) or a tuple of numbers ((1, 2.5, -3))?
bool ends_in_number(std::string_view s) {
  if (!s.empty() && s.back() == ')') {
    const size_t open = s.rfind('(');
    if (open == std::string_view::npos) return false;
    const std::string_view inner = s.substr(open + 1, s.size() - open - 2);
    bool digit = false;
    for (char c : inner) {
      if (std::isdigit(static_cast<unsigned char>(c))) digit = true;
      else if (c != '.' && c != ',' && c != ' ' && c != '-' && c != '+' && c != 'e' && c != 'E') return false;
    }
    return digit;
  }
  size_t i = s.size();
  bool digit = false;
  while (i > 0) {
    const char c = s[i - 1];
    if (std::isdigit(static_cast<unsigned char>(c))) digit = true;
    else if (c != '.' && c != 'e' && c != 'E') break;
    --i;
  }
  if (!digit || i == s.size()) return false;
  if (!std::isdigit(static_cast<unsigned char>(s[i])) && s[i] != '.') return false;
  return i == 0 || (!std::isalpha(static_cast<unsigned char>(s[i - 1])) && s[i - 1] != '_');
}

// The key whose value or labels are being written: the identifier before the line's last lone '=',
// else the line's first word.
std::string_view entry_key(std::string_view before, bool& after_equals) {
  after_equals = false;
  for (size_t i = before.size(); i-- > 0;) {
    if (before[i] != '=') continue;
    const bool part_of_operator = (i > 0 && std::string_view("<>=!").find(before[i - 1]) != std::string_view::npos) ||
                                  (i + 1 < before.size() && before[i + 1] == '=');
    if (part_of_operator) continue;
    after_equals = true;
    return last_ident(rtrim(before.substr(0, i)));
  }
  size_t b = 0;
  while (b < before.size() && (before[b] == ' ' || before[b] == '\t')) ++b;
  size_t e = b;
  while (e < before.size() && ident_char(static_cast<unsigned char>(before[e]))) ++e;
  return before.substr(b, e - b);
}

// The signal compared in the condition that `before` ends in (`fuel.level <= 1`, `x in 0.1..0.3`).
std::string_view compared_signal(std::string_view before) {
  size_t i = before.size();
  while (i > 0 && (std::isdigit(static_cast<unsigned char>(before[i - 1])) || std::string_view(".eE-+ ()").find(before[i - 1]) != std::string_view::npos))
    --i;
  std::string_view head = rtrim(before.substr(0, i));
  for (std::string_view op : {"<=", ">=", "==", "!=", "<", ">"})
    if (head.size() >= op.size() && head.substr(head.size() - op.size()) == op) {
      head = rtrim(head.substr(0, head.size() - op.size()));
      while (!head.empty() && head.back() == ')') head = rtrim(head.substr(0, head.size() - 1));  // abs(x) < ...
      return last_ident(head);
    }
  if (head.size() >= 3 && head.substr(head.size() - 3) == " in") return last_ident(rtrim(head.substr(0, head.size() - 3)));
  return {};
}

class Builder {
 public:
  Builder(const Document& doc, PositionEncoding enc, uint32_t begin, uint32_t end) {
    const Position a = doc.text.position(begin, enc), b = doc.text.position(end, enc);
    range_ = {{"start", {{"line", a.line}, {"character", a.character}}}, {"end", {{"line", b.line}, {"character", b.character}}}};
  }
  void add(std::string label, int kind, std::string detail, std::string doc = {}, std::string sort = {}) {
    if (!seen_.insert(label).second) return;
    json item = {{"label", label}, {"kind", kind}, {"textEdit", {{"range", range_}, {"newText", label}}}};
    if (!detail.empty()) item["detail"] = std::move(detail);
    if (!doc.empty()) item["documentation"] = {{"kind", "markdown"}, {"value", std::move(doc)}};
    if (!sort.empty()) item["sortText"] = std::move(sort) + label;
    items_.push_back(std::move(item));
  }
  json list() { return {{"isIncomplete", false}, {"items", std::move(items_)}}; }

 private:
  json range_;
  json items_ = json::array();
  std::set<std::string> seen_;
};

void add_keys(Builder& out, const dsl::EntryPath& path, uint32_t offset) {
  if (!path.section) return;
  std::set<std::string_view> present;
  if (path.siblings)
    for (const dsl::Entry& e : *path.siblings)
      if (!(e.key_range.begin <= offset && offset <= e.key_range.end)) present.insert(e.key);
  for (const dsl::Key& k : path.section->keys) {
    if (k.card != dsl::Card::Many && present.count(k.name)) continue;
    std::string doc = std::string(k.doc);
    if (k.has_value) doc += "\n\n" + k.value.describe();
    out.add(std::string(k.name), k.section ? kStruct : kProperty, dsl::key_form(k), doc,
            k.card == dsl::Card::Required ? "0" : "1");
  }
}

void add_signals(Builder& out, const LintResult& lint, const dsl::File& ast, bool conditions) {
  for (const dsl::SensorDesc& s : lint.tree.machine.sensors.sensors)
    out.add(s.name, kVariable, s.unit.empty() ? std::string("dimensionless") : s.unit, s.doc);
  if (ast.kind != "scenario") return;
  for (const dsl::ScenarioSignal& s : dsl::scenario_signals())
    out.add(std::string(s.name), kVariable, std::string(s.unit), std::string(s.doc));
  for (const dsl::ZoneDesc& z : lint.tree.world.zones) {
    out.add(fmt::format("place.{}.inside", z.name), kVariable, "1 inside, 0 outside", fmt::format("inside the zone '{}'", z.name));
    out.add(fmt::format("place.{}.distance", z.name), kVariable, "m", fmt::format("distance to the zone '{}'", z.name));
  }
  if (!conditions) return;
  for (const dsl::Entry& top : ast.entries)
    for (const dsl::Entry& e : top.children)
      if (e.key == "condition" && !e.labels.empty() && e.labels[0].kind == dsl::ExprKind::Name)
        out.add(e.labels[0].text, kFunction, "named condition");
}

void add_units(Builder& out, const LintResult& lint, const dsl::EntryPath& path, std::string_view before) {
  bool have_dim = false;
  dsl::Dim dim;
  std::string own;  // the compared signal's display unit
  if (std::string_view signal = compared_signal(before); !signal.empty()) {
    if (const dsl::SensorDesc* s = lint.tree.machine.sensors.find(std::string(signal))) {
      have_dim = true;
      dim = s->dim;
      own = s->unit;
    }
    for (const dsl::ScenarioSignal& s : dsl::scenario_signals())
      if (s.name == signal) {
        have_dim = true;
        dim = s.dim;
      }
  }
  bool after_equals = false;
  const std::string_view key_name = entry_key(before, after_equals);
  if (!have_dim && path.section)
    if (const dsl::Key* k = path.section->find(key_name)) have_dim = dsl::key_dimension(*k, dim);
  if (have_dim) {
    if (!own.empty()) out.add(own, kUnit, fmt::format("{} (the signal's unit)", dim.name()), {}, "0");
    for (const dsl::UnitEntry* u : dsl::units_of(dim)) out.add(std::string(u->name), kUnit, dim.name(), std::string(u->doc), "1");
    if (!dim.dimensionless()) out.add(dim.si_unit(), kUnit, fmt::format("{} (SI)", dim.name()), {}, "1");
    return;
  }
  for (const dsl::UnitEntry& u : dsl::unit_table())
    out.add(std::string(u.name), kUnit, u.dim.dimensionless() ? "dimensionless" : u.dim.name(), std::string(u.doc), "2");
}

void add_values(Builder& out, const LintResult& lint, const dsl::File& ast, const dsl::Type& t) {
  switch (t.kind) {
    case dsl::TypeKind::Signal: add_signals(out, lint, ast, false); break;
    case dsl::TypeKind::Condition: add_signals(out, lint, ast, true); break;
    case dsl::TypeKind::Enum:
      for (std::string_view c : t.choices) out.add(std::string(c), kEnumMember, "choice");
      break;
    case dsl::TypeKind::Bool:
      for (const char* v : {"on", "off", "true", "false"}) out.add(v, kValue, "on/off");
      break;
    case dsl::TypeKind::Colour:
      for (const auto& [name, rgb] : dsl::colour_names()) out.add(std::string(name), kValue, fmt::format("#{:06x}", rgb));
      break;
    default: break;
  }
}

}  // namespace

json completion_at(const Document& doc, const LintResult& lint, uint32_t offset, PositionEncoding enc) {
  const std::string& text = doc.text.str();
  if (offset > text.size()) offset = static_cast<uint32_t>(text.size());
  // The word being typed, and what the line holds before it.
  uint32_t start = offset;
  while (start > 0 && word_char(static_cast<unsigned char>(text[start - 1]))) --start;
  const uint32_t line_start = doc.text.starts()[static_cast<size_t>(doc.text.position(offset, PositionEncoding::Utf8).line)];
  std::string_view before = std::string_view(text).substr(line_start, start - line_start);
  // A number run into its unit ("600k"): the unit part is the word.
  bool number_first = false;
  if (start < offset && std::isdigit(static_cast<unsigned char>(text[start]))) {
    uint32_t u = start;
    while (u < offset && (std::isdigit(static_cast<unsigned char>(text[u])) || text[u] == '.')) ++u;
    if (u == offset) return Builder(doc, enc, offset, offset).list();  // a number being typed
    number_first = true;
    before = std::string_view(text).substr(line_start, u - line_start);
    start = u;
  }
  // Inside a comment or a string: nothing.
  {
    bool in_string = false;
    for (size_t i = 0; i < before.size(); ++i) {
      if (before[i] == '"') in_string = !in_string;
      if (!in_string && before[i] == '/' && i + 1 < before.size() && before[i + 1] == '/') return Builder(doc, enc, offset, offset).list();
    }
    if (in_string) return Builder(doc, enc, offset, offset).list();
  }
  Builder out(doc, enc, start, offset);
  if (lint.index < 0) return out.list();
  const dsl::File& ast = lint.session.loaded(lint.index).ast;
  const dsl::EntryPath path = dsl::entry_path_at(ast, offset);
  const std::string_view b = rtrim(before);

  if (number_first || ends_in_number(b)) {
    add_units(out, lint, path, b);
    return out.list();
  }
  if (b.empty() || b.back() == '{' || b.back() == ';' || b.back() == '}') {
    add_keys(out, path, offset);
    return out.list();
  }
  const std::string_view word = last_ident(b);
  static const std::set<std::string_view> kConditionWords = {"when", "and", "or", "not", "enter", "leave"};
  if (kConditionWords.count(word) || (b.size() >= 4 && b.substr(b.size() - 4) == "abs(")) {
    add_signals(out, lint, ast, ast.kind == "scenario");
    return out.list();
  }
  bool after_equals = false;
  const std::string_view key_name = entry_key(b, after_equals);
  const dsl::Key* key = path.section ? path.section->find(key_name) : nullptr;
  if (!key) return out.list();
  if (after_equals && b.back() == '=') {
    if (key->has_value) add_values(out, lint, ast, key->value);
    return out.list();
  }
  if (!after_equals)
    for (const dsl::Label& l : key->labels)
      if (l.name == "gauge" || l.name == "gauges") {
        for (const dsl::GaugeDesc& g : lint.tree.hud.gauges) out.add(g.name, kValue, "a gauge of the HUD", g.source);
        break;
      }
  return out.list();
}

}  // namespace hudsim::lsp
