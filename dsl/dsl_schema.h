// The schema framework: every content kind and section is declared ONCE as a data table of keys
// (type, dimension, cardinality, default, allowed values, one-line doc). The checker, hudlint and
// the generated language reference (dsl/REFERENCE.md) all derive from these tables, and a small
// lowering function turns a checked block into a typed description (dsl/desc_*.h).
// See dsl/dsl.h for a worked example.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_diag.h"
#include "dsl/dsl_syntax.h"
#include "dsl/dsl_units.h"

namespace hudsim::dsl {

enum class Kind { Machine, World, Hud, Scenario, Batch, Controls };
const char* kind_name(Kind k);
// Every kind, in the order of the reference.
const std::vector<Kind>& all_kinds();

// ---------------------------------------------------------------- types of values
enum class TypeKind {
  Number,     // a quantity of one dimension (a bare number is dimensionless)
  Integer,    // a whole number without unit
  Bool,       // true/false/on/off
  String,     // "text"
  Path,       // "relative/path" resolved against the file's folder; must exist
  Colour,     // #rrggbb or a colour name (red, green, amber, ...)
  Enum,       // one of a fixed set of names
  Name,       // a reference by name (a gauge, a body, a named condition, ...)
  Signal,     // a signal of the machine's sensor catalogue (engine.speed)
  Vector,     // (x, y[, z]) of one dimension
  Range,      // a..b of one dimension
  Condition,  // a condition (see dsl_condition.h)
};

struct Type {
  TypeKind kind = TypeKind::Number;
  Dim dim;               // Number, Vector, Range
  bool any_dim = false;  // accept any dimension (e.g. a gauge range, checked against its signal later)
  int size = 0;          // Vector: number of components
  bool list = false;     // a list [a, b, ...] (as a value) or the remaining positional values (as a label)
  std::vector<std::string_view> choices;  // Enum
  double min = -std::numeric_limits<double>::infinity();  // Number/Integer bounds, SI
  double max = std::numeric_limits<double>::infinity();

  Type between(double lo, double hi) const { Type t = *this; t.min = lo; t.max = hi; return t; }
  Type at_least(double lo) const { Type t = *this; t.min = lo; return t; }
  // "a length (m)", "one of analog, digital, bar", "a list of names", ...
  std::string describe() const;
};

Type number(Dim d = dims::none);  // a quantity of dimension d
Type any_quantity();              // a number of any dimension
Type integer();
// The range of every whole-number setting (a 32-bit integer); a key may narrow it.
inline constexpr double kIntegerMin = -2147483648.0;
inline constexpr double kIntegerMax = 2147483647.0;
Type boolean();
Type text();
Type path();
Type colour();
Type one_of(std::vector<std::string_view> choices);
Type name();
Type signal();
Type vec(int size, Dim d = dims::none);
Type range(Dim d = dims::none);
Type any_range();
Type condition();
Type list_of(Type element);

// ---------------------------------------------------------------- keys and sections
enum class Card { Optional, Required, Many };

struct Section;

// A positional value written after a key: `gauge tach analog { ... }` has labels `tach`, `analog`.
struct Label {
  std::string_view name;
  Type type;
  bool optional = false;
  std::string_view doc;
};
Label label(std::string_view name, Type type, std::string_view doc = {});
Label optional_label(std::string_view name, Type type, std::string_view doc = {});

// One key of a section. The forms an entry may take follow from what the key declares:
//   prop("size", number())             size = 0.1
//   entry("mark", {labels...})         mark 0.2 m "dig here"
//   block("gauge", {labels...}, sec)   gauge tach analog { ... }
//   .when(...)                         breakdown rollover when abs(cabin.roll) >= 20 deg { ... }
struct Key {
  std::string_view name;
  std::string_view doc;
  Card card = Card::Optional;
  bool has_value = false;
  Type value;
  std::vector<Label> labels;
  const Section* section = nullptr;  // the key takes a block { ... } checked against this section
  bool block_optional = false;       // the block may be left out
  enum class When { No, Optional, Required } when = When::No;
  std::string_view default_text;     // default value as language text ("0.1", "#ffffff", "on")

  Key& required() { card = Card::Required; return *this; }
  Key& many() { card = Card::Many; return *this; }
  Key& defaults(std::string_view text_) { default_text = text_; return *this; }
  Key& with_when(bool required_ = true) { when = required_ ? When::Required : When::Optional; return *this; }
  Key& optional_block() { block_optional = true; return *this; }
};
Key prop(std::string_view name, Type type, std::string_view doc);
Key entry(std::string_view name, std::vector<Label> labels, std::string_view doc);
Key block(std::string_view name, std::vector<Label> labels, const Section& section, std::string_view doc);

struct Section {
  std::string_view name;
  std::string_view doc;
  std::vector<Key> keys;
  const Key* find(std::string_view key) const;
};

// ---------------------------------------------------------------- reading a checked block
class Session;
struct Interval {
  double lo = 0.0, hi = 0.0;  // SI
};

// A view of one checked entry (and its block) for a lowering function. Every getter marks the
// entry it reads as used; after lowering, entries nobody read are reported (E017). Getters of
// an absent key return the key's default (or a zero value when it has none; test has()).
class Block {
 public:
  Block() = default;
  Block(Session* session, const Entry* entry, const Section* section, const Key* key, int file)
      : session_(session), entry_(entry), section_(section), key_(key), file_(file) {}

