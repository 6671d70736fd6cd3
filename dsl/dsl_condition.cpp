#include "dsl/dsl_condition.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "dsl/dsl_diag.h"
#include "dsl/dsl_syntax.h"

namespace hudsim::dsl {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct NumInfo {
  Dim dim;
  bool dimensional = false;  // has a unit or is a signal (a bare number is not)
  std::string what;          // for messages: "'engine.speed'", "100 km/h", "abs('cabin.roll')"
  std::string unit;          // display unit of a signal ("rpm")
};

std::string dim_text(const Dim& d) { return d.dimensionless() ? "dimensionless" : d.name(); }
std::string a_dim(const Dim& d) {
  if (d.dimensionless()) return "dimensionless";
  std::string n = d.name();
  bool vowel = std::string_view("aeiou").find(n[0]) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", n);
}
std::string number_text(const Expr& x) {
  return x.has_unit ? fmt::format("{} {}", x.written, x.text) : fmt::format("{}", x.written);
}

class Compiler {
 public:
  Compiler(const ConditionScope& scope, Diagnostics& diags, ConditionProgram& out)
      : scope_(scope), diags_(diags), out_(out) {}

  bool run(const Expr& x) {
    int root = boolean(x);
    return ok_ && root >= 0;
  }

 private:
  int emit(CondNode n) {
    out_.nodes.push_back(n);
    return static_cast<int>(out_.nodes.size()) - 1;
  }
  int fail() {
    ok_ = false;
    return -1;
  }

  int signal_slot(const std::string& name) {
    for (size_t i = 0; i < out_.signals.size(); ++i)
      if (out_.signals[i] == name) return static_cast<int>(i);
    out_.signals.push_back(name);
    return static_cast<int>(out_.signals.size()) - 1;
  }

  // One level deeper for the life of the guard (numeric() and boolean() recurse through both).
  struct DepthGuard {
    int& d;
    explicit DepthGuard(int& depth) : d(depth) { ++d; }
    ~DepthGuard() { --d; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
  };

  const Expr* named(std::string_view name) const {
    if (scope_.named_index.size() == scope_.named.size()) {
      auto it = scope_.named_index.find(std::string(name));
      return it == scope_.named_index.end() ? nullptr : it->second;
    }
    for (const auto& [n, x] : scope_.named)
      if (n == name) return x;
    return nullptr;
  }

  int numeric(const Expr& x, NumInfo& info) {
    const DepthGuard guard(depth_);
    if (too_much(x)) return -1;
    switch (x.kind) {
      case ExprKind::Number: {
        CondNode n;
        n.op = CondOp::Const;
        n.k = x.number;
        info.dim = x.dim;
        info.dimensional = x.has_unit;
        info.what = number_text(x);
        return emit(n);
      }
      case ExprKind::Name: {
        if (named(x.text)) {
          diags_.error("E031", x.range, fmt::format("'{}' is a condition, not a value", x.text));
          return fail();
        }
        SignalInfo s;
        if (scope_.signal) {
          s = scope_.signal(x.text);
          if (!s.known) {
            Diagnostic& d = diags_.error("E023", x.range, fmt::format("unknown signal '{}'", x.text));
            suggest(d, x.text, scope_.signal_names, "signals");
            d.note("signals come from the machine's sensor catalogue (`sensors { sensor ... }`)");
            return fail();
          }
        }
        CondNode n;
        n.op = CondOp::Signal;
        n.slot = signal_slot(x.text);
        info.dim = s.dim;
        info.dimensional = s.known;
        info.what = fmt::format("'{}'", x.text);
        info.unit = s.unit;
        if (!s.known) info.dim = Dim{};
        unknown_dim_ = unknown_dim_ || !s.known;
        return emit(n);
      }
      case ExprKind::Call: {
        if (x.text != "abs") {
          diags_.error("E022", x.range, fmt::format("unknown function '{}'", x.text))
              .help("the one function of conditions is abs(value)");
          return fail();
        }
        if (x.args.size() != 1) {
          diags_.error("E021", x.range, fmt::format("abs takes 1 value, got {}", x.args.size()));
          return fail();
        }
        int a = numeric(x.args[0], info);
        if (a < 0) return -1;
        CondNode n;
        n.op = CondOp::Abs;
        n.a = a;
        info.what = "abs(" + info.what + ")";
        return emit(n);
      }
      case ExprKind::Distance: {
        const PlaceInfo* p = place(x.args[0], "distance to");
        if (!p) return fail();
        CondNode n;
        n.op = CondOp::Signal;
        n.slot = signal_slot(place_distance_signal(p->name));
        info.dim = dims::length;
        info.dimensional = true;
        info.what = fmt::format("the distance to {} '{}'", p->kind, p->name);
        info.unit = "m";
        return emit(n);
      }
      case ExprKind::Neg: {
        int a = numeric(x.args[0], info);
        if (a < 0) return -1;
        CondNode n;
        n.op = CondOp::Neg;
        n.a = a;
        return emit(n);
      }
      default:
        diags_.error("E031", x.range, fmt::format("expected a value here, got a {}", expr_kind_name(x.kind)));
        return fail();
    }
  }

