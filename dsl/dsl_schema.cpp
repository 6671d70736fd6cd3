#include "dsl/dsl_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "dsl/dsl_session.h"

namespace hudsim::dsl {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Machine: return "machine";
    case Kind::World: return "world";
    case Kind::Hud: return "hud";
    case Kind::Scenario: return "scenario";
    case Kind::Batch: return "batch";
    case Kind::Controls: return "controls";
  }
  return "?";
}

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> kinds = {Kind::Machine, Kind::World, Kind::Hud, Kind::Scenario, Kind::Batch,
                                          Kind::Controls};
  return kinds;
}

// ---------------------------------------------------------------- types
namespace {
std::string dim_phrase(const Dim& d) {
  if (d.dimensionless()) return "a number";
  std::string n = d.name();
  bool vowel = !n.empty() && std::string_view("aeiou").find(n[0]) != std::string_view::npos;
  return fmt::format("{} {} ({})", vowel ? "an" : "a", n, d.si_unit());
}
Type make(TypeKind k) {
  Type t;
  t.kind = k;
  return t;
}
std::string join(const std::vector<std::string_view>& words, std::string_view sep) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i) out += sep;
    out += words[i];
  }
  return out;
}
}  // namespace

std::string Type::describe() const {
  std::string base;
  switch (kind) {
    case TypeKind::Number:
      base = any_dim ? "a number with any unit" : dim_phrase(dim);
      if (std::isfinite(min) && std::isfinite(max)) base += fmt::format(" from {} to {}", min, max);
      else if (std::isfinite(min)) base += fmt::format(" >= {}", min);
      break;
    case TypeKind::Integer:
      base = "a whole number";
      if (std::isfinite(min) && std::isfinite(max)) base += fmt::format(" from {} to {}", min, max);
      else if (std::isfinite(min)) base += fmt::format(" >= {}", min);
      break;
    case TypeKind::Bool: base = "on/off (true/false)"; break;
    case TypeKind::String: base = "a string"; break;
    case TypeKind::Path: base = "a file path (string)"; break;
    case TypeKind::Colour: base = "a colour (#rrggbb or a name)"; break;
    case TypeKind::Enum: base = "one of " + join(choices, ", "); break;
    case TypeKind::Name: base = "a name"; break;
    case TypeKind::Signal: base = "a signal name"; break;
    case TypeKind::Vector:
      base = fmt::format("a {}-tuple ({}) of {}", size, size == 2 ? "x, y" : "x, y, z",
                         dim.dimensionless() ? "numbers" : dim.name() + "s");
      break;
    case TypeKind::Range:
      base = any_dim ? "a range a..b with any unit" : fmt::format("a range a..b of {}", dim_phrase(dim));
      break;
    case TypeKind::Condition: base = "a condition"; break;
  }
  return list ? "a list of: " + base : base;
}

Type number(Dim d) { Type t = make(TypeKind::Number); t.dim = d; return t; }
Type any_quantity() { Type t = make(TypeKind::Number); t.any_dim = true; return t; }
Type integer() { return make(TypeKind::Integer); }
Type boolean() { return make(TypeKind::Bool); }
Type text() { return make(TypeKind::String); }
Type path() { return make(TypeKind::Path); }
Type colour() { return make(TypeKind::Colour); }
Type one_of(std::vector<std::string_view> choices) { Type t = make(TypeKind::Enum); t.choices = std::move(choices); return t; }
Type name() { return make(TypeKind::Name); }
Type signal() { return make(TypeKind::Signal); }
Type vec(int size, Dim d) { Type t = make(TypeKind::Vector); t.size = size; t.dim = d; return t; }
Type range(Dim d) { Type t = make(TypeKind::Range); t.dim = d; return t; }
Type any_range() { Type t = make(TypeKind::Range); t.any_dim = true; return t; }
Type condition() { return make(TypeKind::Condition); }
Type list_of(Type element) { element.list = true; return element; }

Label label(std::string_view name, Type type, std::string_view doc) { return Label{name, std::move(type), false, doc}; }
Label optional_label(std::string_view name, Type type, std::string_view doc) { return Label{name, std::move(type), true, doc}; }

