// The scenario runtime's semantics, each against values worked out by hand: scenarios written in the
// content language (with the real tractor and HUD imported), signals set directly on a bus, updates
// at 100 Hz.
#include "engine/engine_scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dsl/dsl.h"

namespace hudsim::test {  // the counting operator new of this program (engine_simulation_test.cpp)
void set_alloc_counting(bool on);
long alloc_count();
}  // namespace hudsim::test

namespace hudsim::engine {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A scenario text loaded next to the shipped scenarios (so its imports resolve to the real files).
struct Loaded {
  dsl::ContentTree tree;
  std::string diagnostics;
  bool ok = false;
};
Loaded load(const std::string& body, const std::string& world = "../worlds/sand_yard.world") {
  Loaded l;
  dsl::Session session;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/scenarios/unit_test.scenario";
  session.add_virtual_file(path, "hudsim 1 scenario\nimport \"../machines/tractor.machine\"\nimport \"" + world +
                                     "\"\nimport \"../hud/default.hud\"\n" + body);
  l.ok = dsl::load_scenario(session, path, l.tree);
  l.diagnostics = session.diags.render_text();
  return l;
}

// The bus a run would have: every sensor of the machine, set by hand.
struct Rig {
  Loaded content;
  SignalBus bus;
  std::unique_ptr<ScenarioRuntime> rt;
  std::int64_t step = -1;
  double h = 0.01;  // 100 Hz: one update per step
  explicit Rig(const std::string& body) : content(load(body)) {
    EXPECT_TRUE(content.ok) << content.diagnostics;
    for (const auto& s : content.tree.machine.sensors.sensors) bus.add({s.name, "1", ""});
    rt = std::make_unique<ScenarioRuntime>(content.tree.scenario, content.tree.world, content.tree.hud, bus);
    bus.freeze();
  }
  void set(const std::string& name, double v) { bus.set(*bus.find(name), v); }
  double get(const std::string& name) { return bus.get(*bus.find(name)); }
  // Advances to time t (s), one update per 10 ms.
  void run_to(double t) {
    while (static_cast<double>(step + 2) * h <= t + 1e-9) {
      ++step;
      StepContext ctx;
      ctx.step = step;
      ctx.h = h;
      rt->update(ctx);
    }
  }
  double now() const { return static_cast<double>(step + 1) * h; }
  int gauge(const std::string& name) const { return content.tree.hud.index_of(name); }
};

const char* kBasic = R"(
scenario "unit" {
  goal = sand.moved >= 100 kg
  breakdown rollover when abs(cabin.roll) >= 20 deg { message = "ROLLOVER"  detail = "tipped" }
  task one "First" {
    show tach
    done when engine.speed > 100 rad/s and bucket.height > 1 m for 3 s
  }
  task two "Second" {
    when bucket.height > 2 m { highlight lift green; message = "high" }
    when bucket.height > 1 m { message = "middle"; hide tach }
    done when bucket.height < 0 m
  }
}
)";

TEST(ScenarioRuntime, ForBindsLoosestAndCountsFromWhenTheWholeConditionHolds) {
  Rig r(kBasic);
  r.set("engine.speed", 200);
  r.run_to(1.0);  // only a: nothing is held
  r.set("bucket.height", 1.5);
  r.run_to(3.995);  // (a and b) held since 1.01 s: 2.985 s
  EXPECT_EQ(r.rt->task(), 0);
  r.run_to(4.01);  // 3 s held
  EXPECT_EQ(r.rt->task(), 1);
  EXPECT_NEAR(r.rt->timeline()[0].end, 4.01, 1e-9);
  EXPECT_TRUE(r.rt->timeline()[0].completed);
}

TEST(ScenarioRuntime, ShowAndHideLastOnlyWhileTheirTaskIsActive) {
  Rig r(kBasic);
  const int tach = r.gauge("tach");
  ASSERT_GE(tach, 0);
  const bool layout_default = r.content.tree.hud.gauges[static_cast<std::size_t>(tach)].visible;
  r.run_to(0.1);
  EXPECT_EQ(r.rt->visible()[static_cast<std::size_t>(tach)], 1);  // task one shows it
  r.set("engine.speed", 200);
  r.set("bucket.height", 1.5);
  r.run_to(4.5);
  ASSERT_EQ(r.rt->task(), 1);
  // Task two does not show it, but the rule `bucket.height > 1 m` hides it: hidden either way.
  EXPECT_EQ(r.rt->visible()[static_cast<std::size_t>(tach)], 0);
  r.set("bucket.height", 0.5);
  r.run_to(4.6);  // no rule holds: back to the layout's own visibility, not task one's `show`
  EXPECT_EQ(r.rt->visible()[static_cast<std::size_t>(tach)], layout_default ? 1 : 0);
}

