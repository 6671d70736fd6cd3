// Conditions: evaluation (comparisons, ranges, abs, logic), hold time, hysteresis (deadband and
// enter/leave), named conditions, interval analysis, and no allocation per evaluation.
#include <gtest/gtest.h>

#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <fmt/format.h>

#include "dsl/dsl.h"

// Counts heap allocations so the test can assert that evaluation allocates nothing.
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace hudsim::dsl;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A catalogue: x (m, -10..10), speed (rpm, 0..2500), roll (deg, -45..45).
SignalInfo test_signal(std::string_view name) {
  SignalInfo s;
  if (name == "x") s = {true, dims::length, -10.0, 10.0, "m"};
  if (name == "speed") s = {true, dims::angular_velocity, 0.0, 2500 * 2 * kPi / 60, "rpm"};
  if (name == "roll") s = {true, dims::angle, -45 * kPi / 180, 45 * kPi / 180, "deg"};
  return s;
}

struct Compiled {
  Session session;
  ConditionProgram program;
  bool ok = false;
  std::vector<Expr> named_exprs;
};

// Compiles `text`; `named` lists (name, text) of named conditions.
std::unique_ptr<Compiled> compile(const std::string& text, std::vector<std::pair<std::string, std::string>> named = {}) {
  auto c = std::make_unique<Compiled>();
  ConditionScope scope;
  scope.signal = test_signal;
  scope.signal_names = {"x", "speed", "roll"};
  c->named_exprs.reserve(named.size());
  for (const auto& [n, t] : named) {
    int src = c->session.sources.add("<" + n + ">", t);
    Expr x;
    EXPECT_TRUE(parse_expr(c->session.sources, src, c->session.diags, x));
    c->named_exprs.push_back(std::move(x));
    scope.named.emplace_back(n, &c->named_exprs.back());
  }
  int src = c->session.sources.add("<test>", text);
  Expr x;
  EXPECT_TRUE(parse_expr(c->session.sources, src, c->session.diags, x)) << c->session.diags.render_text();
  c->ok = compile_condition(x, scope, c->session.diags, c->program);
  return c;
}

// Evaluator with slots x=0, speed=1, roll=2.
ConditionEvaluator evaluator(const ConditionProgram& p) {
  ConditionEvaluator e(p);
  EXPECT_TRUE(e.bind([](std::string_view n) { return n == "x" ? 0 : n == "speed" ? 1 : n == "roll" ? 2 : -1; }));
  return e;
}

bool eval_once(const std::string& text, double x, double speed = 0, double roll = 0) {
  auto c = compile(text);
  EXPECT_TRUE(c->ok) << text << "\n" << c->session.diags.render_text();
  auto e = evaluator(c->program);
  double v[3] = {x, speed, roll};
  return e.update(v, 0.0);
}

}  // namespace

TEST(Condition, ComparisonsRangesAbsAndLogic) {
  EXPECT_TRUE(eval_once("x > 1 m", 1.5));
  EXPECT_FALSE(eval_once("x > 1 m", 1.0));
  EXPECT_TRUE(eval_once("x >= 1 m", 1.0));
  EXPECT_TRUE(eval_once("x < 10 cm", 0.05));
  EXPECT_FALSE(eval_once("x <= 10 cm", 0.11));
  EXPECT_TRUE(eval_once("x == 2 m", 2.0));
  EXPECT_TRUE(eval_once("x != 2 m", 2.5));
  EXPECT_TRUE(eval_once("x in 0.1..0.3 m", 0.3));
  EXPECT_FALSE(eval_once("x in 0.1..0.3 m", 0.31));
  EXPECT_TRUE(eval_once("x in -5..5 mm", -0.005));
  EXPECT_TRUE(eval_once("abs(roll) >= 20 deg", 0, 0, -21 * kPi / 180));
  EXPECT_FALSE(eval_once("abs(roll) >= 20 deg", 0, 0, 19 * kPi / 180));
  EXPECT_TRUE(eval_once("speed > 2000 rpm and x < 1 m", 0.5, 2100 * 2 * kPi / 60));
  EXPECT_FALSE(eval_once("speed > 2000 rpm and x < 1 m", 1.5, 2100 * 2 * kPi / 60));
  EXPECT_TRUE(eval_once("speed > 2000 rpm or x < 1 m", 0.5, 0));
  EXPECT_TRUE(eval_once("not x > 1 m", 0.5));
  EXPECT_TRUE(eval_once("not (x > 1 m or x < -1 m)", 0.5));
  EXPECT_TRUE(eval_once("-x > 1 m", -2.0));
}

