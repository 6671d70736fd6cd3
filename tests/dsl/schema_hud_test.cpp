// The hud schema: content/hud/default.hud loads without a diagnostic into the layout the tests
// build in C++ (hud_test_layouts.h), with SI values and display units from the written units.
#include <gtest/gtest.h>

#include <cmath>

#include "../hud/hud_test_layouts.h"
#include "dsl/dsl.h"
#include "dsl/lint_hud.h"

namespace hudsim::dsl {
namespace {

using namespace hudsim::hud::testing;

TEST(SchemaHud, DefaultLayoutLoadsClean) {
  Session session;
  HudLayout L;
  ASSERT_TRUE(load_hud(session, std::string(HUDSIM_CONTENT_DIR) + "/hud/default.hud", L))
      << session.diags.render_text();
  EXPECT_EQ(session.diags.warning_count(), 0) << session.diags.render_text();
  EXPECT_EQ(L.name, "Tractor front loader");
  EXPECT_EQ(L.gauges.size(), 9u);
  EXPECT_TRUE(lint_hud(L).empty());
  // The scenario's message area and banner slot, placed by the layout.
  EXPECT_DOUBLE_EQ(L.messages.at.y, 0.62);
  EXPECT_DOUBLE_EQ(L.messages.size, 0.06);
  EXPECT_DOUBLE_EQ(L.alarms.at.x, 0.5);
  EXPECT_DOUBLE_EQ(L.alarms.size, 0.12);
}

TEST(SchemaHud, DefaultLayoutMatchesTheTestLayout) {
  HudLayout file = load_default_hud(), code = default_layout();
  ASSERT_EQ(file.gauges.size(), code.gauges.size());
  EXPECT_DOUBLE_EQ(file.messages.at.y, code.messages.at.y);
  EXPECT_DOUBLE_EQ(file.alarms.at.y, code.alarms.at.y);
  for (const auto& c : code.gauges) {
    const GaugeDesc* f = file.find(c.name);
    ASSERT_NE(f, nullptr) << c.name;
    EXPECT_EQ(f->kind(), c.kind()) << c.name;
    EXPECT_EQ(f->source, c.source) << c.name;
    EXPECT_DOUBLE_EQ(f->at.x, c.at.x) << c.name;
    EXPECT_DOUBLE_EQ(f->at.y, c.at.y) << c.name;
    EXPECT_DOUBLE_EQ(f->size, c.size) << c.name;
    EXPECT_NEAR(f->unit.scale, c.unit.scale, 1e-9 * std::abs(c.unit.scale)) << c.name;
    EXPECT_EQ(f->shown_when.empty(), c.shown_when.empty()) << c.name;
  }
}

TEST(SchemaHud, ValuesAreSiAndUnitsComeFromTheText) {
  HudLayout L = load_default_hud();
  const auto& tach = std::get<AnalogDialDesc>(L.find("tach")->body);
  EXPECT_NEAR(tach.range.hi, 2500 * kRpm, 1e-9);
  EXPECT_NEAR(tach.major_step, 500 * kRpm, 1e-9);
  ASSERT_EQ(tach.critical.size(), 1u);
  EXPECT_NEAR(tach.critical[0].band.lo, 2200 * kRpm, 1e-9);
  EXPECT_EQ(tach.critical[0].cue, CriticalCue::blink_and_outline);
  EXPECT_DOUBLE_EQ(tach.critical[0].blink.frequency_hz, 2.0);
  EXPECT_EQ(L.find("tach")->unit.name, "rpm");
  EXPECT_DOUBLE_EQ(L.find("tach")->damping, 0.08);
  const auto& fuel = std::get<AnalogDialDesc>(L.find("fuel")->body);
  EXPECT_DOUBLE_EQ(fuel.range.hi, 1.0);
  EXPECT_EQ(L.find("fuel")->unit.name, "%");
  EXPECT_DOUBLE_EQ(L.find("fuel")->unit.scale, 100.0);
  ASSERT_EQ(fuel.labels.size(), 3u);
  EXPECT_EQ(fuel.labels[1].label, "1/2");
  EXPECT_DOUBLE_EQ(fuel.labels[1].value, 0.5);
  const auto& roll = std::get<InclinometerDesc>(L.find("roll")->body);
  EXPECT_NEAR(roll.range, 45 * kDeg, 1e-12);
  EXPECT_NEAR(roll.limit, 20 * kDeg, 1e-12);
  const auto& gear = std::get<GearSignDesc>(L.find("gear")->body);
  ASSERT_EQ(gear.gears.size(), 6u);
  EXPECT_EQ(gear.gears[0].label, "R");
  EXPECT_DOUBLE_EQ(gear.gears[0].value, -1.0);
  EXPECT_GT(L.find("lift")->line, 0);
}

// A banner gauge shown by its own condition (a layout used without a scenario).
TEST(SchemaHud, BannerGaugesShownByTheirCondition) {
  Session session;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/hud/banners_test.hud";
  session.add_virtual_file(path, R"(hudsim 1 hud
import "../machines/tractor.machine"
hud "banners" {
  gauge rollover banner when (abs(cabin.roll) >= 20 deg) {
    at = (0.5, 0.42)  size = 0.12  priority = danger  blink = 1 Hz  duty = 0.7
    text = "ROLLOVER"
  }
  gauge out_of_fuel banner when (fuel.level <= 1 %) {
    at = (0.5, 0.42)  size = 0.12  priority = danger  blink = 1 Hz  duty = 0.7
    text = "OUT OF FUEL"
  }
}
)");
  HudLayout L;
  ASSERT_TRUE(load_hud(session, path, L)) << session.diags.render_text();
  const GaugeDesc* rollover = L.find("rollover");
  auto holds = [](const GaugeDesc* g, double value) {
    ConditionEvaluator e(g->shown_when);
    return e.update(&value, 0.0);
  };
  ASSERT_FALSE(rollover->shown_when.empty());
  EXPECT_EQ(rollover->shown_when.signals, std::vector<std::string>{"cabin.roll"});
  EXPECT_TRUE(holds(rollover, 20.5 * kDeg));
  EXPECT_TRUE(holds(rollover, -20.5 * kDeg));
  EXPECT_FALSE(holds(rollover, 19.5 * kDeg));
  const GaugeDesc* oof = L.find("out_of_fuel");
  EXPECT_TRUE(holds(oof, 0.0099));
  EXPECT_FALSE(holds(oof, 0.0101));
  EXPECT_DOUBLE_EQ(oof->blink.frequency_hz, 1.0);
  EXPECT_EQ(std::get<BannerDesc>(oof->body).priority, BannerPriority::danger);
}

// A gauge's `when` is a condition like any other (issue 20): and, or, not, for, deadband.
TEST(SchemaHud, AGaugesWhenTakesAnyCondition) {
  Session session;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/hud/when_test.hud";
  session.add_virtual_file(path, R"(hudsim 1 hud
import "../machines/tractor.machine"
hud "w" {
  gauge low banner when fuel.level <= 10 % and vehicle.speed > 1 km/h for 2 s {
    at = (0.5, 0.42)  size = 0.12  text = "LOW FUEL"
  }
  gauge fast banner when vehicle.speed > 20 km/h for 1 s deadband 2 km/h {
    at = (0.5, 0.7)  size = 0.12  text = "SLOW DOWN"
  }
}
)");
  HudLayout L;
  ASSERT_TRUE(load_hud(session, path, L)) << session.diags.render_text();
  const GaugeDesc* low = L.find("low");
  ASSERT_EQ(low->shown_when.signals.size(), 2u);
  ConditionEvaluator e(low->shown_when);
  double v[2] = {0.05, 3.0 / 3.6};  // fuel 5 %, 3 km/h (program order: fuel.level, vehicle.speed)
  EXPECT_FALSE(e.update(v, 0.0));
  EXPECT_FALSE(e.update(v, 1.9));
  EXPECT_TRUE(e.update(v, 2.0));
  v[0] = 0.5;
  EXPECT_FALSE(e.update(v, 2.1));
  // The deadband written after `for` belongs to the comparison: on above 20 km/h held 1 s, off below 18.
  const GaugeDesc* fast = L.find("fast");
  ConditionEvaluator f(fast->shown_when);
  double s = 21.0 / 3.6;
  EXPECT_FALSE(f.update(&s, 0.0));
  EXPECT_TRUE(f.update(&s, 1.0));
  s = 19.0 / 3.6;
  EXPECT_TRUE(f.update(&s, 1.5));
  s = 17.5 / 3.6;
  EXPECT_FALSE(f.update(&s, 2.0));
}

// Temperatures in degrees Celsius (issue 20): a coolant bar on a kelvin sensor.
TEST(SchemaHud, ACelsiusScaleOnAKelvinSensor) {
  Session session;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/hud/celsius_test.hud";
  session.add_virtual_file(path, R"(hudsim 1 hud
import "../machines/tractor.machine"
hud "c" {
  gauge coolant bar {
    source = engine.coolant_temp  at = (0.5, 0.5)  size = 0.3
    range = 40..120 °C  ticks = 20 °C  minor = 5 °C
    warning 100..110 °C
    critical 110..120 °C
  }
}
)");
  HudLayout L;
  ASSERT_TRUE(load_hud(session, path, L)) << session.diags.render_text();
  const GaugeDesc* g = L.find("coolant");
  const auto& bar = std::get<BarDesc>(g->body);
  EXPECT_NEAR(bar.range.lo, 313.15, 1e-9);
  EXPECT_NEAR(bar.range.hi, 393.15, 1e-9);
  EXPECT_NEAR(bar.major_step, 20.0, 1e-12);  // a step is a difference
  EXPECT_NEAR(bar.minor_step, 5.0, 1e-12);
  ASSERT_EQ(bar.warning.size(), 1u);
  EXPECT_NEAR(bar.warning[0].lo, 373.15, 1e-9);
  EXPECT_EQ(g->unit.name, "\u00b0C");
  EXPECT_NEAR(368.15 * g->unit.scale + g->unit.offset, 95.0, 1e-9);  // shown in degrees Celsius
}

}  // namespace
}  // namespace hudsim::dsl