  bool present() const { return entry_ != nullptr; }
  const Entry* entry() const { return entry_; }
  const Section* section() const { return section_; }
  SourceRange range() const;       // the whole entry
  SourceRange key_range() const;   // the key word of the entry
  int file() const { return file_; }

  // Positional values of this entry.
  size_t label_count() const { return entry_ ? entry_->labels.size() : 0; }
  const Expr* label(size_t i) const;
  std::string label_text(size_t i) const;   // a string or a name
  double label_number(size_t i) const;      // SI
  std::vector<std::string> label_names(size_t from) const;  // names/strings from label `from` on
  // The `when` condition of this entry (null when absent).
  const Expr* when() const { return entry_ && entry_->has_when ? entry_->when.get() : nullptr; }
  // The `= value` of this entry itself (for keys read through all()).
  const Expr* value() const { return entry_ && entry_->has_value ? &entry_->value : nullptr; }

  // Properties of the block (`key = value`).
  bool has(std::string_view key) const;
  SourceRange where(std::string_view key) const;  // the entry's range, or this block's when absent
  const Expr* expr(std::string_view key) const;   // the value or its default; null when neither
  double number(std::string_view key) const;      // SI
  int integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::string text(std::string_view key) const;  // strings, names, enum values
  std::string path(std::string_view key) const;  // resolved against this file's folder
  uint32_t colour(std::string_view key) const;   // 0xRRGGBB
  Interval range(std::string_view key) const;
  std::vector<double> vector(std::string_view key) const;
  std::vector<std::string> names(std::string_view key) const;  // a list value of names

  // Child entries: all entries of a key (cardinality many), or the single one (maybe absent).
  std::vector<Block> all(std::string_view key) const;
  Block child(std::string_view key) const;

  // A file path relative to this block's file, resolved.
  std::string resolve(std::string_view relative) const;
  // Reports an error in a lowering (E029 unless a code is given).
  Diagnostic& error(SourceRange where, std::string message, const char* code = "E029") const;
  Session& session() const { return *session_; }

 private:
  const Entry* find(std::string_view key) const;   // spec() and child_entry()
  const Key* spec(std::string_view key) const;      // the key's schema (marked as queried)
  const Entry* child_entry(std::string_view key) const;  // the first child entry of the key (marked as used)
  Session* session_ = nullptr;
  const Entry* entry_ = nullptr;
  const Section* section_ = nullptr;
  const Key* key_ = nullptr;
  int file_ = -1;
};

// The file, line and column of a block's entry, for descriptions that keep their source (physics
// messages name it). Defined in schema_mechanism.cpp.
struct SourceRef;
SourceRef source_ref(const Block& b);

// Value helpers for expressions already checked against a Type.
uint32_t colour_value(const Expr& x);  // 0xRRGGBB for #rrggbb or a colour name
const std::vector<std::pair<std::string_view, uint32_t>>& colour_names();

// ---------------------------------------------------------------- registering schema fragments
// A fragment is a set of keys added to a kind's top-level block plus the function that lowers
// them into the kind's description. Register one from its own file dsl/schema_<section>.cpp:
//   static const bool registered = register_schema<MachineDesc>("sensors", {...keys...}, &lower_sensors);
// The lowering receives the kind's top-level block and reads its own keys from it.
struct MachineDesc;
struct WorldDesc;
struct HudLayout;
struct ScenarioDesc;
struct BatchDesc;
struct InputMapDesc;
template <class Desc> struct KindOf;
template <> struct KindOf<MachineDesc> { static constexpr Kind kind = Kind::Machine; };
template <> struct KindOf<WorldDesc> { static constexpr Kind kind = Kind::World; };
template <> struct KindOf<HudLayout> { static constexpr Kind kind = Kind::Hud; };
template <> struct KindOf<ScenarioDesc> { static constexpr Kind kind = Kind::Scenario; };
template <> struct KindOf<BatchDesc> { static constexpr Kind kind = Kind::Batch; };
template <> struct KindOf<InputMapDesc> { static constexpr Kind kind = Kind::Controls; };

struct Fragment {
  Kind kind;
  std::string_view name;
  std::string_view doc;
  std::vector<Key> keys;
  std::function<void(Block&, void*)> lower;
};
bool register_fragment(Fragment fragment);
template <class Desc>
bool register_schema(std::string_view name, std::string_view doc, std::vector<Key> keys,
                     void (*lower)(Block&, Desc&)) {
  return register_fragment(Fragment{KindOf<Desc>::kind, name, doc, std::move(keys),
                                    [lower](Block& b, void* d) { lower(b, *static_cast<Desc*>(d)); }});
}
// The fragments of a kind, ordered by name.
std::vector<const Fragment*> fragments(Kind kind);
// The section a kind's top-level block is checked against (all fragments' keys).
const Section& kind_section(Kind kind);
// The file-level section of a kind: `import` entries and the one top-level block.
const Section& file_section(Kind kind);
// Schema self-checks for tests: duplicate keys, defaults that do not check, labels after a list label.
std::vector<std::string> schema_problems();

// Checks a list of entries against a section (recursively); reports E012-E016, E021, E025, E030, E035.
void check_entries(Session& session, const std::vector<Entry>& entries, const Section& section, SourceRange owner,
                   std::string_view owner_name);
// Checks one value against a type; returns false after reporting.
bool check_value(Session& session, const Expr& x, const Type& type, std::string_view what);

}  // namespace hudsim::dsl