  // Both sides of a comparison must have the same dimension; a bare number takes the other side's.
  bool compatible(const NumInfo& a, const NumInfo& b, const Expr& where_b) {
    if (unknown_dim_) return true;
    auto unit_of = [](const NumInfo& i) { return i.unit.empty() ? std::string() : fmt::format(" ({})", i.unit); };
    if (a.dimensional && b.dimensional && a.dim != b.dim) {
      diags_.error("E024", where_b.range,
                   fmt::format("incompatible units: {} is {}{}, but {} is {}{}", a.what, a_dim(a.dim), unit_of(a),
                               b.what, a_dim(b.dim), unit_of(b)));
      return false;
    }
    if (a.dimensional != b.dimensional) {
      const NumInfo& d = a.dimensional ? a : b;
      const NumInfo& bare = a.dimensional ? b : a;
      if (!d.dim.dimensionless()) {
        diags_.error("E024", where_b.range,
                     fmt::format("incompatible units: {} is {}{}, but {} has no unit", d.what, a_dim(d.dim), unit_of(d),
                                 bare.what))
            .help(fmt::format("write a unit, e.g. `{} {}`", bare.what, d.unit.empty() ? d.dim.si_unit() : d.unit));
        return false;
      }
    }
    return true;
  }

  int compare(const Expr& x) {
    NumInfo li, ri;
    int a = numeric(x.args[0], li);
    int b = numeric(x.args[1], ri);
    if (a < 0 || b < 0) return -1;
    if (!compatible(li, ri, x.args[1])) return fail();
    CondNode n;
    switch (x.op) {
      case CmpOp::Lt: n.op = CondOp::Lt; break;
      case CmpOp::Le: n.op = CondOp::Le; break;
      case CmpOp::Gt: n.op = CondOp::Gt; break;
      case CmpOp::Ge: n.op = CondOp::Ge; break;
      case CmpOp::Eq: n.op = CondOp::Eq; break;
      case CmpOp::Ne: n.op = CondOp::Ne; break;
    }
    n.a = a;
    n.b = b;
    return emit(n);
  }

  int in_range(const Expr& x) {
    NumInfo li;
    int a = numeric(x.args[0], li);
    if (a < 0) return -1;
    const Expr& r = x.args[1];
    if (r.kind != ExprKind::Range || r.args[0].kind != ExprKind::Number || r.args[1].kind != ExprKind::Number) {
      diags_.error("E015", r.range, fmt::format("'in' expects a range of numbers a..b, got a {}", expr_kind_name(r.kind)));
      return fail();
    }
    NumInfo lo;
    lo.dim = r.args[0].dim;
    lo.dimensional = r.args[0].has_unit;
    lo.what = r.args[0].has_unit ? fmt::format("{}..{} {}", r.args[0].written, r.args[1].written, r.args[0].text)
                                 : fmt::format("{}..{}", r.args[0].written, r.args[1].written);
    if (!compatible(li, lo, r)) return fail();
    if (r.args[0].number > r.args[1].number) {
      diags_.error("E035", r.range, fmt::format("inverted range: {} is above {}", r.args[0].written, r.args[1].written))
          .help("write the lower end first");
      return fail();
    }
    CondNode n;
    n.op = CondOp::In;
    n.a = a;
    n.k = r.args[0].number;
    n.k2 = r.args[1].number;
    return emit(n);
  }

  int deadband(const Expr& x) {
    const Expr& inner = x.args[0];
    const Expr& width = x.args[1];
    if (inner.kind != ExprKind::Compare && inner.kind != ExprKind::In) {
      diags_.error("E031", inner.range, "a deadband applies to a comparison or a range test")
          .help("write e.g. `engine.speed > 2200 rpm deadband 100 rpm`");
      return fail();
    }
    if (inner.kind == ExprKind::Compare && (inner.op == CmpOp::Eq || inner.op == CmpOp::Ne)) {
      diags_.error("E029", inner.range, "a deadband needs an ordered comparison (<, <=, >, >=) or a range test");
      return fail();
    }
    int a = inner.kind == ExprKind::Compare ? compare(inner) : in_range(inner);
    if (a < 0) return -1;
    if (width.kind != ExprKind::Number) {
      diags_.error("E015", width.range, "the deadband must be a number");
      return fail();
    }
    // The width has the dimension of the compared value.
    NumInfo vi;
    vi.dim = width.dim;
    vi.dimensional = width.has_unit;
    vi.what = fmt::format("the deadband {}", number_text(width));
    NumInfo ci;
    {
      const Expr& value = inner.args[0];
      ConditionProgram scratch;
      Diagnostics quiet(diags_.sources());
      Compiler probe(scope_, quiet, scratch);
      probe.numeric(value, ci);
    }
    if (!compatible(ci, vi, width)) return fail();
    const double band = width.number - width.offset;  // a difference: 2 degC is 2 K
    if (band < 0) {
      diags_.error("E034", width.range, fmt::format("inverted hysteresis: negative deadband {}", number_text(width)))
          .help("the deadband is how far the value must come back before the condition turns false; it is >= 0");
      return fail();
    }
    // A deadband as wide as the signal's declared range never lets the condition go (W122).
    int slot = -1;
    double rlo = 0, rhi = 0;
    if (scope_.signal && region(a, slot, rlo, rhi)) {
      const std::string& name = out_.signals[static_cast<size_t>(slot)];
      SignalInfo s = scope_.signal(name);
      if (s.known && std::isfinite(s.lo) && std::isfinite(s.hi) && band >= s.hi - s.lo) {
        auto u = parse_unit(s.unit);
        double f = u ? u->factor : 1.0, o = u ? u->offset : 0.0;
        diags_.warning("W122", width.range,
                       fmt::format("the deadband {} is as wide as '{}''s whole declared range {:.6g}..{:.6g}{}: once "
                                   "true, the condition never turns false",
                                   number_text(width), name, (s.lo - o) / f, (s.hi - o) / f,
                                   s.unit.empty() ? "" : " " + s.unit))
            .help("a deadband is how far the value must come back before the condition turns false; make it a "
                  "small part of the range");
      }
    }
    CondNode n;
    n.op = CondOp::Band;
    n.a = a;
    n.k = band;
    n.cmp = out_.nodes[static_cast<size_t>(a)].op;
    return emit(n);
  }

