// Syntax of the content language: tokens, the AST (every node keeps its source range) and the
// hand-written lexer and recursive-descent parser.
//
// Grammar (informal; `NL` is a line break, entries are separated by line breaks or `;`, and an
// entry written `key = value` or ending in a block may share its line with the next entry):
//   file    := 'hudsim' INT KIND NL entry*
//   entry   := (IDENT | 'when') label* ['=' expr] ['when' expr] ['{' entry* '}']
//   label   := range [',']                      positional values: names, strings, numbers, ...
//   expr    := or ['for' range]                 hold time: true after the condition held that long
//   or      := and ('or' and)*
//   and     := not ('and' not)*
//   not     := 'not' not | 'enter' cmp 'leave' cmp | cmp
//   cmp     := range [(< <= > >= == !=) range | 'in' range] ['deadband' range]
//   range   := unary ['..' unary]               a..b; a unit written after b applies to both ends
//   unary   := '-' unary | primary
//   primary := NUMBER [unit] | STRING | COLOUR | 'true' | 'false' | 'on' | 'off'
//            | IDENT ['(' expr (',' expr)* ')'] | '(' expr (',' expr)* ')' | '[' [expr (',' expr)*] ']'
//   unit    := UNITNAME ['^' INT] ((['*'] | '/') UNITNAME ['^' INT])*     e.g. km/h, N m, L/min, m^3
// Comments run from `//` to the end of the line. Names may contain dots (`engine.speed`).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_diag.h"
#include "dsl/dsl_units.h"

namespace hudsim::dsl {

enum class ExprKind {
  Number,    // number (SI), dim, has_unit, unit (as written)
  String,    // text
  Colour,    // number = 0xRRGGBB
  Bool,      // number = 0 or 1
  Name,      // text: a reference by name (signal, gauge, enum value, named condition, ...)
  Call,      // text(args...): abs(x)
  Tuple,     // (a, b, ...)
  List,      // [a, b, ...]
  Range,     // args = {lo, hi}
  Neg,       // args = {x} (only for non-literal operands)
  Compare,   // op, args = {lhs, rhs}
  In,        // args = {x, range}
  Not,       // args = {a}
  And,       // args = {a, b}
  Or,        // args = {a, b}
  For,       // args = {condition, duration}
  Deadband,  // args = {comparison or in, width}
  Latch,     // args = {enter, leave}
  Inside,    // `in zone dump`: text = the place kind written (zone, pile, place), args = {name}
  Distance,  // `distance to pile`: args = {name}; a length (m)
};
const char* expr_kind_name(ExprKind k);

enum class CmpOp : uint8_t { Lt, Le, Gt, Ge, Eq, Ne };  // one byte: it shares a word of Expr with dim
const char* cmp_op_text(CmpOp op);

struct Expr {
  ExprKind kind = ExprKind::Number;
  SourceRange range;
  double number = 0.0;   // SI value for numbers
  double written = 0.0;  // numbers: the value as written (before the unit's factor)
  double offset = 0.0;   // numbers in degC: the unit's offset inside `number` (a difference is number - offset)
  Dim dim;
  bool has_unit = false;
  CmpOp op = CmpOp::Lt;  // (placed before text, it fills the padding after dim and has_unit)
  std::string text;  // name, string content, function name, or a number's unit as written
  std::vector<Expr> args;
};

// The flags come together after the ranges, where they fill what would be padding (a large file
// has hundreds of thousands of entries).
struct Entry {
  std::string key;
  SourceRange key_range;
  SourceRange range;  // the whole entry
  bool has_value = false;
  bool has_when = false;
  bool has_block = false;
  bool broken = false;        // a syntax error cut the entry short (it counts as present, unchecked)
  mutable bool used = false;  // set when a loader reads the entry (unread entries are errors)
  std::vector<Expr> labels;
  Expr value;
  std::unique_ptr<Expr> when;  // set with has_when (out of line: few entries have one)
  SourceRange block_range;
  std::vector<Entry> children;
};

struct File {
  int source = -1;  // index in the SourceManager
  std::string kind;
  int version = 0;
  SourceRange header_range;
  bool header_ok = false;
  bool aborted = false;  // parsing stopped early (too many errors, too deep): no schema check
  std::vector<Entry> entries;
};

// The content kinds and the language version this build reads.
inline constexpr int kLanguageVersion = 1;

// Limits of the parser (documented in the reference; exceeding one is error E026 at its location).
inline constexpr size_t kMaxFileSize = 64u << 20;  // bytes of one source file
inline constexpr int kMaxNesting = 64;             // blocks in blocks; parentheses, lists, `not`, `-` in an expression
inline constexpr int kMaxTerms = 10000;            // operands of `and`/`or` in one expression (all levels together)
inline constexpr int kMaxErrorsPerFile = 50;       // syntax errors (lexer and parser together) before reading stops
const std::vector<std::string_view>& content_kinds();  // machine, world, hud, scenario, batch, controls

// Parses one source file. Errors go to `diags`; the result holds whatever could be parsed.
File parse_file(const SourceManager& sources, int source, Diagnostics& diags);
// Parses a lone expression (used for schema defaults and tests). `source` holds just the text.
bool parse_expr(const SourceManager& sources, int source, Diagnostics& diags, Expr& out);

}  // namespace hudsim::dsl