TEST(ScenarioRuntime, TheFirstRuleWrittenWinsTheMessageArea) {
  Rig r(kBasic);
  r.set("engine.speed", 200);
  r.set("bucket.height", 1.5);
  r.run_to(4.5);
  ASSERT_EQ(r.rt->task(), 1);
  EXPECT_EQ(r.rt->message(), "middle");
  EXPECT_EQ(r.rt->title(), "Second");
  r.set("bucket.height", 2.5);  // both rules hold: the first one's message
  r.run_to(4.6);
  EXPECT_EQ(r.rt->message(), "high");
  EXPECT_NE(r.rt->highlight_rgb()[static_cast<std::size_t>(r.gauge("lift"))], 0u);
}

TEST(ScenarioRuntime, BreakdownEndsTheRunWithItsOwnBanner) {
  Rig r(kBasic);
  r.run_to(1.0);
  r.set("cabin.roll", -21 * kDeg);
  r.run_to(1.5);
  EXPECT_EQ(r.rt->outcome(), Outcome::kBreakdown);
  EXPECT_NEAR(r.rt->end_time(), 1.01, 1e-9);
  ASSERT_TRUE(r.rt->banner().active);
  EXPECT_EQ(*r.rt->banner().text, "ROLLOVER");
  EXPECT_EQ(*r.rt->banner().detail, "tipped");
  EXPECT_EQ(r.rt->banner().priority, dsl::AlarmPriority::danger);
  const double t_end = r.rt->end_time();
  r.run_to(3.0);  // nothing changes after the end
  EXPECT_EQ(r.rt->end_time(), t_end);
}

// A breakdown with ends_run = off does not end the run: its banner shows (danger, blinking, above
// the alarms) while its condition holds, and goes when it clears.
TEST(ScenarioRuntime, ABreakdownThatDoesNotEndTheRunShowsItsBannerWhileItHolds) {
  Rig r(R"(
scenario "stall" {
  goal = sand.moved >= 100 kg
  breakdown stalled when engine.speed < 10 rad/s for 1 s { message = "STALLED"  detail = "restart"  ends_run = off }
  alarm fuel when fuel.level <= 10 % { priority = danger  message = "FUEL" }
  task t "T" { done when time > 100 s }
}
)");
  r.set("engine.speed", 200);
  r.set("fuel.level", 0.05);
  r.run_to(0.5);
  ASSERT_TRUE(r.rt->banner().active);
  EXPECT_EQ(*r.rt->banner().text, "FUEL");
  r.set("engine.speed", 0);
  r.run_to(1.2);  // not yet held for 1 s
  EXPECT_EQ(*r.rt->banner().text, "FUEL");
  r.run_to(1.6);
  EXPECT_EQ(r.rt->outcome(), Outcome::kRunning);
  EXPECT_EQ(*r.rt->banner().text, "STALLED");
  EXPECT_EQ(*r.rt->banner().detail, "restart");
  EXPECT_EQ(r.rt->banner().priority, dsl::AlarmPriority::danger);
  EXPECT_TRUE(r.rt->banner().blink);
  r.set("engine.speed", 200);
  r.run_to(1.7);
  EXPECT_EQ(r.rt->outcome(), Outcome::kRunning);
  EXPECT_EQ(*r.rt->banner().text, "FUEL");
}

TEST(ScenarioRuntime, GoalAndTimeLimitEndTheRun) {
  Rig ok(kBasic);
  ok.set("sand.moved", 100);
  ok.run_to(0.5);
  EXPECT_EQ(ok.rt->outcome(), Outcome::kSuccess);
  EXPECT_TRUE(ok.rt->passed());

  Rig late(std::string(kBasic).replace(std::string(kBasic).find("goal"), 4, "time_limit = 2 s\n  goal"));
  late.run_to(5.0);
  EXPECT_EQ(late.rt->outcome(), Outcome::kTimeLimit);
  EXPECT_NEAR(late.rt->end_time(), 2.0, 1e-9);
  EXPECT_FALSE(late.rt->passed());
}