TEST(Condition, HoldTimeAndSince) {
  auto c = compile("x > 1 m for 1 s");
  ASSERT_TRUE(c->ok);
  auto e = evaluator(c->program);
  double v[3] = {0, 0, 0};
  const double h = 0.01;
  int step = 0;
  auto run = [&](double x, double duration) {
    v[0] = x;
    for (int i = 0; i < static_cast<int>(std::lround(duration / h)); ++i) e.update(v, (step++) * h);
  };
  run(0.0, 0.5);  // false from t = 0
  EXPECT_FALSE(e.value());
  EXPECT_DOUBLE_EQ(e.since(), 0.0);
  run(2.0, 0.99);  // true from t = 0.50; not held for 1 s yet (last update at t = 1.48)
  EXPECT_FALSE(e.value());
  run(2.0, 0.03);  // updates at 1.49, 1.50 (held exactly 1 s), 1.51
  EXPECT_TRUE(e.value());
  EXPECT_NEAR(e.since(), 1.50, 1e-9);
  run(0.0, 0.01);  // drops out: resets the hold
  EXPECT_FALSE(e.value());
  run(2.0, 0.5);
  EXPECT_FALSE(e.value()) << "the hold restarts after the operand was false";
  run(2.0, 0.6);
  EXPECT_TRUE(e.value());
  EXPECT_NEAR(e.held((step - 1) * h), 0.09, 1e-9);
}

TEST(Condition, DeadbandHysteresis) {
  auto c = compile("x > 10 cm deadband 2 cm");
  ASSERT_TRUE(c->ok);
  auto e = evaluator(c->program);
  double v[3] = {0, 0, 0};
  double t = 0;
  auto at = [&](double x) {
    v[0] = x;
    return e.update(v, t += 0.01);
  };
  EXPECT_FALSE(at(0.09));
  EXPECT_FALSE(at(0.10));  // > is strict
  EXPECT_TRUE(at(0.101));
  EXPECT_TRUE(at(0.09));    // inside the deadband: stays true
  EXPECT_TRUE(at(0.0801));
  EXPECT_FALSE(at(0.08));   // leaves at 10 - 2 cm
  EXPECT_FALSE(at(0.095));  // must exceed 10 cm again
  EXPECT_TRUE(at(0.11));

  auto r = compile("x in 1..2 m deadband 0.5 m");
  ASSERT_TRUE(r->ok);
  auto er = evaluator(r->program);
  auto rat = [&](double x) {
    v[0] = x;
    return er.update(v, t += 0.01);
  };
  EXPECT_FALSE(rat(0.7));
  EXPECT_TRUE(rat(1.0));
  EXPECT_TRUE(rat(0.6));   // within 1 - 0.5
  EXPECT_TRUE(rat(2.4));   // within 2 + 0.5
  EXPECT_FALSE(rat(2.6));
  EXPECT_FALSE(rat(2.2));  // out until back inside 1..2
  EXPECT_TRUE(rat(1.9));

  auto lt = compile("x < 0 m deadband 1 m");
  ASSERT_TRUE(lt->ok);
  auto el = evaluator(lt->program);
  auto lat = [&](double x) {
    v[0] = x;
    return el.update(v, t += 0.01);
  };
  EXPECT_TRUE(lat(-0.1));
  EXPECT_TRUE(lat(0.9));
  EXPECT_FALSE(lat(1.0));
}

TEST(Condition, EnterLeaveHysteresis) {
  auto c = compile("enter speed >= 2200 rpm leave speed <= 2000 rpm");
  ASSERT_TRUE(c->ok) << c->session.diags.render_text();
  auto e = evaluator(c->program);
  double v[3] = {0, 0, 0};
  double t = 0;
  auto at = [&](double rpm) {
    v[1] = rpm * 2 * kPi / 60;
    return e.update(v, t += 0.01);
  };
  EXPECT_FALSE(at(2100));
  EXPECT_TRUE(at(2200));
  EXPECT_TRUE(at(2100));
  EXPECT_TRUE(at(2001));
  EXPECT_FALSE(at(2000));
  EXPECT_FALSE(at(2150));
  EXPECT_TRUE(at(2300));
}