  // Region of a comparison of one signal with a constant: [lo, hi] (openness ignored).
  bool region(int node, int& slot, double& lo, double& hi) const {
    const CondNode& n = out_.nodes[static_cast<size_t>(node)];
    auto is_sig = [&](int i) { return i >= 0 && out_.nodes[static_cast<size_t>(i)].op == CondOp::Signal; };
    auto is_const = [&](int i) { return i >= 0 && out_.nodes[static_cast<size_t>(i)].op == CondOp::Const; };
    if (n.op == CondOp::In && is_sig(n.a)) {
      slot = out_.nodes[static_cast<size_t>(n.a)].slot;
      lo = n.k;
      hi = n.k2;
      return true;
    }
    if (n.op >= CondOp::Lt && n.op <= CondOp::Ge && is_sig(n.a) && is_const(n.b)) {
      slot = out_.nodes[static_cast<size_t>(n.a)].slot;
      double c = out_.nodes[static_cast<size_t>(n.b)].k;
      if (n.op == CondOp::Lt || n.op == CondOp::Le) { lo = -kInf; hi = c; }
      else { lo = c; hi = kInf; }
      // Strict bounds meeting at one point do not overlap; make them half a ulp narrower.
      if (n.op == CondOp::Lt) hi = std::nextafter(c, -kInf);
      if (n.op == CondOp::Gt) lo = std::nextafter(c, kInf);
      return true;
    }
    return false;
  }

  int latch(const Expr& x) {
    int a = boolean(x.args[0]);
    int b = boolean(x.args[1]);
    if (a < 0 || b < 0) return -1;
    int sa = -1, sb = -1;
    double alo, ahi, blo, bhi;
    if (region(a, sa, alo, ahi) && region(b, sb, blo, bhi) && sa == sb) {
      double lo = std::max(alo, blo), hi = std::min(ahi, bhi);
      if (lo <= hi) {
        // Shown in the signal's display unit.
        std::string name = out_.signals[static_cast<size_t>(sa)];
        std::string unit = scope_.signal ? scope_.signal(name).unit : std::string();
        auto u = parse_unit(unit);
        double f = u ? u->factor : 1.0;
        std::string suffix = u ? " " + unit : std::string();
        auto show = [&](double v) { return fmt::format("{:.6g}", v / f); };
        std::string overlap = std::isinf(lo) || std::isinf(hi)
                                  ? (std::isinf(hi) ? fmt::format("from {}{} up", show(lo), suffix)
                                                    : fmt::format("up to {}{}", show(hi), suffix))
                                  : fmt::format("at {}..{}{}", show(lo), show(hi), suffix);
        diags_.error("E034", x.range, fmt::format("inverted hysteresis: the enter and leave bounds of '{}' overlap {}",
                                                  out_.signals[static_cast<size_t>(sa)], overlap))
            .note("where both hold, the condition would switch on and off every step")
            .help("the leave bound must lie outside the enter region, e.g. `enter x >= 2200 rpm leave x <= 2000 rpm`");
        return fail();
      }
    }
    CondNode n;
    n.op = CondOp::Latch;
    n.a = a;
    n.b = b;
    return emit(n);
  }

  const PlaceInfo* place(const Expr& name, std::string_view what) {
    for (const auto& p : scope_.places)
      if (p.name == name.text) return &p;
    std::vector<std::string_view> names;
    for (const auto& p : scope_.places) names.push_back(p.name);
    Diagnostic& d = diags_.error("E022", name.range, fmt::format("unknown place '{}' after '{}'", name.text, what));
    auto near = nearest(name.text, names);
    if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
    if (names.empty()) d.note("places are the zones and sand piles of the scenario's world; this one has none");
    else d.note(fmt::format("places of the world: {}", fmt::join(names, ", ")));
    return nullptr;
  }

