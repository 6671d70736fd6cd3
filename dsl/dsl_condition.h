// Conditions: value boundaries over signals, for the HUD and the scenario.
//   bucket.height in 0.1..0.3 m                      range test
//   engine.speed >= 2200 rpm                         comparisons < <= > >= == !=
//   abs(cabin.roll) >= 20 deg                        abs()
//   a and b, a or b, not a                           logic
//   bucket_at_marks for 1 s                          hold time: true once the operand held 1 s
//   engine.speed > 2200 rpm deadband 100 rpm         hysteresis: leaves below 2100 rpm
//   enter x >= 2200 rpm leave x <= 2000 rpm          hysteresis with explicit bounds
//   bucket_at_marks                                  a named condition, by reference
// A condition is compiled ONCE into a ConditionProgram (plain data, part of the typed
// descriptions); a ConditionEvaluator binds its signals to slots once and then evaluates
// without allocating, reporting its truth and since when it has held.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dsl/dsl_units.h"

namespace hudsim::dsl {

struct Expr;
class Diagnostics;
struct SourceRange;

enum class CondOp : uint8_t {
  Signal,    // value of signal `slot`
  Const,     // k
  Abs,       // |a|
  Neg,       // -a
  Lt, Le, Gt, Ge, Eq, Ne,  // a op b
  In,        // a in [k, k2]
  Band,      // hysteresis of a comparison/range test `a` with deadband k (see compile)
  Latch,     // enter a, leave b
  Not, And, Or,
  Hold,      // a held for k seconds
};

struct CondNode {
  CondOp op = CondOp::Const;
  int32_t a = -1, b = -1;  // operand node indices (always smaller than this node's index)
  int32_t slot = -1;       // Signal: index into ConditionProgram::signals (after bind: the bus slot)
  double k = 0.0, k2 = 0.0;
  // Band: the comparison it wraps is node `a`; `cmp` and the thresholds describe how it leaves.
  CondOp cmp = CondOp::Const;
};

// A compiled condition. Nodes are in evaluation order; the last node is the result.
struct ConditionProgram {
  std::vector<CondNode> nodes;
  std::vector<std::string> signals;  // names used, in order of first use (slot = index)
  std::string text;                  // the condition as written (for messages and reports)
  int32_t source = -1;               // where it was written: source file index and byte range
  uint32_t begin = 0, end = 0;       //   (Session::sources), for hudlint
  bool empty() const { return nodes.empty(); }
};

// What the compiler needs to know about a signal: its dimension and declared range (SI).
struct SignalInfo {
  bool known = false;
  Dim dim;
  double lo = 0.0, hi = 0.0;
  std::string unit;  // display unit, for messages
};

// A place of the world a condition can name: `in zone dump`, `distance to pile`. The scenario
// runtime publishes, from the vehicle's position sensor (vehicle.x, vehicle.y), the signals
// place.<name>.inside (1 inside the place's rectangle, else 0) and place.<name>.distance (m, from
// the vehicle to the nearest point of the rectangle; 0 inside).
struct PlaceInfo {
  std::string name;
  std::string kind;  // "zone" or "pile"
};
std::string place_inside_signal(std::string_view place);
std::string place_distance_signal(std::string_view place);

struct ConditionScope {
  // Looks a signal up (nullptr: no catalogue; every name is accepted as a signal of unknown range).
  std::function<SignalInfo(std::string_view)> signal;
  std::vector<std::string_view> signal_names;  // for "did you mean"
  // Named conditions visible here (name -> expression), in order; add_named() also indexes them
  // (a scenario of thousands of named conditions compiles in linear time). Entries pushed onto
  // `named` directly are found by a linear search.
  std::vector<std::pair<std::string, const Expr*>> named;
  std::unordered_map<std::string, const Expr*> named_index;
  void add_named(std::string name, const Expr* x) {
    named_index.emplace(name, x);  // the first of a name wins, as the search in order does
    named.emplace_back(std::move(name), x);
  }
  // Places of the world (scenarios only; empty elsewhere: `in zone` is then an error).
  std::vector<PlaceInfo> places;
};

// Compiles a checked condition expression. Errors (E022 unknown name, E023 unknown signal, E024
// incompatible unit, E028 self-reference, E031 not a condition, E034 inverted hysteresis) go to
// `diags`; returns false after an error.
// Limits of the compiler (error E026 at the location where they are exceeded): the depth of nested
// sub-conditions counting the bodies of the named conditions used, and the size of the program
// (a named condition is compiled once per program and shared by its uses).
inline constexpr int kMaxConditionDepth = 256;
inline constexpr size_t kMaxConditionNodes = 100000;

bool compile_condition(const Expr& x, const ConditionScope& scope, Diagnostics& diags, ConditionProgram& out);

// Evaluates a program. Construct once per program (allocates its state once), bind once, then
// update() every step: no allocation, no string lookup.
class ConditionEvaluator {
 public:
  ConditionEvaluator() = default;
  explicit ConditionEvaluator(const ConditionProgram& program);
  // Maps the program's signals to slots of the caller's value array (slot_of(name) -> index).
  // Returns false when a signal has no slot.
  bool bind(const std::function<int(std::string_view)>& slot_of);
  // Evaluates at time t (s) with signal values values[slot] (SI). Returns the truth.
  bool update(const double* values, double t);
  bool value() const { return value_; }
  // Time at which the current truth value began (the first update's t for the initial value).
  double since() const { return since_; }
  // How long the current truth value has held at time t.
  double held(double t) const { return t - since_; }
  void reset();

 private:
  std::vector<CondNode> nodes_;
  std::vector<std::string> signals_;
  std::vector<int> slot_map_;    // program signal index -> caller slot (identity until bound)
  std::vector<double> values_;   // per node
  std::vector<uint8_t> latched_; // Band / Latch state
  std::vector<double> start_;    // Hold: since when the operand is true (<0: not true)
  bool value_ = false;
  bool started_ = false;
  double since_ = 0.0;
};

// Interval analysis over the signals' declared ranges (hudlint).
enum class Tri : uint8_t { Never, Sometimes, Always };
Tri analyze_condition(const ConditionProgram& program, const std::function<SignalInfo(std::string_view)>& signal);

// Where a condition's signals must lie while it holds (hudlint): per signal, a union of closed
// intervals (SI, within the declared range); a signal not listed may take any value. Derived from the
// comparisons of one signal (or its abs) with constants, through and, or, not, in and for; a
// hysteresis or a latch constrains nothing. `never`: no value of the signals makes it hold.
// `exact`: the condition holds exactly in this region (comparisons joined by and; strictness aside).
struct ConditionRegion {
  using Intervals = std::vector<std::pair<double, double>>;
  std::vector<std::pair<std::string, Intervals>> signals;
  bool never = false;
  bool exact = false;
  const Intervals* find(std::string_view signal) const;
};
ConditionRegion condition_region(const ConditionProgram& program,
                                 const std::function<SignalInfo(std::string_view)>& signal);
// Can both conditions hold at one moment? Sound: false only when their regions provably exclude each
// other (an empty program holds always).
bool can_hold_together(const ConditionProgram& a, const ConditionProgram& b,
                       const std::function<SignalInfo(std::string_view)>& signal);
// The same for any number of conditions (all at once; none: true).
bool can_hold_together(const std::vector<const ConditionProgram*>& all,
                       const std::function<SignalInfo(std::string_view)>& signal);
// A program of one comparison `signal op k` (of |signal| with `abs`), for descriptions built in code.
ConditionProgram comparison_condition(std::string signal, CondOp op, double k, bool abs = false);

}  // namespace hudsim::dsl
