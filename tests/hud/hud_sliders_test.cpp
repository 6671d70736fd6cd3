// The preview's sliders: the sensor's range and unit, its nominal value as the start, labels in units.
#include "hud/hud_sliders.h"

#include <gtest/gtest.h>

#include "hud_test_layouts.h"

namespace hudsim::hud::testing {
namespace {

dsl::SensorDesc sensor(std::string name, std::string unit, double factor, double lo, double hi, double nominal,
                       bool discrete = false) {
  dsl::SensorDesc d;
  d.name = std::move(name);
  d.unit = std::move(unit);
  d.unit_factor = factor;
  d.lo = lo, d.hi = hi, d.nominal = nominal;
  d.discrete = discrete;
  return d;
}

TEST(Sliders, SensorRangeNominalStartAndLabelsInTheSensorsUnit) {
  HudModel m(default_layout());
  dsl::SensorCatalogue c;
  c.sensors.push_back(sensor("cabin.roll", "deg", kDeg, -45 * kDeg, 45 * kDeg, 0.0));
  c.sensors.push_back(sensor("engine.speed", "rpm", kRpm, 0, 3000 * kRpm, 1500 * kRpm));
  c.sensors.push_back(sensor("fuel.level", "%", 0.01, 0, 1, 0.6));
  c.sensors.push_back(sensor("gear", "", 1, -1, 4, 1, true));
  auto sliders = preview_sliders(m, &c);
  ASSERT_EQ(sliders.size(), m.signals().size());
  auto of = [&](const std::string& n) { return sliders[static_cast<std::size_t>(m.slot(n))]; };
  Slider roll = of("cabin.roll");
  EXPECT_EQ(roll.label(2.3 * kDeg), "cabin.roll 2.3 deg");
  EXPECT_EQ(roll.label(-0.01 * kDeg), "cabin.roll 0.0 deg");
  EXPECT_EQ(roll.position(roll.nominal), 500);
  EXPECT_NEAR(roll.value(1000), 45 * kDeg, 1e-12);
  Slider rpm = of("engine.speed");
  EXPECT_NEAR(rpm.value(rpm.position(rpm.nominal)), 1500 * kRpm, 1e-9);
  EXPECT_EQ(rpm.label(1500 * kRpm), "engine.speed 1500 rpm");
  Slider fuel = of("fuel.level");
  EXPECT_EQ(fuel.position(fuel.nominal), 600) << "not at the bottom: the preview does not open out of fuel";
  EXPECT_EQ(fuel.label(0.62), "fuel.level 62 %");
  Slider gear = of("gear");
  EXPECT_EQ(gear.steps, 5) << "one position per gear";
  EXPECT_EQ(gear.label(gear.value(gear.position(gear.nominal))), "gear 1");
}

TEST(Sliders, WithoutAMachineTheGaugesRangeAndMidRange) {
  HudModel m(default_layout());
  auto sliders = preview_sliders(m, nullptr);
  Slider fuel = sliders[static_cast<std::size_t>(m.slot("fuel.level"))];
  EXPECT_DOUBLE_EQ(fuel.nominal, 0.5);
  EXPECT_EQ(fuel.label(0.5), "fuel.level 50 %");
  Slider speed = sliders[static_cast<std::size_t>(m.slot("vehicle.speed"))];
  EXPECT_EQ(speed.label(20 * kKmh), "vehicle.speed 20.0 km/h");
}

}  // namespace
}  // namespace hudsim::hud::testing
