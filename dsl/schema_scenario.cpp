// The scenario kind: goal, limits, named conditions, breakdowns and tasks.
//
//   scenario "Move 1.5 t of sand" {
//     goal = sand.moved >= 1500 kg      time_limit = 10 min      fuel.start = 25 %
//     condition at_marks = bucket.height in 0.1..0.3 m deadband 0.02 m
//     breakdown rollover when abs(cabin.roll) >= 20 deg { message = "ROLLOVER" }
//     task lower "Lower the bucket to the marks" {
//       show tach, lift, tilt
//       when at_marks { highlight lift green }
//       done when at_marks and bucket.tilt in -5..5 deg for 1 s
//     }
//   }
// Gauges are named from the HUD the scenario imports; signals from the machine's sensors.
#include <fmt/format.h>

#include <unordered_map>
#include <unordered_set>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

Key with_labels(Key k, std::vector<Label> labels) {
  k.labels = std::move(labels);
  return k;
}

const Section rule_section{
    "when",
    "While the condition holds: show, hide or highlight gauges and show a message.",
    {
        entry("show", {label("gauges", list_of(name()), "gauge names of the HUD")}, "gauges to show").many(),
        entry("hide", {label("gauges", list_of(name()), "gauge names of the HUD")}, "gauges to hide").many(),
        entry("highlight",
              {label("gauge", name(), "a gauge of the HUD"), optional_label("color", colour(), "highlight colour")},
              "highlight a gauge (default green)")
            .many(),
        entry("blink", {label("gauge", name(), "a gauge of the HUD")}, "make a gauge blink").many(),
        prop("message", text(), "a short message shown in the HUD's message area while the condition holds"),
        prop("cue", name(), "a named sound played each time the condition begins to hold"),
    }};

const Section task_section{
    "task",
    "One step of the scenario; tasks run in order.",
    {
        entry("show", {label("gauges", list_of(name()), "gauge names of the HUD")}, "gauges shown during the task").many(),
        entry("hide", {label("gauges", list_of(name()), "gauge names of the HUD")}, "gauges hidden during the task").many(),
        entry("highlight",
              {label("gauge", name(), "a gauge of the HUD"), optional_label("color", colour(), "highlight colour")},
              "highlight a gauge for the whole task")
            .many(),
        block("when", {}, rule_section, "a rule: `when <condition> { ... }`").with_when().many(),
        entry("done", {}, "the task is finished when this holds: `done when <condition>`").with_when(),
        entry("next", {label("task", name(), "the task to go to")},
              "where to go when the task is done: `next <task> when <condition>` (the first that holds; "
              "otherwise the next task in the file)")
            .with_when()
            .many(),
        prop("message", text(), "a message shown in the HUD's message area during the whole task"),
        prop("cue", name(), "a named sound played when the task begins"),
        prop("advances", boolean(), "finishing this task moves the scenario toward its goal").defaults("off"),
        prop("time_limit", number(dims::time).at_least(0.0), "time allowed for this task (0: none)").defaults("0 s"),
    }};

const Section alarm_section{
    "alarm",
    "An alarm: `alarm <name> when <condition> { priority = warning  message = ... }`.",
    {
        prop("priority", one_of({"info", "warning", "danger"}), "the banner's colour and precedence").defaults("warning"),
        prop("message", text(), "banner text").required(),
        prop("detail", text(), "a second, smaller line"),
        prop("image", path(), "an icon (PNG) shown with the banner"),
        prop("latched", boolean(), "stay until acknowledged (alarm_ack), even after the condition clears").defaults("off"),
    }};

const Section score_term_section{
    "penalty",
    "A penalty or bonus: `penalty <name> when <condition> { points = 2  per = occurrence }`.",
    {
        prop("points", number().at_least(0.0), "points per occurrence, per second, or once at the end").required(),
        prop("per", one_of({"occurrence", "second", "end"}),
             "occurrence: each time the condition begins to hold; second: per second it holds; end: once, if "
             "it holds when the run ends")
            .defaults("occurrence"),
        prop("max", number().at_least(0.0), "cap on the term's total points (0: none)").defaults("0"),
    }};

