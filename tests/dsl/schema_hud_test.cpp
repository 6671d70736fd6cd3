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
    EXPECT_EQ(f->shown_when.has_value(), c.shown_when.has_value()) << c.name;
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
  ASSERT_TRUE(rollover->shown_when.has_value());
  EXPECT_EQ(rollover->shown_when->signal, "cabin.roll");
  EXPECT_TRUE(rollover->shown_when->abs);
  EXPECT_NEAR(rollover->shown_when->band.lo, 20 * kDeg, 1e-12);
  EXPECT_TRUE(std::isinf(rollover->shown_when->band.hi));
  const GaugeDesc* oof = L.find("out_of_fuel");
  EXPECT_NEAR(oof->shown_when->band.hi, 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(oof->blink.frequency_hz, 1.0);
  EXPECT_EQ(std::get<BannerDesc>(oof->body).priority, BannerPriority::danger);
}

}  // namespace
}  // namespace hudsim::dsl