  int inside(const Expr& x) {
    const PlaceInfo* p = place(x.args[0], "in " + x.text);
    if (!p) return fail();
    if (x.text != "place" && x.text != p->kind) {
      diags_.error("E024", x.range, fmt::format("'{}' is a {}, not a {}", p->name, p->kind, x.text))
          .help(fmt::format("write `in {} {}`", p->kind, p->name));
      return fail();
    }
    CondNode s;
    s.op = CondOp::Signal;
    s.slot = signal_slot(place_inside_signal(p->name));
    int a = emit(s);
    CondNode half;
    half.op = CondOp::Const;
    half.k = 0.5;
    int b = emit(half);
    CondNode n;
    n.op = CondOp::Gt;
    n.a = a;
    n.b = b;
    return emit(n);
  }

  // Guards every recursive step: too deep or too large is one error (E026) at `x`, then the
  // compilation unwinds without further work.
  bool too_much(const Expr& x) {
    if (aborted_) return true;
    auto through = [&](Diagnostic& d) {
      if (!stack_.empty()) d.note(fmt::format("inside the named conditions: {}", fmt::join(stack_, " -> ")));
    };
    if (depth_ > kMaxConditionDepth) {
      Diagnostic& d = diags_.error("E026", x.range,
                                   fmt::format("condition nested too deep, limit {} levels (named conditions count "
                                               "as the levels of their bodies)",
                                               kMaxConditionDepth));
      through(d);
      aborted_ = true;
    } else if (out_.nodes.size() > kMaxConditionNodes) {
      Diagnostic& d = diags_.error("E026", x.range,
                                   fmt::format("condition too large, limit {} operations (its named conditions "
                                               "included)",
                                               kMaxConditionNodes));
      through(d);
      aborted_ = true;
    }
    if (aborted_) ok_ = false;
    return aborted_;
  }

  // A chain `a and b or c ...` is a left-deep tree as long as the chain: walk its left spine in a
  // loop so that only parentheses (and named conditions) recurse.
  int chain(const Expr& top) {
    std::vector<const Expr*> spine;
    const Expr* leaf = &top;
    while (leaf->kind == ExprKind::And || leaf->kind == ExprKind::Or) {
      spine.push_back(leaf);
      leaf = &leaf->args[0];
    }
    int acc = boolean(*leaf);
    for (size_t i = spine.size(); i-- > 0;) {
      if (aborted_) return fail();
      int b = boolean(spine[i]->args[1]);
      if (acc < 0 || b < 0) {
        acc = -1;
        continue;
      }
      CondNode n;
      n.op = spine[i]->kind == ExprKind::And ? CondOp::And : CondOp::Or;
      n.a = acc;
      n.b = b;
      acc = emit(n);
    }
    return acc;
  }

  int boolean(const Expr& x) {
    const DepthGuard guard(depth_);
    if (too_much(x)) return -1;
    switch (x.kind) {
      case ExprKind::Inside: return inside(x);
      case ExprKind::Compare: return compare(x);
      case ExprKind::In: return in_range(x);
      case ExprKind::Deadband: return deadband(x);
      case ExprKind::Latch: return latch(x);
      case ExprKind::Bool: {
        CondNode n;
        n.op = CondOp::Const;
        n.k = x.number;
        return emit(n);
      }
      case ExprKind::Not: {
        int a = boolean(x.args[0]);
        if (a < 0) return -1;
        CondNode n;
        n.op = CondOp::Not;
        n.a = a;
        return emit(n);
      }
      case ExprKind::And:
      case ExprKind::Or: return chain(x);
      case ExprKind::For: {
        int a = boolean(x.args[0]);
        const Expr& d = x.args[1];
        if (a < 0) return -1;
        if (d.kind != ExprKind::Number || d.dim != dims::time || !d.has_unit) {
          diags_.error("E011", d.range,
                       fmt::format("dimension mismatch: a hold time is a time (s), got {}",
                                   d.kind == ExprKind::Number ? (d.has_unit ? dim_text(d.dim) : "a number without unit")
                                                              : std::string("a ") + expr_kind_name(d.kind)))
              .help("write e.g. `for 1 s`");
          return fail();
        }
        if (d.number < 0) {
          diags_.error("E025", d.range, "a hold time cannot be negative");
          return fail();
        }
        CondNode n;
        n.op = CondOp::Hold;
        n.a = a;
        n.k = d.number;
        return emit(n);
      }
      case ExprKind::Name: {
        if (const Expr* body = named(x.text)) {
          for (const auto& s : stack_)
            if (s == x.text) {
              diags_.error("E028", x.range, fmt::format("condition '{}' refers to itself", x.text))
                  .note(fmt::format("through: {} -> {}", fmt::join(stack_, " -> "), x.text));
              return fail();
            }
          // Compiled once per program and shared by every later use: the nodes of a named condition
          // are a pure function of its body (its stateful nodes -- hold, latch, deadband -- see the
          // same inputs wherever it is used), so sharing them keeps the program linear in the source
          // where expanding each use again grows exponentially with names used several times.
          if (auto it = compiled_.find(x.text); it != compiled_.end()) return it->second;
          stack_.push_back(x.text);
          int r = boolean(*body);
          stack_.pop_back();
          if (!aborted_) compiled_.emplace(x.text, r);
          return r;
        }
        if (scope_.signal && scope_.signal(x.text).known) {
          diags_.error("E031", x.range, fmt::format("'{}' is a signal, not a condition", x.text))
              .help(fmt::format("compare it, e.g. `{} > 0`", x.text));
          return fail();
        }
        Diagnostic& d = diags_.error("E022", x.range, fmt::format("unknown condition '{}'", x.text));
        std::vector<std::string_view> names;
        for (const auto& [n, e] : scope_.named) names.push_back(n);
        auto near = nearest(x.text, names);
        if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
        else d.note("name a condition with `condition <name> = <condition>` before using it");
        return fail();
      }
      default:
        diags_.error("E031", x.range, fmt::format("expected a condition, got a {}", expr_kind_name(x.kind)))
            .help("a condition compares a signal: `engine.speed > 2200 rpm`, `bucket.height in 0.1..0.3 m`");
        return fail();
    }
  }