const Section metric_section{
    "metric",
    "A measured term: `metric delivered { signal = sand.moved  points = 1  every = 100 kg }`.",
    {
        prop("signal", signal(), "the signal measured").required(),
        prop("points", any_quantity(), "points per `every` of the measure (negative: a cost)").required(),
        prop("every", any_quantity(), "the amount of the measure that earns `points`, in the signal's unit").required(),
        prop("of", one_of({"value", "increase", "decrease"}),
             "the measure: the signal's value at the end, its increase or its decrease over the run")
            .defaults("value"),
    }};

const Section scoring_section{
    "scoring",
    "The score: an initial score, penalties, bonuses, metrics, and the pass mark.",
    {
        prop("initial", number(), "the score at the start").defaults("0"),
        prop("pass", number(), "the run passes when it reaches the goal with a score >= pass").defaults("0"),
        block("penalty", {label("name", name(), "the penalty's name")}, score_term_section,
              "points lost: `penalty <name> when <condition> { points = ... }`")
            .with_when()
            .many(),
        block("bonus", {label("name", name(), "the bonus's name")}, score_term_section,
              "points won: `bonus <name> when <condition> { points = ... }`")
            .with_when()
            .many(),
        block("metric", {label("name", name(), "the metric's name")}, metric_section,
              "points from a measure at the end of the run")
            .many(),
    }};

const Section breakdown_section{
    "breakdown",
    "A failure that ends the run: `breakdown <name> when <condition> { message = ... }`.",
    {
        prop("message", text(), "banner text (hudlint warns when missing)"),
        prop("detail", text(), "a second, smaller line"),
        prop("image", path(), "an icon (PNG) shown with the banner"),
        prop("ends_run", boolean(),
             "the breakdown ends the run; off: its banner shows while it holds (above every alarm) and the run "
             "goes on")
            .defaults("on"),
    }};

SourcePos pos_of(const Block& b) {
  SourcePos p;
  if (!b.range().valid()) return p;
  const SourceFile& f = b.session().sources.file(b.range().file);
  p.file = f.path;
  f.line_col(b.range().begin, p.line, p.column);
  return p;
}

class ScenarioLowering {
 public:
  ScenarioLowering(Block& root, ScenarioDesc& s) : root_(root), s_(s), session_(root.session()) {}

  void run() {
    s_.name = root_.label_text(0);
    s_.source_file = session_.sources.file(root_.file()).path;
    int index = session_.loaded_of_source(root_.file());
    if (index >= 0) {
      if (int m = session_.import_of(index, Kind::Machine); m >= 0) s_.machine_file = session_.loaded(m).canonical;
      if (int w = session_.import_of(index, Kind::World); w >= 0) s_.world_file = session_.loaded(w).canonical;
      if (int h = session_.import_of(index, Kind::Hud); h >= 0) s_.hud_file = session_.loaded(h).canonical;
    }
    scope_ = scenario_scope(session_);
    // Named conditions first: later conditions may use them by name.
    for (Block c : root_.all("condition")) {
      std::string name = c.label_text(0);
      if (!declared_["condition"].insert(name).second)
        c.error(c.label(0)->range, fmt::format("condition '{}' defined twice", name), "E027");
      if (const Expr* x = c.value()) scope_.add_named(name, x);
    }
    for (Block c : root_.all("condition")) {
      NamedConditionDesc d;
      d.name = c.label_text(0);
      if (const Expr* x = c.value()) compile(*x, d.condition);
      s_.conditions.push_back(std::move(d));
    }
    if (const Expr* goal = root_.expr("goal")) compile(*goal, s_.goal);
    s_.time_limit = root_.number("time_limit");
    s_.fuel_start = root_.number("fuel.start");
    for (Block b : root_.all("breakdown")) {
      BreakdownDesc d;
      d.name = b.label_text(0);
      if (const Expr* w = b.when()) compile(*w, d.when);
      d.message = b.text("message");
      d.detail = b.text("detail");
      d.image = b.path("image");
      d.ends_run = b.boolean("ends_run");
      d.pos = pos_of(b);
      unique(d.name, b, "breakdown");
      s_.breakdowns.push_back(std::move(d));
    }
    for (Block a : root_.all("alarm")) {
      AlarmDesc d;
      d.name = a.label_text(0);
      if (const Expr* w = a.when()) compile(*w, d.when);
      const std::string p = a.text("priority");
      d.priority = p == "danger" ? AlarmPriority::danger : p == "info" ? AlarmPriority::info : AlarmPriority::warning;
      d.message = a.text("message");
      d.detail = a.text("detail");
      d.image = a.path("image");
      d.latched = a.boolean("latched");
      d.pos = pos_of(a);
      unique(d.name, a, "alarm");
      s_.alarms.push_back(std::move(d));
    }
    if (Block sc = root_.child("scoring"); sc.present()) scoring(sc);
    for (Block t : root_.all("task")) task_names_.push_back(t.label_text(0));
    for (Block t : root_.all("task")) s_.tasks.push_back(task(t));

    if (root_.has("repeat_from")) {
      std::string from = root_.text("repeat_from");
      for (size_t i = 0; i < s_.tasks.size(); ++i)
        if (s_.tasks[i].name == from) s_.repeat_from = static_cast<int>(i);
      if (s_.repeat_from < 0) {
        std::vector<std::string_view> names;
        for (const auto& t : s_.tasks) names.push_back(t.name);
        const Expr* x = root_.expr("repeat_from");
        Diagnostic& d = root_.error(x ? x->range : root_.where("repeat_from"), fmt::format("no task named '{}'", from), "E022");
        auto near = nearest(from, names);
        if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
      }
    }
  }

