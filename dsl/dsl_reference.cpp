#include "dsl/dsl_reference.h"

#include <fmt/format.h>

#include <set>

#include "dsl/dsl.h"

namespace hudsim::dsl {

namespace {

std::string form_of(const Key& k) {
  std::string f = std::string(k.name);
  for (const auto& l : k.labels)
    f += l.type.list ? fmt::format(" <{}>, ...", l.name) : l.optional ? fmt::format(" [{}]", l.name) : fmt::format(" <{}>", l.name);
  if (k.has_value) f += " = <value>";
  if (k.when == Key::When::Required) f += " when <condition>";
  if (k.when == Key::When::Optional) f += " [when <condition>]";
  if (k.section) f += k.block_optional ? " [{ ... }]" : " { ... }";
  return f;
}

std::string card_of(const Key& k) {
  switch (k.card) {
    case Card::Required: return "required";
    case Card::Many: return "any number";
    default: return "optional";
  }
}

std::string escape(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// Blocks of the file level are named by their key alone ("scenario"), others by their path.
std::string child_title(const std::string& title, const Key& k) {
  bool file_level = title.size() > 5 && title.compare(title.size() - 5, 5, " file") == 0;
  return file_level ? std::string(k.name) : title + "." + std::string(k.name);
}

void section(std::string& out, const Section& s, const std::string& title, std::set<const Section*>& done) {
  out += fmt::format("\n### `{}`\n\n", title);
  if (!s.doc.empty()) out += std::string(s.doc) + "\n\n";
  if (s.keys.empty()) {
    out += "(no keys)\n";
    return;
  }
  out += "| entry | type | cardinality | default | description |\n| --- | --- | --- | --- | --- |\n";
  for (const Key& k : s.keys) {
    std::string type;
    if (k.has_value) type = k.value.describe();
    for (const auto& l : k.labels)
      type += fmt::format("{}`{}`: {}", type.empty() ? "" : "; ", l.name, l.type.describe());
    if (k.section) type += fmt::format("{}block `{}`", type.empty() ? "" : "; ", child_title(title, k));
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", escape(form_of(k)), escape(type), card_of(k),
                       k.default_text.empty() ? "" : "`" + escape(std::string(k.default_text)) + "`", escape(std::string(k.doc)));
  }
  for (const Key& k : s.keys)
    if (k.section && !done.count(k.section)) {
      done.insert(k.section);
      section(out, *k.section, child_title(title, k), done);
    }
}

}  // namespace

std::string generate_reference() {
  std::string out =
      "# hudsim content language reference\n\n"
      "Generated from the schema tables (dsl/schema_*.cpp), the unit table and the diagnostic codes by\n"
      "`cmake --build build --target dsl_reference`. Do not edit by hand.\n\n"
      "Every file starts with `hudsim 1 <kind>`; entries are `key = value`, `key <values> { ... }` or\n"
      "`when <condition> { ... }`, separated by line breaks or `;`. Comments run from `//` to the end of\n"
      "the line. Values: numbers with units (`2.5 m`, `0..2500 rpm`), strings, colours (`#40ff80`, `green`),\n"
      "tuples `(x, y)` (a unit after the tuple applies to each component), lists `[a, b]`, ranges `a..b`,\n"
      "booleans (`on`, `off`, `true`, `false`), names (`engine.speed`) and conditions.\n\n"
      "## Conditions\n\n"
      "| form | meaning |\n| --- | --- |\n"
      "| `x < a`, `<=`, `>`, `>=`, `==`, `!=` | comparison (both sides of one dimension) |\n"
      "| `x in a..b` | range test, ends included |\n"
      "| `abs(x)` | absolute value |\n"
      "| `a and b`, `a or b`, `not a` | logic |\n"
      "| `c for 1 s` | true once `c` has held for the time |\n"
      "| `x > a deadband d` | hysteresis: turns true above a, false again at or below a - d (`<`: a + d; `in`: the range widened by d) |\n"
      "| `enter c1 leave c2` | hysteresis with explicit bounds: true from `c1` until `c2` |\n"
      "| `name` | a named condition (`condition name = ...`) |\n\n";
  for (Kind kind : {Kind::Machine, Kind::World, Kind::Hud, Kind::Scenario}) {
    out += fmt::format("## `hudsim 1 {}`\n", kind_name(kind));
    std::set<const Section*> done;
    const Section& file = file_section(kind);
    // Leave out test-only fragments (their names start with "test_").
    Section visible = kind_section(kind);
    std::vector<Key> keys;
    std::set<std::string_view> hidden;
    for (const Fragment* f : fragments(kind))
      if (f->name.rfind("test_", 0) == 0)
        for (const Key& k : f->keys) hidden.insert(k.name);
    for (const Key& k : visible.keys)
      if (!hidden.count(k.name)) keys.push_back(k);
    visible.keys = keys;
    visible.doc = "The top-level block.";
    Section top = file;
    top.doc = "The file: imports and the one top-level block.";
    for (Key& k : top.keys)
      if (k.section) k.section = &visible;
    done.insert(&visible);
    section(out, top, std::string(kind_name(kind)) + " file", done);
    section(out, visible, kind_name(kind), done);
    out += "\n";
  }
  out += "## Units\n\nValues are converted to SI when loaded. Units combine: `km/h`, `N m`, `L/min`, `m^3`, `kg/m^3`.\n\n";
  out += "| unit | SI value of 1 unit | dimension | name |\n| --- | --- | --- | --- |\n";
  for (const auto& u : unit_table())
    out += fmt::format("| `{}` | {:.10g} {} | {} | {} |\n", u.name, u.factor, u.dim.si_unit(), u.dim.name(), u.doc);
  out += "\n## Diagnostics\n\n| code | meaning |\n| --- | --- |\n";
  for (const auto& c : diagnostic_codes()) out += fmt::format("| {} | {} |\n", c.code, escape(c.title));
  return out;
}

}  // namespace hudsim::dsl