  const ConditionScope& scope_;
  Diagnostics& diags_;
  ConditionProgram& out_;
  std::vector<std::string> stack_;
  std::map<std::string, int, std::less<>> compiled_;  // named condition -> its node (-1: failed)
  int depth_ = 0;         // boolean()/numeric() calls under way
  bool aborted_ = false;  // a limit was hit: stop compiling
  bool ok_ = true;
  bool unknown_dim_ = false;
};

std::string source_text(const Diagnostics& diags, const Expr& x) {
  if (!x.range.valid() || x.range.file >= diags.sources().size()) return {};
  const std::string& text = diags.sources().file(x.range.file).text;
  if (x.range.end > text.size() || x.range.begin > x.range.end) return {};
  return text.substr(x.range.begin, x.range.end - x.range.begin);
}

}  // namespace

std::string place_inside_signal(std::string_view place) { return fmt::format("place.{}.inside", place); }
std::string place_distance_signal(std::string_view place) { return fmt::format("place.{}.distance", place); }

bool compile_condition(const Expr& x, const ConditionScope& scope, Diagnostics& diags, ConditionProgram& out) {
  out = ConditionProgram{};
  out.text = source_text(diags, x);
  out.source = x.range.file;
  out.begin = x.range.begin;
  out.end = x.range.end;
  Compiler c(scope, diags, out);
  bool ok = c.run(x);
  if (!ok) out.nodes.clear();
  return ok;
}

// ---------------------------------------------------------------- evaluation
ConditionEvaluator::ConditionEvaluator(const ConditionProgram& program)
    : nodes_(program.nodes),
      signals_(program.signals),
      values_(program.nodes.size(), 0.0),
      latched_(program.nodes.size(), 0),
      start_(program.nodes.size(), -1.0) {
  slot_map_.resize(signals_.size());
  for (size_t i = 0; i < slot_map_.size(); ++i) slot_map_[i] = static_cast<int>(i);
}

bool ConditionEvaluator::bind(const std::function<int(std::string_view)>& slot_of) {
  bool ok = true;
  for (size_t i = 0; i < signals_.size(); ++i) {
    slot_map_[i] = slot_of(signals_[i]);
    ok = ok && slot_map_[i] >= 0;
  }
  return ok;
}

void ConditionEvaluator::reset() {
  std::fill(values_.begin(), values_.end(), 0.0);
  std::fill(latched_.begin(), latched_.end(), 0);
  std::fill(start_.begin(), start_.end(), -1.0);
  started_ = false;
  value_ = false;
  since_ = 0.0;
}

bool ConditionEvaluator::update(const double* values, double t) {
  const size_t n = nodes_.size();
  if (n == 0) return false;
  double* v = values_.data();
  for (size_t i = 0; i < n; ++i) {
    const CondNode& node = nodes_[i];
    const double a = node.a >= 0 ? v[node.a] : 0.0;
    const double b = node.b >= 0 ? v[node.b] : 0.0;
    double r = 0.0;
    switch (node.op) {
      case CondOp::Signal: {
        const int s = slot_map_[static_cast<size_t>(node.slot)];
        r = s >= 0 ? values[s] : 0.0;
        break;
      }
      case CondOp::Const: r = node.k; break;
      case CondOp::Abs: r = std::fabs(a); break;
      case CondOp::Neg: r = -a; break;
      case CondOp::Lt: r = a < b; break;
      case CondOp::Le: r = a <= b; break;
      case CondOp::Gt: r = a > b; break;
      case CondOp::Ge: r = a >= b; break;
      case CondOp::Eq: r = a == b; break;
      case CondOp::Ne: r = a != b; break;
      case CondOp::In: r = a >= node.k && a <= node.k2; break;
      case CondOp::Band: {
        // Enter by the wrapped test; once in, stay while the test relaxed by the deadband holds.
        const CondNode& inner = nodes_[static_cast<size_t>(node.a)];
        const double x = v[inner.a];
        bool in = latched_[i] != 0;
        if (!in) {
          in = a != 0.0;
        } else {
          switch (node.cmp) {
            case CondOp::Gt: in = x > v[inner.b] - node.k; break;
            case CondOp::Ge: in = x >= v[inner.b] - node.k; break;
            case CondOp::Lt: in = x < v[inner.b] + node.k; break;
            case CondOp::Le: in = x <= v[inner.b] + node.k; break;
            case CondOp::In: in = x >= inner.k - node.k && x <= inner.k2 + node.k; break;
            default: in = a != 0.0; break;
          }
        }
        latched_[i] = in ? 1 : 0;
        r = in;
        break;
      }
      case CondOp::Latch: {
        bool on = latched_[i] != 0;
        on = on ? !(b != 0.0) : (a != 0.0);
        latched_[i] = on ? 1 : 0;
        r = on;
        break;
      }
      case CondOp::Not: r = !(a != 0.0); break;
      case CondOp::And: r = (a != 0.0) && (b != 0.0); break;
      case CondOp::Or: r = (a != 0.0) || (b != 0.0); break;
      case CondOp::Hold: {
        if (a != 0.0) {
          if (start_[i] < 0.0) start_[i] = t;
          r = t - start_[i] >= node.k - 1e-9;
        } else {
          start_[i] = -1.0;
          r = 0.0;
        }
        break;
      }
    }
    v[i] = r;
  }
  bool result = v[n - 1] != 0.0;
  if (!started_ || result != value_) {
    since_ = t;
    started_ = true;
  }
  value_ = result;
  return result;
}

// ---------------------------------------------------------------- interval analysis
Tri analyze_condition(const ConditionProgram& p, const std::function<SignalInfo(std::string_view)>& signal) {
  const size_t n = p.nodes.size();
  if (n == 0) return Tri::Sometimes;
  std::vector<double> lo(n, 0.0), hi(n, 0.0);
  std::vector<Tri> tri(n, Tri::Sometimes);
  auto from_bool = [](bool always, bool never) { return always ? Tri::Always : never ? Tri::Never : Tri::Sometimes; };
  for (size_t i = 0; i < n; ++i) {
    const CondNode& c = p.nodes[i];
    const size_t a = static_cast<size_t>(std::max(c.a, 0)), b = static_cast<size_t>(std::max(c.b, 0));
    switch (c.op) {
      case CondOp::Signal: {
        SignalInfo s = signal ? signal(p.signals[static_cast<size_t>(c.slot)]) : SignalInfo{};
        lo[i] = s.known ? s.lo : -kInf;
        hi[i] = s.known ? s.hi : kInf;
        break;
      }
      case CondOp::Const:
        lo[i] = hi[i] = c.k;
        tri[i] = from_bool(c.k != 0.0, c.k == 0.0);
        break;
      case CondOp::Abs:
        if (lo[a] >= 0) { lo[i] = lo[a]; hi[i] = hi[a]; }
        else if (hi[a] <= 0) { lo[i] = -hi[a]; hi[i] = -lo[a]; }
        else { lo[i] = 0; hi[i] = std::max(-lo[a], hi[a]); }
        break;
      case CondOp::Neg: lo[i] = -hi[a]; hi[i] = -lo[a]; break;
      case CondOp::Gt: tri[i] = from_bool(lo[a] > hi[b], hi[a] <= lo[b]); break;
      case CondOp::Ge: tri[i] = from_bool(lo[a] >= hi[b], hi[a] < lo[b]); break;
      case CondOp::Lt: tri[i] = from_bool(hi[a] < lo[b], lo[a] >= hi[b]); break;
      case CondOp::Le: tri[i] = from_bool(hi[a] <= lo[b], lo[a] > hi[b]); break;
      case CondOp::Eq: tri[i] = from_bool(lo[a] == hi[a] && lo[b] == hi[b] && lo[a] == lo[b], hi[a] < lo[b] || lo[a] > hi[b]); break;
      case CondOp::Ne: tri[i] = from_bool(hi[a] < lo[b] || lo[a] > hi[b], lo[a] == hi[a] && lo[b] == hi[b] && lo[a] == lo[b]); break;
      case CondOp::In: tri[i] = from_bool(lo[a] >= c.k && hi[a] <= c.k2, hi[a] < c.k || lo[a] > c.k2); break;
      case CondOp::Band: tri[i] = tri[a]; break;
      case CondOp::Latch: tri[i] = tri[a] == Tri::Never ? Tri::Never : tri[a] == Tri::Always && tri[b] == Tri::Never ? Tri::Always : Tri::Sometimes; break;
      case CondOp::Not: tri[i] = tri[a] == Tri::Always ? Tri::Never : tri[a] == Tri::Never ? Tri::Always : Tri::Sometimes; break;
      case CondOp::And:
        tri[i] = (tri[a] == Tri::Never || tri[b] == Tri::Never) ? Tri::Never
                 : (tri[a] == Tri::Always && tri[b] == Tri::Always) ? Tri::Always : Tri::Sometimes;
        break;
      case CondOp::Or:
        tri[i] = (tri[a] == Tri::Always || tri[b] == Tri::Always) ? Tri::Always
                 : (tri[a] == Tri::Never && tri[b] == Tri::Never) ? Tri::Never : Tri::Sometimes;
        break;
      case CondOp::Hold: tri[i] = tri[a]; break;
    }
  }
  if (tri[n - 1] == Tri::Sometimes && condition_region(p, signal).never) return Tri::Never;
  return tri[n - 1];
}

// ---- regions ------------------------------------------------------------------------------------

namespace {

using Intervals = ConditionRegion::Intervals;

Intervals normalized(Intervals v) {
  std::sort(v.begin(), v.end());
  Intervals out;
  for (const auto& [lo, hi] : v) {
    if (!(lo <= hi)) continue;
    if (!out.empty() && lo <= out.back().second) out.back().second = std::max(out.back().second, hi);
    else out.emplace_back(lo, hi);
  }
  return out;
}
Intervals intersected(const Intervals& a, const Intervals& b) {
  Intervals out;
  for (const auto& [alo, ahi] : a)
    for (const auto& [blo, bhi] : b) {
      double lo = std::max(alo, blo), hi = std::min(ahi, bhi);
      if (lo <= hi) out.emplace_back(lo, hi);
    }
  return normalized(out);
}
Intervals united(Intervals a, const Intervals& b) {
  a.insert(a.end(), b.begin(), b.end());
  return normalized(a);
}
// The complement over the doubles (strict bounds are the neighbouring double).
Intervals complemented(const Intervals& a) {
  Intervals out;
  double from = -kInf;
  bool open = true;  // `from` itself is outside a
  for (const auto& [lo, hi] : a) {
    double upto = std::nextafter(lo, -kInf);
    if (lo > -kInf && (open ? from <= upto : from < lo)) out.emplace_back(open ? from : std::nextafter(from, kInf), upto);
    from = hi;
    open = false;
  }
  if (open) out.emplace_back(-kInf, kInf);
  else if (from < kInf) out.emplace_back(std::nextafter(from, kInf), kInf);
  return normalized(out);
}

struct NodeRegion {
  std::map<int, Intervals> m;  // slot -> where it must lie
  bool never = false;
  bool exact = false;
  bool known = false;  // a boolean node analysed (else: unconstrained)
};

}  // namespace

const ConditionRegion::Intervals* ConditionRegion::find(std::string_view signal) const {
  for (const auto& [name, v] : signals)
    if (name == signal) return &v;
  return nullptr;
}

ConditionRegion condition_region(const ConditionProgram& p, const std::function<SignalInfo(std::string_view)>& signal) {
  ConditionRegion out;
  const size_t n = p.nodes.size();
  if (n == 0) return out;
  // Numeric nodes: a signal (kind 1), |signal| (2) or a constant (3).
  std::vector<int> kind(n, 0), slot(n, -1);
  std::vector<NodeRegion> r(n);
  auto atom = [&](int s, bool abs, CondOp op, double k, double k2) {
    NodeRegion x;
    x.known = x.exact = true;
    Intervals v;
    const double below = std::nextafter(k, -kInf), above = std::nextafter(k, kInf);  // strict bounds
    if (!abs) {
      switch (op) {
        case CondOp::Lt: v = {{-kInf, below}}; break;
        case CondOp::Le: v = {{-kInf, k}}; break;
        case CondOp::Gt: v = {{above, kInf}}; break;
        case CondOp::Ge: v = {{k, kInf}}; break;
        case CondOp::Eq: v = {{k, k}}; break;
        case CondOp::In: v = {{k, k2}}; break;
        default: v = {{-kInf, kInf}}; x.exact = false; break;
      }
    } else {
      switch (op) {
        case CondOp::Lt: v = {{-below, below}}; break;
        case CondOp::Le: v = {{-k, k}}; break;
        case CondOp::Gt: v = k < 0 ? Intervals{{-kInf, kInf}} : Intervals{{-kInf, -above}, {above, kInf}}; break;
        case CondOp::Ge: v = k <= 0 ? Intervals{{-kInf, kInf}} : Intervals{{-kInf, -k}, {k, kInf}}; break;
        case CondOp::Eq: v = {{-k, -k}, {k, k}}; break;
        case CondOp::In: v = {{-k2, -k}, {k, k2}}; break;
        default: v = {{-kInf, kInf}}; x.exact = false; break;
      }
    }
    x.m[s] = normalized(v);
    x.never = x.m[s].empty();
    return x;
  };
  auto flip = [](CondOp op) {
    switch (op) {
      case CondOp::Lt: return CondOp::Gt;
      case CondOp::Le: return CondOp::Ge;
      case CondOp::Gt: return CondOp::Lt;
      case CondOp::Ge: return CondOp::Le;
      default: return op;
    }
  };
  for (size_t i = 0; i < n; ++i) {
    const CondNode& c = p.nodes[i];
    const auto a = static_cast<size_t>(std::max(c.a, 0)), b = static_cast<size_t>(std::max(c.b, 0));
    switch (c.op) {
      case CondOp::Signal: kind[i] = 1; slot[i] = c.slot; break;
      case CondOp::Abs: if (kind[a] == 1) { kind[i] = 2; slot[i] = slot[a]; } break;
      case CondOp::Const:
        kind[i] = 3;
        r[i].known = true;
        r[i].never = c.k == 0.0;
        r[i].exact = true;
        break;
      case CondOp::Lt: case CondOp::Le: case CondOp::Gt: case CondOp::Ge: case CondOp::Eq: case CondOp::Ne:
        if ((kind[a] == 1 || kind[a] == 2) && kind[b] == 3) r[i] = atom(slot[a], kind[a] == 2, c.op, p.nodes[b].k, 0);
        else if ((kind[b] == 1 || kind[b] == 2) && kind[a] == 3) r[i] = atom(slot[b], kind[b] == 2, flip(c.op), p.nodes[a].k, 0);
        break;
      case CondOp::In:
        if (kind[a] == 1 || kind[a] == 2) r[i] = atom(slot[a], kind[a] == 2, CondOp::In, c.k, c.k2);
        break;
      case CondOp::Not:
        if (r[a].known && r[a].exact && r[a].m.size() == 1) {
          r[i].known = true;
          r[i].exact = true;
          for (const auto& [s, v] : r[a].m) r[i].m[s] = complemented(v);
        } else if (r[a].known && r[a].exact && r[a].m.empty()) {
          r[i].known = true;
          r[i].exact = true;
          r[i].never = !r[a].never;
        }
        break;
      case CondOp::And:
        r[i].known = true;
        r[i].exact = r[a].known && r[b].known && r[a].exact && r[b].exact;
        r[i].never = r[a].never || r[b].never;
        r[i].m = r[a].m;
        for (const auto& [s, v] : r[b].m) {
          auto it = r[i].m.find(s);
          r[i].m[s] = it == r[i].m.end() ? v : intersected(it->second, v);
        }
        break;
      case CondOp::Or:
        if (r[a].never) { r[i] = r[b]; break; }
        if (r[b].never) { r[i] = r[a]; break; }
        r[i].known = true;
        for (const auto& [s, v] : r[a].m)
          if (auto it = r[b].m.find(s); it != r[b].m.end()) r[i].m[s] = united(v, it->second);
        r[i].exact = r[a].exact && r[b].exact && r[a].m.size() == 1 && r[b].m.size() == 1 && r[i].m.size() == 1;
        break;
      case CondOp::Hold:
        r[i] = r[a];
        r[i].exact = false;
        break;
      case CondOp::Neg: case CondOp::Band: case CondOp::Latch: break;
    }
  }
  const NodeRegion& root = r[n - 1];
  out.never = root.never;
  out.exact = root.known && root.exact;
  for (const auto& [s, v] : root.m) {
    const std::string& name = p.signals[static_cast<size_t>(s)];
    Intervals within = v;
    if (SignalInfo info = signal ? signal(name) : SignalInfo{}; info.known) within = intersected(v, {{info.lo, info.hi}});
    if (within.empty()) out.never = true;
    out.signals.emplace_back(name, std::move(within));
  }
  return out;
}

bool can_hold_together(const std::vector<const ConditionProgram*>& all,
                       const std::function<SignalInfo(std::string_view)>& signal) {
  std::map<std::string, Intervals, std::less<>> where;
  for (const ConditionProgram* p : all) {
    if (!p || p->empty()) continue;
    ConditionRegion r = condition_region(*p, signal);
    if (r.never) return false;
    for (auto& [name, v] : r.signals) {
      auto it = where.find(name);
      if (it == where.end()) {
        where.emplace(name, std::move(v));
        continue;
      }
      it->second = intersected(it->second, v);
      if (it->second.empty()) return false;
    }
  }
  return true;
}

bool can_hold_together(const ConditionProgram& a, const ConditionProgram& b,
                       const std::function<SignalInfo(std::string_view)>& signal) {
  return can_hold_together(std::vector<const ConditionProgram*>{&a, &b}, signal);
}

ConditionProgram comparison_condition(std::string signal, CondOp op, double k, bool abs) {
  ConditionProgram p;
  p.signals.push_back(signal);
  CondNode s;
  s.op = CondOp::Signal;
  s.slot = 0;
  p.nodes.push_back(s);
  if (abs) {
    CondNode a;
    a.op = CondOp::Abs;
    a.a = 0;
    p.nodes.push_back(a);
  }
  CondNode c;
  c.op = CondOp::Const;
  c.k = k;
  p.nodes.push_back(c);
  CondNode cmp;
  cmp.op = op;
  cmp.a = static_cast<int32_t>(p.nodes.size()) - 2;
  cmp.b = static_cast<int32_t>(p.nodes.size()) - 1;
  p.nodes.push_back(cmp);
  const char* ops[] = {"<", "<=", ">", ">=", "==", "!="};
  int oi = static_cast<int>(op) - static_cast<int>(CondOp::Lt);
  p.text = fmt::format("{}{}{} {} {:g}", abs ? "abs(" : "", signal, abs ? ")" : "", oi >= 0 && oi < 6 ? ops[oi] : "?", k);
  return p;
}

}  // namespace hudsim::dsl