 private:
  template <class T>
  void unique(const std::vector<T>& list, const std::string& name, const Block& b, const char* what) {
    for (const auto& x : list)
      if (x.name == name) b.error(b.label(0)->range, fmt::format("{} '{}' defined twice", what, name), "E027");
  }
  // The same for the scenario's own lists (breakdowns, alarms, tasks), which may be long: by hash.
  void unique(const std::string& name, const Block& b, const char* what) {
    if (!declared_[what].insert(name).second)
      b.error(b.label(0)->range, fmt::format("{} '{}' defined twice", what, name), "E027");
  }
  std::unordered_map<std::string, std::unordered_set<std::string>> declared_;  // names by kind

  void compile(const Expr& x, ConditionProgram& out) { compile_condition(x, scope_, session_.diags, out); }

  // The built-in scenario signals and the world's places join the machine's sensors.
  static ConditionScope scenario_scope(const Session& session) {
    ConditionScope scope = session.condition_scope();
    auto sensors = scope.signal;
    if (sensors)  // without a catalogue every name is accepted
      scope.signal = [sensors](std::string_view name) {
      for (const auto& b : scenario_signals())
        if (b.name == name) {
          SignalInfo info;
          info.known = true;
          info.dim = b.dim;
          info.lo = b.lo;
          info.hi = b.hi;
          info.unit = b.unit;
          return info;
        }
      return sensors(name);
    };
    if (!scope.signal_names.empty())
      for (const auto& b : scenario_signals()) scope.signal_names.push_back(b.name);
    if (session.world) {
      for (const auto& z : session.world->zones) scope.places.push_back({z.name, "zone"});
      for (const auto& p : session.world->sand.piles) scope.places.push_back({p.name, "pile"});
    }
    return scope;
  }

