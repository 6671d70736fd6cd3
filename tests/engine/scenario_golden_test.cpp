// Golden scenario traces: the scenario runtime's documented semantics (dsl/REFERENCE.md, "The
// scenario at run time"), one question per case, each pinned by a readable trace compared
// byte-for-byte with a checked-in file.
//
// A case is three files in tests/engine/scenario_golden/:
//   NNN_name.scenario  a scenario in the content language (the real tractor and sand yard imported,
//                      and golden.hud, whose lift, tilt and load gauges start hidden); its opening
//                      comment says what the case pins and why the expected trace is right;
//   NNN_name.signals   the scripted timeline: one entry a line, `#` starts a comment,
//                        <t> <sensor> = <value> [unit]   sets a sensor on the bus (converted to SI)
//                        <t> ack                         presses alarm_ack (one step)
//                        <t> end                         the last update of the run
//                      t in seconds; an entry applies from the update at time t on (entries at
//                      0 s from the first update, at 0.01 s);
//   NNN_name.out       the expected trace.
//
// The run: a signal bus with every sensor of the machine (all 0 until the timeline sets them), the
// runtime updated at 100 Hz (update k at t = (k + 1) * 10 ms, as in a run of the engine), until the
// run ends or the timeline's `end`. The trace has one block per update in which something happened
// or changed: the timeline's inputs, the runtime's events, then each part of the state that differs
// from the previous block (the first block has all of them): task, visible gauges, highlights,
// blinking gauges, the message area (title / message), the alarms that are on, the banner (text /
// detail, priority, blinking), the score, the outcome.
//
// Only HUDSIM_UPDATE_GOLDENS=1 rewrites the .out files (the test then reports itself skipped, never
// passed); any other value, 0 included, compares. A rewritten .out must be checked by hand against
// the reference before it is committed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "dsl/dsl.h"
#include "dsl/dsl_units.h"
#include "engine/engine_controls.h"
#include "engine/engine_scenario.h"

namespace fs = std::filesystem;

