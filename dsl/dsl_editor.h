// Editor support: what the AST and the schema tables say about one byte offset of a parsed file,
// for the language server (tools/lsp/). Plain functions over a parsed File and the schema; nothing
// here reads files or reports diagnostics.
//
//   EntryPath p = entry_path_at(session.loaded(index).ast, offset);
//   if (!p.keys.empty() && p.keys.back()) ...      // the schema key of the entry under the cursor
//   for (const Key& k : p.section->keys) ...       // the keys that may be written at the cursor
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsl/dsl_schema.h"
#include "dsl/dsl_session.h"
#include "dsl/dsl_syntax.h"

namespace hudsim::dsl {

// Where an offset lies in a file's entry tree, resolved against the schema of the file's kind.
struct EntryPath {
  // The entries whose range holds the offset, outermost first, and the schema key of each (null
  // when the schema does not know the entry, or does not know its enclosing block).
  std::vector<const Entry*> entries;
  std::vector<const Key*> keys;
  // The innermost block whose braces enclose the offset: its section (the keys that may be written
  // there; the file section at the top level; null when unknown), the entries written in it, and
  // its path of keys ("scenario.task"; empty at the top level).
  const Section* section = nullptr;
  const std::vector<Entry>* siblings = nullptr;
  std::string block_path;
  // True when the offset lies on the key word of the innermost entry.
  bool on_key = false;
};
// Offsets at an entry's end count as inside it (the cursor just after a word is on that word).
EntryPath entry_path_at(const File& file, uint32_t offset);

// The innermost expression of an entry's labels, value or `when` whose range holds `offset`
// (null when none does).
const Expr* expr_at(const Entry& entry, uint32_t offset);

// How a key is written: "gauge <name> <kind> { ... }", "size = <value>", "mark <value> [text]".
std::string key_form(const Key& key);
// "required", "optional" or "any number".
std::string key_cardinality(const Key& key);
// The dimension a key's value (or its first dimensioned label) carries; false when it has none (a
// name, a string, a number of any unit).
bool key_dimension(const Key& key, Dim& out);
// The units of the unit table whose dimension is `dim`, in table order.
std::vector<const UnitEntry*> units_of(const Dim& dim);

// Loads and lints one file as hudlint does for each file it is given: load_any, then, when the
// file's tree loaded without errors, every registered lint; then applies `hudlint: allow` comments.
// Returns the Session::loaded index of the file, or -1 when it could not be read (E001 reported).
int lint_one_file(Session& session, const std::string& path, ContentTree& tree);

}  // namespace hudsim::dsl