  void scoring(Block& sc) {
    ScoringDesc& d = s_.scoring;
    d.present = true;
    d.initial = sc.number("initial");
    d.pass = sc.number("pass");
    for (const char* kind : {"penalty", "bonus"})
      for (Block b : sc.all(kind)) {
        ScoreTermDesc t;
        t.kind = std::string_view(kind) == "penalty" ? ScoreTermDesc::Kind::penalty : ScoreTermDesc::Kind::bonus;
        t.name = b.label_text(0);
        if (const Expr* w = b.when()) compile(*w, t.when);
        t.points = b.number("points");
        const std::string per = b.text("per");
        t.per = per == "second" ? ScoreTermDesc::Per::second
                : per == "end"  ? ScoreTermDesc::Per::end
                                : ScoreTermDesc::Per::occurrence;
        t.max = b.number("max");
        t.pos = pos_of(b);
        unique(d.terms, t.name, b, "score term");
        d.terms.push_back(std::move(t));
      }
    for (Block b : sc.all("metric")) {
      ScoreTermDesc t;
      t.kind = ScoreTermDesc::Kind::metric;
      t.name = b.label_text(0);
      t.signal = b.text("signal");
      t.points = b.number("points");
      t.every = b.number("every");
      const Expr* every = b.expr("every");
      if (every) t.every_text = every->has_unit ? fmt::format("{} {}", every->written, every->text) : fmt::format("{}", every->written);
      const std::string of = b.text("of");
      t.of = of == "increase" ? ScoreTermDesc::Of::increase
             : of == "decrease" ? ScoreTermDesc::Of::decrease
                                : ScoreTermDesc::Of::value;
      t.pos = pos_of(b);
      metric_units(b, t);
      unique(d.terms, t.name, b, "score term");
      d.terms.push_back(std::move(t));
    }
  }

  // A metric's `every` must have the dimension of its signal, and must not be zero.
  void metric_units(const Block& b, const ScoreTermDesc& t) {
    const Expr* every = b.expr("every");
    const Expr* sig = b.expr("signal");
    if (!every || !sig) return;
    SignalInfo info = scope_.signal ? scope_.signal(t.signal) : SignalInfo{};
    if (scope_.signal && !info.known) {
      Diagnostic& d = session_.diags.error("E023", sig->range, fmt::format("unknown signal '{}'", t.signal));
      suggest(d, t.signal, scope_.signal_names, "signals");
      return;
    }
    if (info.known && every->kind == ExprKind::Number && (every->has_unit || !info.dim.dimensionless()) &&
        every->dim != info.dim) {
      session_.diags
          .error("E024", every->range,
                 fmt::format("incompatible units: '{}' is {}, but every = {} is {}", t.signal,
                             info.dim.dimensionless() ? "dimensionless" : info.dim.name(), t.every_text,
                             every->dim.dimensionless() ? "dimensionless" : every->dim.name()))
          .help(fmt::format("write the amount in the signal's unit, e.g. `every = 1 {}`",
                            info.unit.empty() ? info.dim.si_unit() : info.unit));
      return;
    }
    if (t.every == 0.0) session_.diags.error("E025", every->range, "a metric's `every` cannot be zero");
  }

  // Checks a gauge name against the HUD the scenario imports.
  void gauge(const Expr* x) {
    if (!x || !session_.hud) return;
    if (session_.hud->find(x->text)) return;
    std::vector<std::string_view> names;
    for (const auto& g : session_.hud->gauges) names.push_back(g.name);
    Diagnostic& d = session_.diags.error("E032", x->range, fmt::format("the HUD has no gauge '{}'", x->text));
    auto near = nearest(x->text, names);
    if (!near.empty()) d.help(fmt::format("did you mean '{}'?", near));
    std::string list;
    for (auto n : names) list += (list.empty() ? "" : ", ") + std::string(n);
    d.note(fmt::format("gauges of {}: {}", session_.hud->source_file.empty() ? "the HUD" : session_.hud->source_file, list));
  }

  void gauges(const std::vector<Block>& entries, std::vector<std::string>& out) {
    for (const Block& e : entries)
      for (size_t i = 0; i < e.label_count(); ++i) {
        gauge(e.label(i));
        out.push_back(e.label_text(i));
      }
  }

  void highlights(const Block& owner, std::vector<HighlightDesc>& out) {
    for (Block h : owner.all("highlight")) {
      HighlightDesc d;
      d.gauge = h.label_text(0);
      gauge(h.label(0));
      if (const Expr* c = h.label(1)) d.rgb = colour_value(*c);
      out.push_back(d);
    }
  }

