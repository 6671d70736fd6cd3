#include "tools/lsp/lsp_hover.h"

#include <fmt/format.h>

#include <filesystem>

#include "dsl/dsl.h"
#include "dsl/dsl_editor.h"

namespace hudsim::lsp {

namespace {

// "m (length); also cm, mm, km" for a dimension.
std::string unit_line(const dsl::Dim& dim) {
  if (dim.dimensionless()) return "dimensionless (a plain number; `%` is 0.01)";
  std::string line = fmt::format("{} ({})", dim.si_unit(), dim.name());
  std::string others;
  for (const dsl::UnitEntry* u : dsl::units_of(dim))
    if (u->name != dim.si_unit()) others += fmt::format("{}`{}`", others.empty() ? "" : ", ", u->name);
  if (!others.empty()) line += "; also " + others;
  return line;
}

std::string key_hover(const dsl::Key& k, const std::string& block_path) {
  std::string md = fmt::format("```\n{}\n```\n", dsl::key_form(k));
  if (!block_path.empty()) md += fmt::format("in `{}`\n\n", block_path);
  md += std::string(k.doc) + "\n\n";
  if (k.has_value) md += fmt::format("- value: {}\n", k.value.describe());
  for (const dsl::Label& l : k.labels)
    md += fmt::format("- `{}`{}: {}{}\n", l.name, l.optional ? " (optional)" : "", l.type.describe(),
                      l.doc.empty() ? "" : fmt::format(" ({})", l.doc));
  if (k.when != dsl::Key::When::No)
    md += fmt::format("- `when`: a condition ({})\n", k.when == dsl::Key::When::Required ? "required" : "optional");
  if (k.section) md += fmt::format("- block: {} key{}\n", k.section->keys.size(), k.section->keys.size() == 1 ? "" : "s");
  dsl::Dim dim;
  if (dsl::key_dimension(k, dim)) md += fmt::format("- unit: {}\n", unit_line(dim));
  if (!k.default_text.empty()) md += fmt::format("- default: `{}`\n", k.default_text);
  md += fmt::format("- {}\n", dsl::key_cardinality(k));
  return md;
}

// A value in SI as the sensor displays it.
double display(const dsl::SensorDesc& s, double si) { return (si - s.unit_offset) / (s.unit_factor != 0 ? s.unit_factor : 1.0); }

std::string signal_hover(const dsl::SensorDesc& s) {
  std::string md = fmt::format("**`{}`**: a sensor of the machine", s.name);
  if (!s.file.empty()) md += fmt::format(" ({}:{}:{})", std::filesystem::path(s.file).filename().string(), s.line, s.column);
  md += "\n\n";
  if (!s.doc.empty()) md += s.doc + "\n\n";
  const std::string unit = s.unit.empty() ? std::string("1") : s.unit;
  md += fmt::format("- unit: {} ({})\n", unit, s.dim.dimensionless() ? "dimensionless" : s.dim.name());
  md += fmt::format("- range: {:g}..{:g} {}\n", display(s, s.lo), display(s, s.hi), s.unit);
  if (s.discrete) md += "- discrete: whole values only\n";
  return md;
}

std::string scenario_signal_hover(const dsl::ScenarioSignal& s) {
  return fmt::format("**`{}`**: a signal of the scenario runtime\n\n{}\n\n- unit: {} ({})\n", s.name, s.doc, s.unit,
                     s.dim.dimensionless() ? "dimensionless" : s.dim.name());
}

std::string number_hover(const dsl::Expr& x) {
  std::string md = fmt::format("`{:g} {}` = {:g} {}", x.written, x.text, x.number, x.dim.si_unit());
  if (!x.dim.dimensionless()) md += fmt::format(" ({})", x.dim.name());
  md += "\n";
  for (const dsl::UnitEntry& u : dsl::unit_table())
    if (u.name == x.text) md += fmt::format("\n`{}`: {}\n", u.name, u.doc);
  return md;
}

// A named condition `condition <name> = ...` of the scenario, with its source text.
std::optional<std::string> condition_hover(const LintResult& lint, const dsl::File& ast, const std::string& name) {
  for (const dsl::Entry& top : ast.entries)
    for (const dsl::Entry& e : top.children)
      if (e.key == "condition" && !e.labels.empty() && e.labels[0].text == name && e.has_value && e.value.range.valid()) {
        const dsl::SourceFile& f = lint.session.sources.file(e.value.range.file);
        int line = 0, col = 0;
        f.line_col(e.key_range.begin, line, col);
        return fmt::format("**`{}`**: a named condition (line {})\n\n```\n{}\n```\n", name, line,
                           f.text.substr(e.value.range.begin, e.value.range.end - e.value.range.begin));
      }
  return std::nullopt;
}

}  // namespace

std::optional<HoverText> hover_at(const LintResult& lint, uint32_t offset) {
  if (lint.index < 0) return std::nullopt;
  const dsl::File& ast = lint.session.loaded(lint.index).ast;
  const dsl::EntryPath path = dsl::entry_path_at(ast, offset);
  if (path.entries.empty()) return std::nullopt;
  const dsl::Entry& entry = *path.entries.back();
  const dsl::Key* key = path.keys.back();
  if (path.on_key) {
    if (!key) return std::nullopt;
    return HoverText{key_hover(*key, path.block_path), entry.key_range.begin, entry.key_range.end};
  }
  if (const dsl::Expr* x = dsl::expr_at(entry, offset)) {
    if (x->kind == dsl::ExprKind::Name) {
      if (const dsl::SensorDesc* s = lint.tree.machine.sensors.find(x->text))
        return HoverText{signal_hover(*s), x->range.begin, x->range.end};
      if (ast.kind == "scenario") {
        for (const dsl::ScenarioSignal& s : dsl::scenario_signals())
          if (s.name == x->text) return HoverText{scenario_signal_hover(s), x->range.begin, x->range.end};
        if (auto md = condition_hover(lint, ast, x->text)) return HoverText{*md, x->range.begin, x->range.end};
      }
    }
    if (x->kind == dsl::ExprKind::Number && x->has_unit) return HoverText{number_hover(*x), x->range.begin, x->range.end};
  }
  return std::nullopt;
}

}  // namespace hudsim::lsp