TEST(Condition, InvertedHysteresisIsAnError) {
  auto c = compile("enter speed >= 2200 rpm leave speed <= 2300 rpm");
  EXPECT_FALSE(c->ok);
  EXPECT_NE(c->session.diags.render_text().find("error[E034]: inverted hysteresis"), std::string::npos)
      << c->session.diags.render_text();
  auto d = compile("x > 1 m deadband -1 cm");
  EXPECT_FALSE(d->ok);
  EXPECT_NE(d->session.diags.render_text().find("error[E034]"), std::string::npos);
  // Touching strict bounds do not overlap.
  EXPECT_TRUE(compile("enter x > 1 m leave x <= 1 m")->ok);
}

TEST(Condition, NamedConditionsByReferenceAndCycles) {
  auto c = compile("at_marks and level for 1 s", {{"at_marks", "x in 0.1..0.3 m"}, {"level", "abs(roll) < 5 deg"}});
  ASSERT_TRUE(c->ok) << c->session.diags.render_text();
  auto e = evaluator(c->program);
  double v[3] = {0.2, 0, 0.01};
  EXPECT_FALSE(e.update(v, 0.0));
  EXPECT_TRUE(e.update(v, 1.0));
  auto loop = compile("a", {{"a", "b and x > 0 m"}, {"b", "a"}});
  EXPECT_FALSE(loop->ok);
  EXPECT_NE(loop->session.diags.render_text().find("error[E028]: condition 'a' refers to itself"), std::string::npos)
      << loop->session.diags.render_text();
}

TEST(Condition, UnitsAreChecked) {
  auto c = compile("speed > 20 km/h");
  EXPECT_FALSE(c->ok);
  EXPECT_NE(c->session.diags.render_text().find(
                "error[E024]: incompatible units: 'speed' is an angular velocity (rpm), but 20 km/h is a velocity"),
            std::string::npos)
      << c->session.diags.render_text();
  auto bare = compile("x > 3");
  EXPECT_FALSE(bare->ok);
  auto unknown = compile("spead > 3 rpm");
  EXPECT_FALSE(unknown->ok);
  EXPECT_NE(unknown->session.diags.render_text().find("help: did you mean 'speed'?"), std::string::npos);
}

TEST(Condition, IntervalAnalysis) {
  auto tri = [](const std::string& text) {
    auto c = compile(text);
    EXPECT_TRUE(c->ok) << text;
    return analyze_condition(c->program, test_signal);
  };
  EXPECT_EQ(tri("x > 20 m"), Tri::Never);      // x is declared -10..10 m
  EXPECT_EQ(tri("x >= -10 m"), Tri::Always);
  EXPECT_EQ(tri("x in 0..1 m"), Tri::Sometimes);
  EXPECT_EQ(tri("x in 11..12 m"), Tri::Never);
  EXPECT_EQ(tri("abs(roll) >= 50 deg"), Tri::Never);
  EXPECT_EQ(tri("abs(roll) >= 0 deg"), Tri::Always);
  EXPECT_EQ(tri("x > 1 m and x > 20 m"), Tri::Never);
  EXPECT_EQ(tri("x > 1 m or x >= -10 m"), Tri::Always);
  EXPECT_EQ(tri("not x > 20 m"), Tri::Always);
  EXPECT_EQ(tri("x > 20 m for 1 s"), Tri::Never);
  EXPECT_EQ(tri("speed > 3000 rpm deadband 10 rpm"), Tri::Never);
}

