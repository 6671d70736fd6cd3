// hudlint checks of scenarios: conditions never or always true over the signals' declared ranges
// (interval arithmetic), tasks that cannot finish or cannot be reached, a goal no task advances,
// breakdowns without a message.
#include <fmt/format.h>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {
namespace {

SourceRange where(const ConditionProgram& p) { return {p.source, p.begin, p.end}; }

SourceRange at(const Session& s, const SourcePos& pos) { return s.range_at(pos.file, pos.line, pos.column); }

// Reports W101/W102 for a condition; returns its analysis.
Tri check_condition(LintContext& c, const ConditionProgram& p, std::string_view role) {
  if (p.empty()) return Tri::Sometimes;
  Tri t = analyze_condition(p, [&](std::string_view n) { return c.signal(n); });
  auto ranges = [&] {
    std::string out;
    for (const auto& name : p.signals) {
      SignalInfo s = c.signal(name);
      if (!s.known) continue;
      auto u = parse_unit(s.unit);
      double f = u ? u->factor : 1.0, o = u ? u->offset : 0.0;
      out += fmt::format("{}'{}' is declared {:.6g}..{:.6g}{}", out.empty() ? "" : ", ", name, (s.lo - o) / f, (s.hi - o) / f,
                         s.unit.empty() ? "" : " " + s.unit);
    }
    return out;
  };
  if (t == Tri::Never)
    c.session.diags.warning("W101", where(p), fmt::format("{} is never true over the signals' declared ranges", role))
        .note(ranges());
  if (t == Tri::Always)
    c.session.diags.warning("W102", where(p), fmt::format("{} is always true over the signals' declared ranges", role))
        .note(ranges());
  return t;
}

void lint_scenario(LintContext& c) {
  if (c.tree.scenario_file != c.root) return;
  const ScenarioDesc& s = c.tree.scenario;
  for (const auto& n : s.conditions) check_condition(c, n.condition, fmt::format("condition '{}'", n.name));
  Tri goal = check_condition(c, s.goal, "the goal");
  (void)goal;
  for (const auto& b : s.breakdowns) {
    check_condition(c, b.when, fmt::format("the condition of breakdown '{}'", b.name));
    if (b.message.empty())
      c.session.diags.warning("W106", at(c.session, b.pos), fmt::format("breakdown '{}' has no message", b.name))
          .help("add `message = \"...\"`: the trainee must be told what happened");
  }
  // Tasks run in order: a task that can never finish makes every later task unreachable.
  const TaskDesc* blocker = nullptr;
  bool advanced = false;
  for (const auto& t : s.tasks) {
    if (blocker) {
      c.session.diags.warning("W103", at(c.session, t.pos), fmt::format("task '{}' is unreachable", t.name))
          .note(fmt::format("task '{}' before it can never finish", blocker->name));
      continue;
    }
    for (const auto& r : t.rules) check_condition(c, r.when, fmt::format("a rule of task '{}'", t.name));
    Tri done = check_condition(c, t.done, fmt::format("the done condition of task '{}'", t.name));
    if (t.done.empty() || done == Tri::Never) {
      c.session.diags.warning("W104", at(c.session, t.pos), fmt::format("task '{}' can never finish", t.name))
          .help(t.done.empty() ? "add `done when <condition>`" : "its done condition is never true");
      blocker = &t;
    }
    // A task advances the goal when it says so or when its done condition reads a goal signal.
    bool reads_goal = false;
    for (const auto& sig : t.done.signals)
      for (const auto& g : s.goal.signals) reads_goal = reads_goal || sig == g;
    advanced = advanced || t.advances_goal || reads_goal;
  }
  if (!s.goal.empty() && !advanced)
    c.session.diags.warning("W105", where(s.goal), "no task advances the goal")
        .help("mark the task that moves toward the goal with `advances = on`, or finish a task on a goal signal");
}

const bool registered = register_lint("scenario", &lint_scenario);

}  // namespace
}  // namespace hudsim::dsl