TEST(ScenarioRuntime, RepeatStartsTheTasksAgainWithFreshConditionsAndNextBranches) {
  Rig r(R"(
scenario "loop" {
  goal = sand.moved >= 100 kg
  repeat_from = a
  task a "A" {
    done when bucket.height > 1 m for 1 s
    next c when engine.speed > 100 rad/s
  }
  task b "B" { done when bucket.height < 1 m }
  task c "C" { done when bucket.height < 1 m }
}
)");
  r.set("bucket.height", 2.0);
  r.run_to(1.01);  // a done (held 1 s since 0.01 s)
  EXPECT_EQ(r.rt->task(), 1);  // b: engine.speed is 0, so `next c` does not hold
  r.set("bucket.height", 0.0);
  r.run_to(1.02);  // b done -> c
  EXPECT_EQ(r.rt->task(), 2);
  r.run_to(1.03);  // c done, the last task: back to a, one cycle
  EXPECT_EQ(r.rt->task(), 0);
  EXPECT_EQ(r.rt->cycles(), 1);
  r.set("bucket.height", 2.0);
  r.set("engine.speed", 200);
  r.run_to(1.5);  // fresh hold time: 0.46 s held, not done
  EXPECT_EQ(r.rt->task(), 0);
  r.run_to(2.05);
  EXPECT_EQ(r.rt->task(), 2);  // `next c` holds now
  EXPECT_EQ(r.rt->tasks_completed(), 4);
  EXPECT_EQ(r.get("cycles"), 1.0);
}

TEST(ScenarioRuntime, PlacesAndTimeSignals) {
  Rig r(R"(
scenario "places" {
  goal = in zone dump and task.time >= 1 s
  task go "Go" { done when distance to pile < 1 m }
  task wait "Wait" { done when time > 100 s }
}
)");
  // The pile: centre (12, 0), 6 x 5 m; the zone: centre (6, 10), 4 x 4 m.
  r.set("vehicle.x", 0.0);
  r.set("vehicle.y", 0.0);
  r.run_to(0.5);
  EXPECT_DOUBLE_EQ(r.get("place.pile.distance"), 9.0);
  EXPECT_DOUBLE_EQ(r.get("place.dump.distance"), std::hypot(4.0, 8.0));
  EXPECT_EQ(r.get("place.dump.inside"), 0.0);
  EXPECT_NEAR(r.get("time"), 0.5, 1e-12);
  r.set("vehicle.x", 8.5);
  r.run_to(0.6);
  EXPECT_EQ(r.rt->task(), 1);
  r.set("vehicle.x", 6.0);
  r.set("vehicle.y", 9.0);
  r.run_to(1.0);
  EXPECT_EQ(r.get("place.dump.inside"), 1.0);
  EXPECT_EQ(r.rt->outcome(), Outcome::kRunning);  // task.time 0.4 s
  r.run_to(1.6);
  EXPECT_EQ(r.rt->outcome(), Outcome::kSuccess);
  EXPECT_NEAR(r.rt->end_time(), 1.51, 1e-9);  // task 'wait' began at the first update after x = 8.5 m: 0.51 s
}

TEST(ScenarioRuntime, AlarmsLatchBlinkUntilAcknowledgedAndRankByPriority) {
  Rig r(R"(
scenario "alarms" {
  goal = sand.moved >= 100 kg
  alarm hot when engine.coolant_temp >= 378 K { priority = warning  message = "HOT"  latched = on }
  alarm fuel when fuel.level <= 10 % { priority = danger  message = "FUEL" }
  task t "T" { done when time > 100 s }
}
)");
  r.set("fuel.level", 0.5);
  r.set("engine.coolant_temp", 380);
  r.run_to(0.1);
  ASSERT_TRUE(r.rt->banner().active);
  EXPECT_EQ(*r.rt->banner().text, "HOT");
  EXPECT_TRUE(r.rt->banner().blink);
  r.set("engine.coolant_temp", 370);  // clear, but latched and not acknowledged: stays
  r.run_to(0.2);
  EXPECT_TRUE(r.rt->alarm_on(0));
  r.set("fuel.level", 0.05);  // danger outranks warning
  r.run_to(0.3);
  EXPECT_EQ(*r.rt->banner().text, "FUEL");
  Controls ack;
  ack.alarm_ack = true;
  r.rt->note_controls(ack);
  r.run_to(0.31);
  EXPECT_FALSE(r.rt->alarm_on(0));  // acknowledged and clear: gone
  EXPECT_TRUE(r.rt->alarm_on(1));   // still holds: shown steady
  EXPECT_FALSE(r.rt->banner().blink);
  r.set("fuel.level", 0.5);
  r.run_to(0.4);  // auto-clearing
  EXPECT_FALSE(r.rt->banner().active);
}