Key prop(std::string_view name, Type type, std::string_view doc) {
  Key k;
  k.name = name;
  k.doc = doc;
  k.has_value = true;
  k.value = std::move(type);
  return k;
}
Key entry(std::string_view name, std::vector<Label> labels, std::string_view doc) {
  Key k;
  k.name = name;
  k.doc = doc;
  k.labels = std::move(labels);
  return k;
}
Key block(std::string_view name, std::vector<Label> labels, const Section& section, std::string_view doc) {
  Key k;
  k.name = name;
  k.doc = doc;
  k.labels = std::move(labels);
  k.section = &section;
  return k;
}

const Key* Section::find(std::string_view key) const {
  for (const auto& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

// ---------------------------------------------------------------- colours
const std::vector<std::pair<std::string_view, uint32_t>>& colour_names() {
  static const std::vector<std::pair<std::string_view, uint32_t>> names = {
      {"black", 0x000000}, {"white", 0xffffff}, {"red", 0xff3030},   {"green", 0x40ff80},
      {"blue", 0x4080ff},  {"yellow", 0xffe040}, {"amber", 0xffb000}, {"orange", 0xff8020},
      {"cyan", 0x40e0ff},  {"magenta", 0xff40ff}, {"grey", 0x808080}, {"gray", 0x808080},
  };
  return names;
}
uint32_t colour_value(const Expr& x) {
  if (x.kind == ExprKind::Colour) return static_cast<uint32_t>(x.number);
  if (x.kind == ExprKind::Name)
    for (const auto& [n, v] : colour_names())
      if (n == x.text) return v;
  return 0;
}

// ---------------------------------------------------------------- registry
namespace {
struct Registry {
  std::vector<std::unique_ptr<Fragment>> fragments;
  std::map<Kind, std::unique_ptr<Section>> kind_sections;
  std::map<Kind, std::unique_ptr<Section>> file_sections;
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

bool register_fragment(Fragment fragment) {
  registry().fragments.push_back(std::make_unique<Fragment>(std::move(fragment)));
  registry().kind_sections.clear();  // rebuilt on next use
  registry().file_sections.clear();
  return true;
}

std::vector<const Fragment*> fragments(Kind kind) {
  std::vector<const Fragment*> out;
  for (const auto& f : registry().fragments)
    if (f->kind == kind) out.push_back(f.get());
  std::stable_sort(out.begin(), out.end(), [](const Fragment* a, const Fragment* b) { return a->name < b->name; });
  return out;
}

const Section& kind_section(Kind kind) {
  auto& slot = registry().kind_sections[kind];
  if (!slot) {
    slot = std::make_unique<Section>();
    slot->name = kind_name(kind);
    for (const Fragment* f : fragments(kind))
      for (const Key& k : f->keys) slot->keys.push_back(k);
  }
  return *slot;
}

const Section& file_section(Kind kind) {
  auto& slot = registry().file_sections[kind];
  if (!slot) {
    slot = std::make_unique<Section>();
    slot->name = "file";
    // What a kind may import (dsl_session.cpp, may_import): said per kind, so the reference is exact.
    const char* doc = kind == Kind::Scenario ? "imports the scenario's machine, world and HUD (one file of each kind)"
                      : kind == Kind::Hud    ? "imports the machine whose sensors the HUD shows (at most one)"
                                             : "not allowed: this kind imports nothing (E020); a file of it is "
                                               "complete on its own";
    Key imp = entry("import", {label("file", text(), "the imported file, relative to this one")}, doc);
    imp.many();
    slot->keys.push_back(imp);
    Key root = block(kind_name(kind), {label("name", text(), "a title shown to people")}, kind_section(kind),
                     "the one top-level block of the file");
    root.required();
    slot->keys.push_back(root);
  }
  return *slot;
}

std::vector<std::string> schema_problems() {
  std::vector<std::string> problems;
  for (Kind kind : all_kinds()) {
    std::function<void(const Section&, std::string)> walk = [&](const Section& s, std::string where) {
      for (size_t i = 0; i < s.keys.size(); ++i) {
        const Key& k = s.keys[i];
        for (size_t j = 0; j < i; ++j)
          if (s.keys[j].name == k.name) problems.push_back(fmt::format("{}: key '{}' declared twice", where, k.name));
        for (size_t l = 0; l + 1 < k.labels.size(); ++l)
          if (k.labels[l].type.list) problems.push_back(fmt::format("{}.{}: a list label must be last", where, k.name));
        if (!k.default_text.empty() && !k.has_value)
          problems.push_back(fmt::format("{}.{}: a default needs a `= value` key", where, k.name));
        if (k.doc.empty()) problems.push_back(fmt::format("{}.{}: no doc", where, k.name));
        if (k.section && k.section != &s) walk(*k.section, where + "." + std::string(k.name));
      }
    };
    walk(kind_section(kind), kind_name(kind));
    // Defaults must check against their own type.
    std::function<void(const Section&)> defaults = [&](const Section& s) {
      for (const Key& k : s.keys) {
        if (!k.default_text.empty()) {
          Session probe;
          const Expr* x = probe.default_expr(k);
          if (!x || !check_value(probe, *x, k.value, k.name) || probe.diags.has_errors())
            problems.push_back(fmt::format("{}: default '{}' of '{}' does not check", kind_name(kind), k.default_text, k.name));
        }
        if (k.section && k.section != &s) defaults(*k.section);
      }
    };
    defaults(kind_section(kind));
  }
  return problems;
}

// ---------------------------------------------------------------- checking
namespace {

// What a checked value belongs to, as messages name it: a key and, for its labels and its `when`,
// the part ("joint type", "alarm when"). Written out only when a message is: checking the labels
// of a file of 40,000 entries formats no string.
struct Subject {
  std::string_view key;
  std::string_view part;
  bool has_part = false;
};

}  // namespace
}  // namespace hudsim::dsl

template <>
struct fmt::formatter<hudsim::dsl::Subject> : fmt::formatter<std::string_view> {
  template <class Context>
  auto format(const hudsim::dsl::Subject& s, Context& ctx) const {
    auto out = std::copy(s.key.begin(), s.key.end(), ctx.out());
    if (!s.has_part) return out;
    *out++ = ' ';
    return std::copy(s.part.begin(), s.part.end(), out);
  }
};

namespace hudsim::dsl {
namespace {

bool is_condition_kind(ExprKind k) {
  switch (k) {
    case ExprKind::Compare: case ExprKind::In: case ExprKind::Not: case ExprKind::And: case ExprKind::Or:
    case ExprKind::For: case ExprKind::Deadband: case ExprKind::Latch: case ExprKind::Name: case ExprKind::Bool:
    case ExprKind::Inside:
      return true;
    default: return false;
  }
}

std::string got(const Expr& x) {
  switch (x.kind) {
    case ExprKind::Number:
      return x.has_unit ? fmt::format("{} {} ({})", x.written, x.text, x.dim.dimensionless() ? "dimensionless" : x.dim.name())
                        : "a number without unit";
    case ExprKind::Name: return fmt::format("the name '{}'", x.text);
    case ExprKind::Tuple: return fmt::format("a {}-tuple", x.args.size());
    default: return fmt::format("a {}", expr_kind_name(x.kind));
  }
}

bool check_number(Session& s, const Expr& x, const Type& t, const Subject& what) {
  if (x.kind != ExprKind::Number) {
    s.diags.error("E015", x.range, fmt::format("'{}' expects {}, got {}", what, t.describe(), got(x)));
    return false;
  }
  if (!t.any_dim && x.dim != t.dim) {
    if (!x.has_unit) {
      s.diags.error("E011", x.range,
                    fmt::format("dimension mismatch: '{}' expects {}, got a dimensionless number", what, dim_phrase(t.dim)))
          .help(fmt::format("write a unit, e.g. `{} {}`", x.written, t.dim.si_unit()));
    } else {
      s.diags.error("E011", x.range,
                    fmt::format("dimension mismatch: '{}' expects {} ({}), got {} ({})", what,
                                t.dim.dimensionless() ? "a dimensionless number" : t.dim.name(), t.dim.si_unit(),
                                x.dim.dimensionless() ? "a dimensionless number" : x.dim.name(), x.text));
    }
    return false;
  }
  if (x.number < t.min || x.number > t.max) {
    s.diags.error("E025", x.range, fmt::format("'{}' is out of bounds: {} not in {}..{} (SI)", what, x.number, t.min, t.max));
    return false;
  }
  return true;
}

bool check_value_of(Session& s, const Expr& x, const Type& type, const Subject& what) {
  if (type.list) {
    Type element = type;
    element.list = false;
    if (x.kind != ExprKind::List) {
      // A single element stands for a one-element list.
      return check_value_of(s, x, element, what);
    }
    bool ok = true;
    for (const auto& e : x.args) ok = check_value_of(s, e, element, what) && ok;
    return ok;
  }
  auto wrong = [&] {
    s.diags.error("E015", x.range, fmt::format("'{}' expects {}, got {}", what, type.describe(), got(x)));
    return false;
  };
  switch (type.kind) {
    case TypeKind::Number: return check_number(s, x, type, what);
    case TypeKind::Integer:
      if (x.kind != ExprKind::Number || x.has_unit || x.number != std::floor(x.number)) return wrong();
      {
        // Whole numbers are read as 32-bit integers: the key's own bounds within that range.
        double lo = std::max(type.min, kIntegerMin), hi = std::min(type.max, kIntegerMax);
        if (!(x.number >= lo && x.number <= hi)) {
          s.diags.error("E025", x.range, fmt::format("'{}' is out of bounds: {} not in {}..{}", what, x.number, lo, hi));
          return false;
        }
      }
      return true;
    case TypeKind::Bool: return x.kind == ExprKind::Bool ? true : wrong();
    case TypeKind::String: return x.kind == ExprKind::String ? true : wrong();
    case TypeKind::Path: {
      if (x.kind != ExprKind::String) return wrong();
      std::string full = s.resolve(x.range.file, x.text);
      if (const std::string why = s.unreadable(full); !why.empty()) {
        if (why == "not found")
          s.diags.error("E036", x.range, fmt::format("file '{}' not found", x.text)).note(fmt::format("looked for {}", full));
        else
          s.diags.error("E056", x.range, fmt::format("file '{}' {}", x.text, why)).note(fmt::format("resolved to {}", full));
        return false;
      }
      return true;
    }
    case TypeKind::Colour: {
      if (x.kind == ExprKind::Colour) return true;
      if (x.kind != ExprKind::Name) return wrong();
      std::vector<std::string_view> names;
      for (const auto& [n, v] : colour_names()) {
        if (n == x.text) return true;
        names.push_back(n);
      }
      Diagnostic& d = s.diags.error("E016", x.range, fmt::format("unknown colour '{}'", x.text));
      auto near = nearest(x.text, names);
      if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      d.note("colours are #rrggbb or one of: " + join(names, ", "));
      return false;
    }
    case TypeKind::Enum: {
      if (x.kind != ExprKind::Name && x.kind != ExprKind::Bool) return wrong();
      for (auto c : type.choices)
        if (c == x.text) return true;
      Diagnostic& d = s.diags.error("E016", x.range, fmt::format("'{}' is not a valid value for '{}'", x.text, what));
      auto near = nearest(x.text, type.choices);
      if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      d.note("expected one of: " + join(type.choices, ", "));
      return false;
    }
    case TypeKind::Name:
    case TypeKind::Signal: return x.kind == ExprKind::Name ? true : wrong();
    case TypeKind::Vector: {
      if (x.kind != ExprKind::Tuple || static_cast<int>(x.args.size()) != type.size) return wrong();
      bool ok = true;
      Type component = number(type.dim);
      for (const auto& c : x.args) ok = check_number(s, c, component, what) && ok;
      return ok;
    }
    case TypeKind::Range: {
      if (x.kind != ExprKind::Range) return wrong();
      Type end = number(type.dim);
      end.any_dim = type.any_dim;
      bool ok = check_number(s, x.args[0], end, what);
      ok = check_number(s, x.args[1], end, what) && ok;
      if (ok && x.args[0].dim != x.args[1].dim) {
        s.diags.error("E011", x.range, fmt::format("dimension mismatch: the ends of the range are {} and {}",
                                                   x.args[0].dim.name(), x.args[1].dim.name()));
        return false;
      }
      if (ok && x.args[0].number > x.args[1].number) {
        s.diags.error("E035", x.range, fmt::format("inverted range in '{}': {} is above {}", what,
                                                   x.args[0].written, x.args[1].written))
            .help("write the lower end first");
        return false;
      }
      return ok;
    }
    case TypeKind::Condition:
      if (!is_condition_kind(x.kind)) {
        s.diags.error("E031", x.range, fmt::format("'{}' expects a condition, got {}", what, got(x)))
            .help("a condition compares a signal: `engine.speed > 2200 rpm`, `bucket.height in 0.1..0.3 m`");
        return false;
      }
      return true;
  }
  return true;
}

}  // namespace

bool check_value(Session& s, const Expr& x, const Type& type, std::string_view what) {
  return check_value_of(s, x, type, Subject{what, {}, false});
}

void check_entries(Session& s, const std::vector<Entry>& entries, const Section& section, SourceRange owner,
                   std::string_view owner_name) {
  // The first entry of each key that may be given once, by the key's place in the section: a
  // section has a few dozen keys, a block of a file often a few entries (a body's mass and
  // inertia), and the blocks are many.
  constexpr size_t kInline = 64;
  const Entry* inline_seen[kInline] = {};
  std::vector<const Entry*> more_seen(section.keys.size() > kInline ? section.keys.size() : 0, nullptr);
  const Entry** first_seen = section.keys.size() > kInline ? more_seen.data() : inline_seen;
  for (const Entry& e : entries) {
    const Key* key = section.find(e.key);
    if (!key) {
      Diagnostic& d = s.diags.error("E012", e.key_range, fmt::format("unknown key '{}' in '{}'", e.key, owner_name));
      std::vector<std::string_view> names;
      for (const auto& k : section.keys) names.push_back(k.name);
      auto near = nearest(e.key, names);
      if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      std::sort(names.begin(), names.end());
      d.note(names.empty() ? std::string("this block takes no keys") : "expected one of: " + join(names, ", "));
      continue;
    }
    if (e.broken) continue;  // its syntax error was reported; it still counts as present
    if (key->card != Card::Many) {
      const Entry*& first = first_seen[static_cast<size_t>(key - section.keys.data())];
      if (first) {
        s.diags.error("E014", e.key_range, fmt::format("duplicate key '{}' in '{}'", e.key, owner_name))
            .note("first given here", first->key_range);
        continue;
      }
      first = &e;
    }
    // Form: value, labels, when, block.
    if (key->has_value && !e.has_value) {
      s.diags.error("E030", e.key_range, fmt::format("'{}' takes a value", e.key))
          .help(fmt::format("write `{} = <{}>`", e.key, key->value.describe()));
      continue;
    }
    if (!key->has_value && e.has_value) {
      Diagnostic& d = s.diags.error("E030", e.value.range, fmt::format("'{}' does not take '= value'", e.key));
      if (key->section) d.help(fmt::format("'{}' takes a block: `{} ... {{ ... }}`", e.key, e.key));
      else d.help(fmt::format("write the values after the key: `{} <values>`", e.key));
      continue;
    }
    if (key->section && !e.has_block && !key->block_optional) {
      s.diags.error("E030", e.key_range, fmt::format("'{}' takes a block {{ ... }}", e.key))
          .help(fmt::format("write `{} ... {{ }}` with its keys inside", e.key));
      continue;
    }
    if (!key->section && e.has_block) {
      s.diags.error("E030", e.block_range, fmt::format("'{}' does not take a block", e.key));
      continue;
    }
    if (key->when == Key::When::No && e.has_when) {
      s.diags.error("E030", e.when->range, fmt::format("'{}' does not take a 'when' condition", e.key));
      continue;
    }
    if (key->when == Key::When::Required && !e.has_when) {
      s.diags.error("E030", e.key_range, fmt::format("'{}' needs a 'when' condition", e.key))
          .help(fmt::format("write `{} ... when <condition>`", e.key));
      continue;
    }
    // Labels.
    size_t required = 0;
    bool variadic = false;
    for (const auto& l : key->labels) {
      if (!l.optional && !l.type.list) ++required;
      if (l.type.list) variadic = true;
    }
    size_t most = variadic ? SIZE_MAX : key->labels.size();
    if (e.labels.size() < required + (variadic ? 1 : 0) || e.labels.size() > most) {
      std::string form = std::string(e.key);
      for (const auto& l : key->labels)
        form += l.type.list ? fmt::format(" <{}>, ...", l.name) : l.optional ? fmt::format(" [{}]", l.name) : fmt::format(" <{}>", l.name);
      SourceRange where = e.labels.empty() ? e.key_range : e.labels.front().range.to(e.labels.back().range);
      s.diags.error("E021", where, fmt::format("'{}' takes {} positional value{}, got {}", e.key,
                                               variadic ? fmt::format("at least {}", required + 1)
                                               : required == key->labels.size() ? std::to_string(required)
                                                   : fmt::format("{} to {}", required, key->labels.size()),
                                               (required == 1 && !variadic && key->labels.size() == 1) ? "" : "s",
                                               e.labels.size()))
          .help(fmt::format("write `{}`", form));
      continue;
    }
    bool ok = true;
    for (size_t i = 0; i < e.labels.size(); ++i) {
      const Label& l = key->labels[std::min(i, key->labels.size() - 1)];
      // Each label is one element of a list label (a copy of the type only then).
      Type element;
      if (l.type.list) {
        element = l.type;
        element.list = false;
      }
      ok = check_value_of(s, e.labels[i], l.type.list ? element : l.type, Subject{e.key, l.name, true}) && ok;
    }
    if (e.has_value) ok = check_value_of(s, e.value, key->value, Subject{e.key, {}, false}) && ok;
    if (e.has_when) ok = check_value_of(s, *e.when, condition(), Subject{e.key, "when", true}) && ok;
    if (key->section && e.has_block) check_entries(s, e.children, *key->section, e.key_range, e.key);
  }
  for (const Key& k : section.keys) {
    if (k.card != Card::Required) continue;
    bool found = false;
    for (const Entry& e : entries) found = found || e.key == k.name;
    if (!found) {
      Diagnostic& d = s.diags.error("E013", owner, fmt::format("missing required key '{}' in '{}'", k.name, owner_name));
      if (k.has_value) d.help(fmt::format("add `{} = <{}>`", k.name, k.value.describe()));
      else d.help(fmt::format("add `{}`: {}", k.name, k.doc));
    }
  }
}

// ---------------------------------------------------------------- Block
SourceRange Block::range() const { return entry_ ? entry_->range : SourceRange{}; }
SourceRange Block::key_range() const { return entry_ ? entry_->key_range : SourceRange{}; }

const Expr* Block::label(size_t i) const {
  if (!entry_ || i >= entry_->labels.size()) return nullptr;
  entry_->used = true;
  return &entry_->labels[i];
}
std::string Block::label_text(size_t i) const {
  const Expr* x = label(i);
  return x && (x->kind == ExprKind::String || x->kind == ExprKind::Name || x->kind == ExprKind::Bool) ? x->text : std::string();
}
double Block::label_number(size_t i) const {
  const Expr* x = label(i);
  return x && x->kind == ExprKind::Number ? x->number : 0.0;
}
std::vector<std::string> Block::label_names(size_t from) const {
  std::vector<std::string> out;
  for (size_t i = from; i < label_count(); ++i) out.push_back(label_text(i));
  return out;
}

const Key* Block::spec(std::string_view key) const {
  const Key* k = section_ ? section_->find(key) : nullptr;
  if (k && session_) session_->mark_queried(k);
  return k;
}
const Entry* Block::child_entry(std::string_view key) const {
  if (!entry_) return nullptr;
  for (const auto& c : entry_->children)
    if (c.key == key) {
      c.used = true;
      return &c;
    }
  return nullptr;
}
const Entry* Block::find(std::string_view key) const {
  spec(key);
  return child_entry(key);
}
bool Block::has(std::string_view key) const { return find(key) != nullptr; }
SourceRange Block::where(std::string_view key) const {
  const Entry* e = find(key);
  return e ? e->range : range();
}
const Expr* Block::expr(std::string_view key) const {
  const Key* k = spec(key);
  const Entry* e = child_entry(key);
  if (e && e->has_value) return &e->value;
  if (k && !k->default_text.empty() && session_) return session_->default_expr(*k);
  return nullptr;
}
double Block::number(std::string_view key) const {
  const Expr* x = expr(key);
  return x && x->kind == ExprKind::Number ? x->number : 0.0;
}
int Block::integer(std::string_view key) const {
  // Checked against kIntegerMin..kIntegerMax when the file was checked; clamped here as well so that
  // an unchecked value can never make the cast undefined.
  double v = number(key);
  if (!(v >= kIntegerMin)) return v > 0 ? static_cast<int>(kIntegerMax) : static_cast<int>(kIntegerMin);
  if (v > kIntegerMax) return static_cast<int>(kIntegerMax);
  return static_cast<int>(v);
}
bool Block::boolean(std::string_view key) const {
  const Expr* x = expr(key);
  return x && x->kind == ExprKind::Bool && x->number != 0.0;
}
std::string Block::text(std::string_view key) const {
  const Expr* x = expr(key);
  return x && (x->kind == ExprKind::String || x->kind == ExprKind::Name || x->kind == ExprKind::Bool) ? x->text : std::string();
}
std::string Block::path(std::string_view key) const {
  const Expr* x = expr(key);
  if (!x || x->kind != ExprKind::String) return {};
  return resolve(x->text);
}
uint32_t Block::colour(std::string_view key) const {
  const Expr* x = expr(key);
  return x ? colour_value(*x) : 0;
}
Interval Block::range(std::string_view key) const {
  const Expr* x = expr(key);
  if (!x || x->kind != ExprKind::Range) return {};
  return {x->args[0].number, x->args[1].number};
}
std::vector<double> Block::vector(std::string_view key) const {
  const Expr* x = expr(key);
  std::vector<double> out;
  if (x && x->kind == ExprKind::Tuple)
    for (const auto& c : x->args) out.push_back(c.kind == ExprKind::Number ? c.number : 0.0);
  return out;
}
std::vector<std::string> Block::names(std::string_view key) const {
  const Expr* x = expr(key);
  std::vector<std::string> out;
  if (!x) return out;
  if (x->kind == ExprKind::List) {
    for (const auto& c : x->args) out.push_back(c.text);
  } else {
    out.push_back(x->text);
  }
  return out;
}
std::vector<Block> Block::all(std::string_view key) const {
  const Key* k = spec(key);
  std::vector<Block> out;
  if (!entry_) return out;
  for (const auto& c : entry_->children)
    if (c.key == key) {
      c.used = true;
      out.emplace_back(session_, &c, k ? k->section : nullptr, k, file_);
    }
  return out;
}
Block Block::child(std::string_view key) const {
  const Key* k = spec(key);
  const Entry* e = child_entry(key);
  return Block(session_, e, k ? k->section : nullptr, k, file_);
}
std::string Block::resolve(std::string_view relative) const {
  return session_ ? session_->resolve(entry_ ? entry_->key_range.file : -1, relative) : std::string(relative);
}
Diagnostic& Block::error(SourceRange where, std::string message, const char* code) const {
  return session_->diags.error(code, where.valid() ? where : range(), std::move(message));
}

}  // namespace hudsim::dsl
