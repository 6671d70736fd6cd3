// hudlint checks of what a scenario does to its HUD, task by task:
//   W108 gauges a task shows together that overlap (the HUD's own check skips gauges hidden at the
//        start: only a task tells which of them are visible together)
//   W119 two rules of a task whose messages can hold at once (only the first holding rule's shows)
//   W120 a highlight (or blink) of a gauge that is hidden in that task, or never drawn while the
//        rule holds (its own `when`, a brake sign's threshold)
//   W121 a task that both shows and hides one gauge
//   W123 a breakdown and the HUD banner meant for it (same name, or the same text) that disagree
// Whether two conditions can hold together is decided by dsl/dsl_condition.h's regions over the
// signals' declared ranges (sound: a pair is left alone only when it provably cannot).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "dsl/dsl_lint.h"
#include "dsl/lint_hud.h"

namespace hudsim::dsl {
namespace {

SourceRange at(const Session& s, const SourcePos& pos) { return s.range_at(pos.file, pos.line, pos.column); }

struct Checker {
  LintContext& c;
  const ScenarioDesc& s;
  const HudLayout& hud;
  std::function<SignalInfo(std::string_view)> signal;
  std::set<std::pair<std::string, std::string>> reported_overlaps;

  bool contains(const std::vector<std::string>& v, const std::string& x) const {
    return std::find(v.begin(), v.end(), x) != v.end();
  }
  // Visible for the whole task: shown at the start or by the task, and not hidden by it.
  bool visible_in_task(const GaugeDesc& g, const TaskDesc& t) const {
    if (contains(t.hide, g.name)) return false;
    return g.visible || contains(t.show, g.name);
  }

  // What a task shows, each with the rule condition that shows it (nullptr: the whole task).
  struct Shown {
    const GaugeDesc* g;
    const ConditionProgram* rule;
  };
  std::vector<Shown> shown_in(const TaskDesc& t) const {
    std::vector<Shown> out;
    for (const auto& g : hud.gauges)
      if (visible_in_task(g, t)) out.push_back({&g, nullptr});
    for (const auto& r : t.rules)
      for (const auto& name : r.show)
        if (const GaugeDesc* g = hud.find(name); g && !visible_in_task(*g, t)) out.push_back({g, &r.when});
    return out;
  }

  void overlaps(const TaskDesc& t) {
    const double aspect = hud.viewing.reference_aspect;
    HudLintLimits limits;
    std::vector<Shown> v = shown_in(t);
    for (size_t i = 0; i < v.size(); ++i)
      for (size_t j = i + 1; j < v.size(); ++j) {
        const GaugeDesc &a = *v[i].g, &b = *v[j].g;
        if (a.visible && b.visible) continue;  // the HUD's own lint checked this pair
        if (a.kind() == GaugeKind::banner && b.kind() == GaugeKind::banner) continue;  // they queue
        if (reported_overlaps.count({a.name, b.name})) continue;
        ConditionProgram sa, sb;
        std::vector<const ConditionProgram*> all = drawn_when(a, sa), wb = drawn_when(b, sb);
        all.insert(all.end(), wb.begin(), wb.end());
        if (v[i].rule) all.push_back(v[i].rule);
        if (v[j].rule) all.push_back(v[j].rule);
        if (!can_hold_together(all, signal)) continue;
        std::string m = overlap_message(a, b, aspect, limits);
        if (m.empty()) continue;
        reported_overlaps.insert({a.name, b.name});
        c.session.diags.warning("W108", at(c.session, t.pos), fmt::format("in task '{}', {}", t.name, m))
            .note(fmt::format("the task shows both{}", v[i].rule || v[j].rule ? " (by its rules)" : ""));
      }
  }

  void show_and_hide(const TaskDesc& t) {
    for (const auto& name : t.show)
      if (contains(t.hide, name))
        c.session.diags.warning("W121", at(c.session, t.pos),
                                fmt::format("task '{}' both shows and hides gauge '{}'", t.name, name))
            .note("hiding wins: the gauge stays hidden for the whole task")
            .help("keep one of `show` and `hide`");
    for (const auto& r : t.rules)
      for (const auto& name : r.show)
        if (contains(r.hide, name))
          c.session.diags.warning("W121", at(c.session, r.pos),
                                  fmt::format("a rule of task '{}' both shows and hides gauge '{}'", t.name, name))
              .help("keep one of `show` and `hide`");
  }