namespace hudsim::engine {
namespace {

constexpr double kStep = 0.01;  // s: the runtime's 100 Hz

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool updating_goldens() {
  const char* v = std::getenv("HUDSIM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

// ---- the timeline -------------------------------------------------------------------------------

struct Entry {
  enum class Kind { kSet, kAck, kEnd } kind = Kind::kSet;
  double t = 0.0;
  std::string signal;  // kSet
  double value = 0.0;  // kSet, SI
  std::string text;    // as written, for the trace ("bucket.height = 1.5 m")
};

// Parses a .signals file against the machine's sensors; problems go to *errors (file:line: ...).
std::vector<Entry> parse_timeline(const std::string& text, const std::string& file,
                                  const std::vector<dsl::SensorDesc>& sensors, std::string* errors) {
  std::vector<Entry> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  double last_t = 0.0;
  auto fail = [&](const std::string& why) { *errors += fmt::format("{}:{}: {}\n", file, n, why); };
  while (std::getline(in, line)) {
    ++n;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string time_word, what;
    if (!(words >> time_word)) continue;  // blank or comment only
    Entry e;
    char* end = nullptr;
    e.t = std::strtod(time_word.c_str(), &end);
    if (end == time_word.c_str() || *end != '\0' || !(e.t >= 0.0)) {
      fail("expected a time in seconds, got '" + time_word + "'");
      continue;
    }
    if (std::abs(e.t / kStep - std::round(e.t / kStep)) > 1e-6) {
      fail(fmt::format("time {} s is not on the 10 ms update grid", time_word));
      continue;
    }
    if (e.t < last_t) fail("times must not decrease");
    last_t = e.t;
    if (!(words >> what)) {
      fail("expected `<sensor> = <value> [unit]`, `ack` or `end` after the time");
      continue;
    }
    std::string rest;
    std::getline(words, rest);
    rest.erase(0, rest.find_first_not_of(" \t"));
    rest.erase(rest.find_last_not_of(" \t\r") + 1);
    if (what == "ack" || what == "end") {
      if (!rest.empty()) fail("nothing may follow `" + what + "`");
      e.kind = what == "ack" ? Entry::Kind::kAck : Entry::Kind::kEnd;
      e.text = what;
      out.push_back(e);
      continue;
    }
    const dsl::SensorDesc* sensor = nullptr;
    for (const auto& s : sensors)
      if (s.name == what) sensor = &s;
    if (!sensor) {
      fail("'" + what + "' is not a sensor of the machine");
      continue;
    }
    std::istringstream value_words(rest);
    std::string eq, number;
    if (!(value_words >> eq >> number) || eq != "=") {
      fail("expected `" + what + " = <value> [unit]`");
      continue;
    }
    const double v = std::strtod(number.c_str(), &end);
    if (end == number.c_str() || *end != '\0') {
      fail("malformed number '" + number + "'");
      continue;
    }
    std::string unit_text;
    std::getline(value_words, unit_text);
    unit_text.erase(0, unit_text.find_first_not_of(" \t"));
    dsl::Unit unit;
    if (!unit_text.empty()) {
      auto u = dsl::parse_unit(unit_text);
      if (!u) {
        fail("unknown unit '" + unit_text + "'");
        continue;
      }
      unit = *u;
    }
    if (!(unit.dim == sensor->dim)) {
      fail(fmt::format("{} is a {} ({}), the value is a {}", what, sensor->dim.name(), sensor->dim.si_unit(),
                       unit.dim.name()));
      continue;
    }
    e.signal = what;
    e.value = v * unit.factor;
    e.text = what + " = " + number + (unit_text.empty() ? "" : " " + unit_text);
    out.push_back(e);
  }
  if (out.empty() || out.back().kind != Entry::Kind::kEnd) *errors += file + ": the timeline must finish with `<t> end`\n";
  return out;
}

// ---- the state the trace shows ------------------------------------------------------------------

struct State {
  std::string task, visible, highlight, blink, message, alarms, banner, score, outcome;
  static constexpr int kParts = 9;
  const std::string& part(int i) const {
    const std::string* p[kParts] = {&task, &visible, &highlight, &blink, &message, &alarms, &banner, &score, &outcome};
    return *p[i];
  }
  static const char* label(int i) {
    static const char* l[kParts] = {"task", "visible", "highlight", "blink", "message", "alarms", "banner", "score", "outcome"};
    return l[i];
  }
};

std::string join(const std::vector<std::string>& items) {
  if (items.empty()) return "-";
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string quoted_or_dash(const std::string& s) { return s.empty() ? "-" : "\"" + s + "\""; }

const char* priority_name(dsl::AlarmPriority p) {
  switch (p) {
    case dsl::AlarmPriority::info: return "info";
    case dsl::AlarmPriority::warning: return "warning";
    case dsl::AlarmPriority::danger: return "danger";
  }
  return "?";
}

State capture(const ScenarioRuntime& rt, const dsl::ContentTree& tree) {
  const dsl::ScenarioDesc& sc = tree.scenario;
  const auto& gauges = tree.hud.gauges;
  State s;
  if (rt.task() >= 0) {
    const dsl::TaskDesc& t = sc.tasks[static_cast<std::size_t>(rt.task())];
    s.task = fmt::format("{} \"{}\", cycle {}", t.name, t.title, rt.cycles());
  } else {
    s.task = "-";
  }
  std::vector<std::string> visible, highlight, blink;
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    if (rt.visible()[i]) visible.push_back(gauges[i].name);
    if (const std::uint32_t rgb = rt.highlight_rgb()[i]) highlight.push_back(fmt::format("{} #{:06x}", gauges[i].name, rgb & 0xffffffu));
    if (rt.blinking()[i]) blink.push_back(gauges[i].name);
  }
  s.visible = join(visible);
  s.highlight = join(highlight);
  s.blink = join(blink);
  s.message = quoted_or_dash(rt.title()) + " / " + quoted_or_dash(rt.message());
  std::vector<std::string> alarms;
  for (std::size_t i = 0; i < sc.alarms.size(); ++i)
    if (rt.alarm_on(i)) alarms.push_back(sc.alarms[i].name + (rt.alarm_acknowledged(i) ? " (acknowledged)" : " (unacknowledged)"));
  s.alarms = join(alarms);
  const BannerState& b = rt.banner();
  s.banner = b.active ? fmt::format("\"{}\"{} {}{}", *b.text, b.detail->empty() ? "" : " / \"" + *b.detail + "\"",
                                    priority_name(b.priority), b.blink ? ", blinking" : "")
                       : "-";
  s.score = sc.scoring.present ? fmt::format("{:.2f}", rt.score()) : "-";
  s.outcome = std::string(outcome_name(rt.outcome()));
  if (rt.breakdown() >= 0) s.outcome += " (" + sc.breakdowns[static_cast<std::size_t>(rt.breakdown())].name + ")";
  return s;
}

std::string describe(const ScenarioEvent& e, const ScenarioRuntime& rt, const dsl::ScenarioDesc& sc) {
  auto task = [&](int i) { return sc.tasks[static_cast<std::size_t>(i)].name; };
  auto alarm = [&](int i) { return sc.alarms[static_cast<std::size_t>(i)].name; };
  switch (e.kind) {
    case ScenarioEvent::Kind::kTaskStart: return "task " + task(e.index) + " starts";
    case ScenarioEvent::Kind::kTaskDone: return "task " + task(e.index) + " done";
    case ScenarioEvent::Kind::kCue: return "cue " + rt.cue_names()[static_cast<std::size_t>(e.index)];
    case ScenarioEvent::Kind::kAlarmOn: return "alarm " + alarm(e.index) + " on";
    case ScenarioEvent::Kind::kAlarmAck: return "alarm " + alarm(e.index) + " acknowledged";
    case ScenarioEvent::Kind::kAlarmOff: return "alarm " + alarm(e.index) + " off";
    case ScenarioEvent::Kind::kEnd: return "end: " + std::string(outcome_name(static_cast<Outcome>(e.index)));
  }
  return "?";
}

// ---- a case ------------------------------------------------------------------------------------

// Runs one case; returns its trace, or the reason it could not run (starting with "error: ").
std::string run_case(const fs::path& scenario_file) {
  dsl::Session session;
  dsl::ContentTree tree;
  if (!dsl::load_scenario(session, scenario_file.string(), tree)) return "error: " + session.diags.render_text();
  fs::path signals_file = scenario_file;
  signals_file.replace_extension(".signals");
  if (!fs::exists(signals_file)) return "error: no " + signals_file.string();
  std::string errors;
  const std::vector<Entry> timeline =
      parse_timeline(slurp(signals_file), signals_file.filename().string(), tree.machine.sensors.sensors, &errors);
  if (!errors.empty()) return "error: " + errors;

  SignalBus bus;
  for (const auto& s : tree.machine.sensors.sensors) bus.add({s.name, "1", ""});
  ScenarioRuntime rt(tree.scenario, tree.world, tree.hud, bus);
  bus.freeze();

  std::string trace = fmt::format("# {}: the scenario runtime at 100 Hz, one block per update where something changed\n",
                                  scenario_file.stem().string());
  State shown;
  bool first = true;
  std::size_t next_entry = 0, events_seen = 0;
  for (std::int64_t step = 0;; ++step) {
    const double t = static_cast<double>(step + 1) * kStep;
    std::vector<std::string> lines;
    bool last = false;
    while (next_entry < timeline.size() && timeline[next_entry].t <= t + 1e-9) {
      const Entry& e = timeline[next_entry++];
      if (e.kind == Entry::Kind::kSet) {
        bus.set(*bus.find(e.signal), e.value);
        lines.push_back("  input     " + e.text);
      } else if (e.kind == Entry::Kind::kAck) {
        Controls c;
        c.alarm_ack = true;
        rt.note_controls(c);
        lines.push_back("  input     ack");
      } else {
        last = true;
      }
    }
    StepContext ctx;
    ctx.step = step;
    ctx.h = kStep;
    rt.update(ctx);
    for (; events_seen < rt.events().size(); ++events_seen)
      lines.push_back("  event     " + describe(rt.events()[events_seen], rt, tree.scenario));
    const State now = capture(rt, tree);
    for (int i = 0; i < State::kParts; ++i)
      if (first || now.part(i) != shown.part(i)) lines.push_back(fmt::format("  {:<9} {}", State::label(i), now.part(i)));
    if (last && !rt.ended()) lines.push_back("  (end of the timeline; the run goes on)");
    if (!lines.empty()) {
      trace += fmt::format("t={:.2f}\n", t);
      for (const auto& l : lines) trace += l + "\n";
    }
    shown = now;
    first = false;
    if (rt.ended() || last) break;
    if (step > 1000000) return "error: the timeline has no `end`";
  }
  return trace;
}

std::vector<fs::path> cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(HUDSIM_TESTS_DIR) / "engine" / "scenario_golden"))
    if (e.path().extension() == ".scenario") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ScenarioGolden, TheTimelineIsCheckedAgainstTheMachine) {
  dsl::Session session;
  dsl::ContentTree tree;
  const fs::path any = cases().at(0);
  ASSERT_TRUE(dsl::load_scenario(session, any.string(), tree)) << session.diags.render_text();
  std::string errors;
  const auto entries = parse_timeline(
      "0.5 bucket.height = 1.5 m\n1.0 engine.speed = 2000 rpm  # comment\n0.003 ack\n0.9 no.such = 1\n"
      "1.1 bucket.height = 2 kg\n1.2 cabin.roll = 21 deg\n",
      "t.signals", tree.machine.sensors.sensors, &errors);
  EXPECT_NE(errors.find("t.signals:3: time 0.003 s is not on the 10 ms update grid"), std::string::npos) << errors;
  EXPECT_NE(errors.find("t.signals:4: times must not decrease"), std::string::npos) << errors;
  EXPECT_NE(errors.find("t.signals:4: 'no.such' is not a sensor of the machine"), std::string::npos) << errors;
  EXPECT_NE(errors.find("t.signals:5: bucket.height is a length (m), the value is a mass"), std::string::npos) << errors;
  EXPECT_NE(errors.find("the timeline must finish with `<t> end`"), std::string::npos) << errors;
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_DOUBLE_EQ(entries[1].value, 2000 * 2 * 3.14159265358979323846 / 60);  // rpm in rad/s
  EXPECT_NEAR(entries[2].value, 21 * 3.14159265358979323846 / 180, 1e-12);
}

TEST(ScenarioGolden, AllCases) {
  const bool update = updating_goldens();
  const std::vector<fs::path> all = cases();
  EXPECT_GE(all.size(), 7u);  // one per documented question (the reference lists them)
  for (const auto& scenario : all) {
    const std::string actual = run_case(scenario);
    ASSERT_EQ(actual.rfind("error: ", 0), std::string::npos) << scenario.filename() << ": " << actual;
    fs::path out = scenario;
    out.replace_extension(".out");
    if (update) {
      std::ofstream(out, std::ios::binary) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(out)) << out << " is missing (HUDSIM_UPDATE_GOLDENS=1 writes it; check it by hand)";
    EXPECT_EQ(slurp(out), actual) << "golden case " << scenario.filename();
  }
  if (update) GTEST_SKIP() << "HUDSIM_UPDATE_GOLDENS=1 rewrote " << all.size() << " scenario traces; check them by hand and run again without it";
}

}  // namespace
}  // namespace hudsim::engine