TEST(ScenarioRuntime, ScoreOfAScriptedRunEqualsTheHandComputedValue) {
  Rig r(R"(
scenario "score" {
  goal = sand.moved >= 1000 kg
  scoring {
    initial = 100
    pass = 90
    penalty revving when engine.speed > 230 rad/s { points = 2 }
    penalty tilting when abs(cabin.roll) >= 10 deg { points = 3  per = second }
    penalty capped when bucket.height > 3 m { points = 4  max = 5 }
    bonus quick when time < 60 s { points = 10  per = end }
    metric delivered { signal = sand.moved  points = 1  every = 100 kg }
    metric fuel { signal = fuel.level  of = decrease  points = -2  every = 1 % }
  }
  task t "T" { done when time > 100 s }
}
)");
  r.set("fuel.level", 0.25);
  r.run_to(1.0);
  for (int i = 0; i < 3; ++i) {  // three over-revs of 0.5 s: -6
    r.set("engine.speed", 240);
    r.run_to(1.5 + i);
    r.set("engine.speed", 200);
    r.run_to(2.0 + i);
  }
  r.run_to(5.0);
  r.set("cabin.roll", 12 * kDeg);  // 2.5 s of roll from 5.0 s: -7.5
  r.run_to(7.5);
  r.set("cabin.roll", 0.0);
  for (int i = 0; i < 4; ++i) {  // four strikes of 4, capped at 5
    r.set("bucket.height", 3.5);
    r.run_to(8.0 + i);
    r.set("bucket.height", 0.0);
    r.run_to(8.5 + i);
  }
  r.set("fuel.level", 0.235);  // 1.5 % used: -3
  r.set("sand.moved", 1000);   // +10, and the goal: +10 on time
  r.run_to(13.0);
  ASSERT_EQ(r.rt->outcome(), Outcome::kSuccess);
  // 100 - 6 - 7.5 - 5 + 10 + 10 - 3 = 98.5 (the roll held 2.5 s as counted at 100 Hz)
  EXPECT_NEAR(r.rt->score(), 98.5, 0.03 + 1e-9);
  EXPECT_TRUE(r.rt->passed());
  const auto terms = r.rt->score_terms();
  EXPECT_EQ(terms[0].count, 3);
  EXPECT_DOUBLE_EQ(terms[0].points, -6.0);
  EXPECT_NEAR(terms[1].points, -7.5, 0.03 + 1e-9);
  EXPECT_DOUBLE_EQ(terms[2].points, -5.0);
  EXPECT_DOUBLE_EQ(terms[3].points, 10.0);
  EXPECT_DOUBLE_EQ(terms[4].points, 10.0);
  EXPECT_NEAR(terms[5].points, -3.0, 1e-9);
}

TEST(ScenarioRuntime, UpdatesDoNotAllocate) {
  Rig r(kBasic);
  r.set("engine.speed", 200);
  r.run_to(0.5);
  test::set_alloc_counting(true);
  const long before = test::alloc_count();
  r.set("bucket.height", 1.5);
  r.run_to(10.0);
  r.set("bucket.height", 2.5);
  r.run_to(12.0);
  const long allocated = test::alloc_count() - before;
  test::set_alloc_counting(false);
  EXPECT_EQ(allocated, 0);
  EXPECT_EQ(r.rt->task(), 1);
}

TEST(ScenarioLanguage, UnknownPlacesAndConditionsAreErrorsWithTheirPosition) {
  Loaded l = load(R"(
scenario "bad" {
  goal = in zone dumpp
  scoring { penalty p when no_such_condition { points = 1 } }
  task t "T" { done when distance to pile < 3 kg }
}
)");
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.diagnostics.find("unit_test.scenario:7:18: error[E022]: unknown place 'dumpp' after 'in zone'"),
            std::string::npos)
      << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("did you mean 'dump'?"), std::string::npos) << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("unit_test.scenario:8:28: error[E022]: unknown condition 'no_such_condition'"),
            std::string::npos)
      << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("unit_test.scenario:9:45: error[E024]: incompatible units: the distance to pile 'pile' is a length (m), but 3 kg is a mass"), std::string::npos)
      << l.diagnostics;
}

}  // namespace
}  // namespace hudsim::engine
