// Value paths and overrides: a batch's sweep (or `hudsim run --set PATH=VALUE`) changes one number
// of the content before it is checked, as if the file said so.
//
// A value path names one numeric property, from the content kind down the schema's sections; a
// block that takes a name is entered by its name:
//   scenario.fuel.start                   scenario "..." { fuel.start = 25 % }
//   machine.vehicle.fuel.tank             machine "..." { vehicle { fuel { tank = 180 L } } }
//   machine.mechanism.body.cabin.mass     machine "..." { mechanism { body cabin { mass = 600 kg } } }
//   world.sand.density                    world "..." { sand { density = 1600 kg/m^3 } }
// resolve_value_path() checks a path against the schema tables (unknown keys with "did you mean",
// a key that is not a number) and returns the key, whose type checks the value (dimension, bounds).
// Session::overrides are applied to a file of their kind when it is parsed: the entry's value is
// replaced (or the entry added when the file leaves the key at its default), with the override's
// own source range, so every later diagnostic about the value points at the batch file or --set.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_diag.h"
#include "dsl/dsl_schema.h"
#include "dsl/dsl_syntax.h"

namespace hudsim::dsl {

class Session;

struct PathStep {
  std::string key;    // a key of the section (may contain dots: fuel.start)
  std::string label;  // the name of a named block (body cabin); empty for other keys
};

struct ValueOverride {
  std::string path;  // as written
  Kind kind = Kind::Machine;
  std::vector<PathStep> steps;  // the last one is the number's key
  const Key* key = nullptr;     // the schema's key of the number
  Expr value;                   // checked against key->value
  SourceRange where;            // the path as written (the batch's sweep, the --set option)
};

// Resolves `path` (written at `where`; segment errors point into it) against the schema; fills
// out.kind, out.steps and out.key. Reports E037 and returns false when it names no number.
bool resolve_value_path(Session& session, std::string_view path, SourceRange where, ValueOverride& out);

// `PATH=VALUE` (the --set option's text): resolves the path, parses and checks the value. The
// text becomes a source of the session named `--set`, so diagnostics point into it.
bool parse_override(Session& session, std::string_view text, ValueOverride& out);

// Applies the session's overrides of this file's kind to its entries (Session::load calls it).
// An override whose named block is not in the file is an error E037 at the override.
void apply_overrides(Session& session, File& file);

// A number as language text ("25 %", "180 L", "4000"), for passing a swept value to a run.
std::string value_text(const Expr& x);

}  // namespace hudsim::dsl