  void highlight(const TaskDesc& t, const HighlightDesc& h, const ConditionProgram* rule, const SourcePos& pos) {
    const GaugeDesc* g = hud.find(h.gauge);
    if (!g) return;  // E032 elsewhere
    const char* verb = h.blink ? "blinks" : "highlights";
    const std::string who = rule ? fmt::format("a rule of task '{}'", t.name) : fmt::format("task '{}'", t.name);
    bool shown_by_rule = false;
    if (rule)
      for (const auto& r : t.rules)
        if (&r.when == rule) shown_by_rule = contains(r.show, g->name);
    if (!visible_in_task(*g, t) && !shown_by_rule) {
      c.session.diags.warning("W120", at(c.session, pos),
                              fmt::format("{} {} gauge '{}', which is hidden in that task", who, verb, g->name))
          .help(fmt::format("show it too (`show {}`) or highlight a gauge the trainee sees", g->name));
      return;
    }
    ConditionProgram scratch;
    std::vector<const ConditionProgram*> all = drawn_when(*g, scratch);
    if (all.empty()) return;
    if (rule) all.push_back(rule);
    if (can_hold_together(all, signal)) return;
    std::string drawn;
    for (const ConditionProgram* p : drawn_when(*g, scratch)) drawn += (drawn.empty() ? "" : " and ") + p->text;
    Diagnostic& d = c.session.diags.warning(
        "W120", at(c.session, pos),
        fmt::format("{} {} gauge '{}' only while it is not drawn", who, verb, g->name));
    d.note(fmt::format("'{}' is drawn only while {}", g->name, drawn));
    if (rule) d.note(fmt::format("the rule holds while {}", rule->text));
  }

  void messages(const TaskDesc& t) {
    for (size_t i = 0; i < t.rules.size(); ++i)
      for (size_t j = i + 1; j < t.rules.size(); ++j) {
        const RuleDesc &a = t.rules[i], &b = t.rules[j];
        if (a.message.empty() || b.message.empty() || a.message == b.message) continue;
        if (!can_hold_together(a.when, b.when, signal)) continue;
        c.session.diags
            .warning("W119", at(c.session, b.pos),
                     fmt::format("in task '{}', the messages \"{}\" and \"{}\" can hold at once", t.name, a.message,
                                 b.message))
            .note(fmt::format("the first holding rule's message is shown: \"{}\" hides \"{}\" while both hold",
                              a.message, b.message))
            .help("make the conditions exclude each other, or merge the messages into one rule");
      }
  }

  // The banner meant for a breakdown: a banner gauge named like it, or with its text.
  const GaugeDesc* banner_for(const BreakdownDesc& b) const {
    auto lower = [](std::string x) {
      for (auto& ch : x) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      return x;
    };
    for (const auto& g : hud.gauges) {
      const auto* d = std::get_if<BannerDesc>(&g.body);
      if (!d || g.shown_when.empty()) continue;
      if (g.name == b.name || (!b.message.empty() && lower(d->text) == lower(b.message))) return &g;
    }
    return nullptr;
  }

  static bool same_region(const ConditionRegion& a, const ConditionRegion& b) {
    if (a.signals.size() != b.signals.size()) return false;
    for (const auto& [name, v] : a.signals) {
      const ConditionRegion::Intervals* w = b.find(name);
      if (!w || w->size() != v.size()) return false;
      for (size_t k = 0; k < v.size(); ++k) {
        auto close = [](double x, double y) {
          return x == y || std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
        };
        if (!close(v[k].first, (*w)[k].first) || !close(v[k].second, (*w)[k].second)) return false;
      }
    }
    return true;
  }

  void breakdown_banners() {
    for (const auto& b : s.breakdowns) {
      const GaugeDesc* g = banner_for(b);
      if (!g || b.when.empty()) continue;
      ConditionRegion rb = condition_region(b.when, signal), rg = condition_region(g->shown_when, signal);
      bool disagree = !can_hold_together(b.when, g->shown_when, signal) ||
                      (rb.exact && rg.exact && !same_region(rb, rg));
      if (!disagree) continue;
      c.session.diags
          .warning("W123", at(c.session, b.pos),
                   fmt::format("breakdown '{}' and the HUD banner '{}' meant for it disagree", b.name, g->name))
          .note(fmt::format("the breakdown happens when {}", b.when.text))
          .note(fmt::format("the banner shows when {}", g->shown_when.text), c.session.range_at(g->file, g->line, g->column))
          .help("write the same condition in both (or drop the banner: the breakdown shows its own message in the "
                "banner slot)");
    }
  }

  void run() {
    for (const auto& t : s.tasks) {
      overlaps(t);
      show_and_hide(t);
      for (const auto& h : t.highlight) highlight(t, h, nullptr, t.pos);
      for (const auto& r : t.rules)
        for (const auto& h : r.highlight) highlight(t, h, &r.when, r.pos);
      messages(t);
    }
    breakdown_banners();
  }
};

void lint_scenario_hud(LintContext& c) {
  if (c.tree.scenario_file != c.root || c.tree.hud_file < 0) return;
  Checker k{c, c.tree.scenario, c.tree.hud, [&c](std::string_view n) { return c.signal(n); }, {}};
  k.run();
}

const bool registered = register_lint("scenario_hud", &lint_scenario_hud);

}  // namespace
}  // namespace hudsim::dsl
