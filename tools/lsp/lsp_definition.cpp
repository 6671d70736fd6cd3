#include "tools/lsp/lsp_definition.h"

#include "dsl/dsl.h"
#include "dsl/dsl_editor.h"

namespace hudsim::lsp {

std::optional<dsl::SourceRange> definition_at(const LintResult& lint, uint32_t offset) {
  if (lint.index < 0) return std::nullopt;
  const dsl::File& ast = lint.session.loaded(lint.index).ast;
  const dsl::EntryPath path = dsl::entry_path_at(ast, offset);
  if (path.entries.empty() || path.on_key) return std::nullopt;
  const dsl::Expr* x = dsl::expr_at(*path.entries.back(), offset);
  if (!x || x->kind != dsl::ExprKind::Name) return std::nullopt;
  auto located = [](const dsl::SourceRange& r) -> std::optional<dsl::SourceRange> {
    if (r.valid()) return r;
    return std::nullopt;
  };
  if (const dsl::SensorDesc* s = lint.tree.machine.sensors.find(x->text))
    return located(lint.session.range_at(s->file, s->line, s->column));
  if (const dsl::GaugeDesc* g = lint.tree.hud.find(x->text))
    return located(lint.session.range_at(g->file, g->line, g->column));
  for (const dsl::Entry& top : ast.entries)
    for (const dsl::Entry& e : top.children)
      if (e.key == "condition" && !e.labels.empty() && e.labels[0].text == x->text && &e.labels[0] != x)
        return located(e.labels[0].range);
  return std::nullopt;
}

}  // namespace hudsim::lsp