TEST(Condition, EvaluationDoesNotAllocate) {
  auto c = compile("(x in 0.1..0.3 m deadband 1 cm and abs(roll) < 5 deg for 1 s) or enter speed >= 2200 rpm leave speed <= 2000 rpm");
  ASSERT_TRUE(c->ok) << c->session.diags.render_text();
  auto e = evaluator(c->program);
  double v[3] = {0.2, 2100, 0.0};
  long before = g_allocations.load();
  bool any = false;
  for (int i = 0; i < 10000; ++i) {
    v[0] = 0.2 + 0.2 * std::sin(i * 0.01);
    any = e.update(v, i * 0.001) || any;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(any);
}

// ---- limits (issue 19): no condition crashes, hangs or exhausts memory

namespace {
// "x > 0 m and x > 1 m or x > 2 m ..." with `terms` operands.
std::string flat_chain(int terms) {
  std::string s;
  s.reserve(static_cast<size_t>(terms) * 16);
  for (int i = 0; i < terms; ++i) {
    if (i) s += i % 3 ? " and " : " or ";
    s += fmt::format("x > {} m", i % 7);
  }
  return s;
}
}  // namespace

TEST(ConditionLimits, LongFlatChainCompilesWithoutDeepRecursion) {
  // The longest chain allowed, and one inside parentheses in another: compiled by a loop over the
  // chain's left spine, so this runs on a small stack too.
  auto c = compile(flat_chain(kMaxTerms));
  ASSERT_TRUE(c->ok) << c->session.diags.render_text().substr(0, 500);
  auto e = evaluator(c->program);
  double v[3] = {10, 0, 0};
  EXPECT_TRUE(e.update(v, 0.0));
  auto nested = compile("x < 0 m or (" + flat_chain(kMaxTerms - 2) + ")");
  ASSERT_TRUE(nested->ok) << nested->session.diags.render_text().substr(0, 500);
}

TEST(ConditionLimits, TooManyTermsIsOneLocatedError) {
  // 100,000 terms: parsing stops at the first term past the limit, with its line and column.
  std::string text = flat_chain(100000);
  Session s;
  int src = s.sources.add("<chain>", text);
  Expr x;
  EXPECT_FALSE(parse_expr(s.sources, src, s.diags, x));
  std::string out = s.diags.render_text();
  EXPECT_EQ(s.diags.error_count(), 1) << out.substr(0, 500);
  EXPECT_NE(out.find(fmt::format("error[E026]: too many terms in one expression, limit {}", kMaxTerms)),
            std::string::npos)
      << out.substr(0, 500);
  // Column of the operand after the 10,000th: 1 + the length of the text before it.
  size_t cut = flat_chain(kMaxTerms).size() + 1;
  cut = text.find_first_not_of(' ', text.find(' ', cut));
  EXPECT_NE(out.find(fmt::format("<chain>:1:{}:", cut + 1)), std::string::npos) << out.substr(0, 300);
}

TEST(ConditionLimits, DeepParenthesesAreLimitedByTheParser) {
  std::string deep = std::string(100000, '(') + "x > 0 m" + std::string(100000, ')');
  Session s;
  int src = s.sources.add("<deep>", deep);
  Expr x;
  EXPECT_FALSE(parse_expr(s.sources, src, s.diags, x));
  EXPECT_NE(s.diags.render_text().find(fmt::format("expression nested too deep, limit {} levels", kMaxNesting)),
            std::string::npos)
      << s.diags.render_text();
}

TEST(ConditionLimits, NamedConditionsAreSharedNotExpanded) {
  // c_i uses c_{i-1} three times: 3^40 comparisons if each use were expanded (the 13 s and
  // std::bad_alloc of issue 19); shared, the program has a few operations per name.
  std::vector<std::pair<std::string, std::string>> named = {{"c0", "x > 1 m"}};
  for (int i = 1; i <= 40; ++i)
    named.emplace_back(fmt::format("c{}", i), fmt::format("c{0} and c{0} or not c{0}", i - 1));
  auto c = compile("c40 and speed > 100 rpm", named);
  ASSERT_TRUE(c->ok) << c->session.diags.render_text();
  EXPECT_LT(c->program.nodes.size(), 200u);
  // c_i = c_{i-1} or not c_{i-1} = true for every i >= 1.
  auto e = evaluator(c->program);
  double v[3] = {0, 20, 0};
  EXPECT_TRUE(e.update(v, 0.0));
}

TEST(ConditionLimits, DepthThroughNamedConditionsIsLimited) {
  std::vector<std::pair<std::string, std::string>> named = {{"c0", "x > 1 m"}};
  for (int i = 1; i <= 400; ++i) named.emplace_back(fmt::format("c{}", i), fmt::format("not c{}", i - 1));
  auto c = compile("c400", named);
  EXPECT_FALSE(c->ok);
  std::string out = c->session.diags.render_text();
  EXPECT_EQ(c->session.diags.error_count(), 1) << out.substr(0, 2000);
  EXPECT_NE(out.find(fmt::format("error[E026]: condition nested too deep, limit {} levels", kMaxConditionDepth)),
            std::string::npos)
      << out.substr(0, 2000);
  // 200 levels of names pass.
  EXPECT_TRUE(compile("c100", named)->ok);
}

TEST(ConditionLimits, SizeIsLimited) {
  // Five named chains of the longest length, 4 operations a term: 200,000 operations.
  std::vector<std::pair<std::string, std::string>> named;
  std::string all;
  for (int i = 0; i < 5; ++i) {
    named.emplace_back(fmt::format("n{}", i), flat_chain(kMaxTerms));
    all += fmt::format("{}n{}", i ? " and " : "", i);
  }
  auto c = compile(all, named);
  EXPECT_FALSE(c->ok);
  std::string out = c->session.diags.render_text();
  EXPECT_EQ(c->session.diags.error_count(), 1) << out.substr(0, 2000);
  EXPECT_NE(out.find(fmt::format("error[E026]: condition too large, limit {} operations", kMaxConditionNodes)),
            std::string::npos)
      << out.substr(0, 2000);
  EXPECT_TRUE(c->program.nodes.empty());
}

// Regions (issue 20): where a condition's signals must lie while it holds, and whether two
// conditions can hold at once -- what hudlint uses to tell which gauges and messages compete.
TEST(ConditionRegion, ExclusiveConditionsAreFound) {
  auto together = [](const std::string& a, const std::string& b) {
    auto ca = compile(a), cb = compile(b);
    EXPECT_TRUE(ca->ok && cb->ok) << a << " / " << b;
    return can_hold_together(ca->program, cb->program, test_signal);
  };
  EXPECT_FALSE(together("x > 0 m", "x < 0 m"));
  EXPECT_TRUE(together("x >= 0 m", "x <= 0 m"));  // both hold at 0 (closed bounds)
  EXPECT_FALSE(together("abs(roll) > 12 deg", "roll in -5..5 deg"));
  EXPECT_TRUE(together("abs(roll) > 12 deg", "roll > 20 deg"));
  EXPECT_FALSE(together("abs(roll) > 12 deg", "roll in 0..10 deg"));
  EXPECT_FALSE(together("x > 1 m and speed < 100 rpm", "x < -1 m"));
  EXPECT_TRUE(together("x > 1 m or speed < 100 rpm", "x < -1 m"));
  EXPECT_FALSE(together("x > 1 m or x < -5 m", "x in -2..0 m"));
  EXPECT_FALSE(together("not (x > 1 m)", "x > 2 m"));
  EXPECT_FALSE(together("x > 5 m for 2 s", "x < 4 m"));
  // A hysteresis remembers: it may still hold below its threshold, so nothing is claimed.
  EXPECT_TRUE(together("x > 5 m deadband 1 m", "x < 4 m"));
  // Outside the declared range (x: -10..10 m) a condition never holds.
  EXPECT_FALSE(together("x > 11 m", "speed > 0 rpm"));
}

TEST(ConditionRegion, ContradictionsAreNeverTrue) {
  auto c = compile("x < 1 m and x > 2 m");
  ASSERT_TRUE(c->ok);
  EXPECT_EQ(analyze_condition(c->program, test_signal), Tri::Never);
  ConditionRegion r = condition_region(c->program, test_signal);
  EXPECT_TRUE(r.never);
  auto d = compile("x in 1..3 m and abs(roll) <= 5 deg");
  ConditionRegion q = condition_region(d->program, test_signal);
  EXPECT_TRUE(q.exact);
  ASSERT_NE(q.find("x"), nullptr);
  EXPECT_EQ(*q.find("x"), (ConditionRegion::Intervals{{1.0, 3.0}}));
  ASSERT_NE(q.find("roll"), nullptr);
  EXPECT_NEAR(q.find("roll")->front().second, 5 * kPi / 180, 1e-15);
}