  TaskDesc task(Block& t) {
    TaskDesc d;
    d.name = t.label_text(0);
    d.title = t.label_count() > 1 ? t.label_text(1) : d.name;
    d.pos = pos_of(t);
    unique(d.name, t, "task");
    gauges(t.all("show"), d.show);
    gauges(t.all("hide"), d.hide);
    highlights(t, d.highlight);
    for (Block r : t.all("when")) {
      RuleDesc rule;
      if (const Expr* w = r.when()) compile(*w, rule.when);
      gauges(r.all("show"), rule.show);
      gauges(r.all("hide"), rule.hide);
      highlights(r, rule.highlight);
      for (Block b : r.all("blink")) {
        HighlightDesc h;
        h.gauge = b.label_text(0);
        h.blink = true;
        gauge(b.label(0));
        rule.highlight.push_back(h);
      }
      rule.message = r.text("message");
      rule.cue = r.text("cue");
      rule.pos = pos_of(r);
      d.rules.push_back(std::move(rule));
    }
    for (Block n : t.all("next")) {
      NextDesc x;
      x.task = n.label_text(0);
      if (const Expr* w = n.when()) compile(*w, x.when);
      x.pos = pos_of(n);
      for (size_t i = 0; i < task_names_.size(); ++i)
        if (task_names_[i] == x.task && x.index < 0) x.index = static_cast<int>(i);
      if (x.index < 0) {
        std::vector<std::string_view> names(task_names_.begin(), task_names_.end());
        Diagnostic& e = n.error(n.label(0) ? n.label(0)->range : n.range(), fmt::format("no task named '{}'", x.task), "E022");
        auto near = nearest(x.task, names);
        if (!near.empty()) e.help(fmt::format("did you mean '{}'?", near));
      }
      d.next.push_back(std::move(x));
    }
    d.message = t.text("message");
    d.cue = t.text("cue");
    Block done = t.child("done");
    if (const Expr* w = done.when()) compile(*w, d.done);
    d.advances_goal = t.boolean("advances");
    d.time_limit = t.number("time_limit");
    return d;
  }

  Block& root_;
  ScenarioDesc& s_;
  Session& session_;
  ConditionScope scope_;
  std::vector<std::string> task_names_;  // every task, in file order (for `next`)
};

void lower_scenario(Block& root, ScenarioDesc& s) { ScenarioLowering(root, s).run(); }

constexpr double kHuge = 1e300;

const bool registered = register_schema<ScenarioDesc>(
    "scenario", "The scenario: goal, limits, conditions, breakdowns, tasks.",
    {
        prop("goal", condition(), "the scenario is won when this holds").required(),
        prop("time_limit", number(dims::time).at_least(0.0), "time allowed (0: none)").defaults("0 s"),
        prop("fuel.start", number().between(0.0, 1.0), "fuel in the tank at the start (%)").defaults("100 %"),
        prop("repeat_from", name(), "after the last task, start again at this task until the goal holds"),
        with_labels(prop("condition", condition(), "a named condition, usable by name in later conditions"),
                    {label("name", name(), "the condition's name")})
            .many(),
        block("alarm", {label("name", name(), "the alarm's name")}, alarm_section,
              "an alarm in the HUD's banner slot: `alarm <name> when <condition> { ... }`")
            .with_when()
            .many(),
        block("scoring", {}, scoring_section, "the score: initial, penalties, bonuses, metrics, pass mark"),
        block("breakdown", {label("name", name(), "the breakdown's name")}, breakdown_section,
              "a failure: `breakdown <name> when <condition> { ... }`")
            .with_when()
            .many(),
        block("task", {label("name", name(), "the task's name"), optional_label("title", text(), "instruction shown")},
              task_section, "a task; tasks run in order")
            .many(),
    },
    &lower_scenario);

}  // namespace

std::span<const ScenarioSignal> scenario_signals() {
  static const ScenarioSignal table[] = {
      {"time", dims::time, 0.0, kHuge, "s", "the scenario clock: time since the run began"},
      {"task.time", dims::time, 0.0, kHuge, "s", "time since the current task began"},
      {"task.index", dims::none, 0.0, kHuge, "1", "index of the current task in the file (0 = first)"},
      {"score", dims::none, -kHuge, kHuge, "1", "the score so far"},
      {"cycles", dims::none, 0.0, kHuge, "1", "times the task list has started again (repeat_from)"},
  };
  return table;
}

}  // namespace hudsim::dsl
