#include "dsl/dsl_editor.h"

#include <fmt/format.h>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {

namespace {
bool holds(const SourceRange& r, uint32_t offset) { return r.valid() && r.begin <= offset && offset <= r.end; }
// Strictly between the braces of a block range `{ ... }`.
bool inside_braces(const SourceRange& r, uint32_t offset) { return r.valid() && r.begin < offset && offset < r.end; }

bool kind_of(std::string_view name, Kind& out) {
  for (Kind k : all_kinds())
    if (name == kind_name(k)) {
      out = k;
      return true;
    }
  return false;
}
}  // namespace

EntryPath entry_path_at(const File& file, uint32_t offset) {
  EntryPath path;
  Kind kind;
  path.section = file.header_ok && kind_of(file.kind, kind) ? &file_section(kind) : nullptr;
  path.siblings = &file.entries;
  const std::vector<Entry>* entries = &file.entries;
  const Section* section = path.section;
  bool known = path.section != nullptr;
  while (entries) {
    const Entry* hit = nullptr;
    for (const Entry& e : *entries)
      if (holds(e.range, offset) || holds(e.key_range, offset)) hit = &e;  // the last one: entries may touch
    if (!hit) break;
    const Key* key = known && section ? section->find(hit->key) : nullptr;
    path.entries.push_back(hit);
    path.keys.push_back(key);
    entries = nullptr;
    if (hit->has_block && inside_braces(hit->block_range, offset)) {
      section = key ? key->section : nullptr;
      known = section != nullptr;
      path.section = section;
      path.siblings = &hit->children;
      // The file's top-level block is named by its key alone, nested ones by their path.
      path.block_path = path.block_path.empty() ? hit->key : path.block_path + "." + hit->key;
      entries = &hit->children;
    } else {
      path.on_key = holds(hit->key_range, offset);
    }
  }
  return path;
}

namespace {
const Expr* innermost(const Expr& x, uint32_t offset) {
  if (!holds(x.range, offset)) return nullptr;
  for (const Expr& a : x.args)
    if (const Expr* inner = innermost(a, offset)) return inner;
  return &x;
}
}  // namespace

const Expr* expr_at(const Entry& entry, uint32_t offset) {
  for (const Expr& l : entry.labels)
    if (const Expr* x = innermost(l, offset)) return x;
  if (entry.has_value)
    if (const Expr* x = innermost(entry.value, offset)) return x;
  if (entry.has_when)
    if (const Expr* x = innermost(*entry.when, offset)) return x;
  return nullptr;
}

std::string key_form(const Key& k) {
  std::string f = std::string(k.name);
  for (const auto& l : k.labels)
    f += l.type.list ? fmt::format(" <{}>, ...", l.name) : l.optional ? fmt::format(" [{}]", l.name) : fmt::format(" <{}>", l.name);
  if (k.has_value) f += " = <value>";
  if (k.when == Key::When::Required) f += " when <condition>";
  if (k.when == Key::When::Optional) f += " [when <condition>]";
  if (k.section) f += k.block_optional ? " [{ ... }]" : " { ... }";
  return f;
}

std::string key_cardinality(const Key& k) {
  switch (k.card) {
    case Card::Required: return "required";
    case Card::Many: return "any number";
    default: return "optional";
  }
}

bool key_dimension(const Key& key, Dim& out) {
  auto dimensioned = [](const Type& t) {
    return !t.any_dim && (t.kind == TypeKind::Number || t.kind == TypeKind::Vector || t.kind == TypeKind::Range);
  };
  if (key.has_value && dimensioned(key.value)) {
    out = key.value.dim;
    return true;
  }
  for (const Label& l : key.labels)
    if (dimensioned(l.type)) {
      out = l.type.dim;
      return true;
    }
  return false;
}

std::vector<const UnitEntry*> units_of(const Dim& dim) {
  std::vector<const UnitEntry*> out;
  for (const UnitEntry& u : unit_table())
    if (u.dim == dim) out.push_back(&u);
  return out;
}

int lint_one_file(Session& session, const std::string& path, ContentTree& tree) {
  const int before = session.diags.error_count();
  const int index = load_any(session, path, tree);
  if (index >= 0 && session.diags.error_count() == before) {
    LintContext context{session, tree, index};
    run_lints(context);
  }
  session.diags.apply_suppressions();
  return index;
}

}  // namespace hudsim::dsl
