// The vehicle and terrain schemas: the reference tractor lowers to SI values, and hudlint-style
// checks (table order, neutral, negative capacity or ratio) report with file:line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

std::string reference_text() {
  std::ifstream in(std::string(HUDSIM_TESTS_DIR) + "/physics/vehicle/data/reference_tractor.machine");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads a machine from text; returns the rendered diagnostics ("" when clean).
std::string load(const std::string& text, MachineDesc& out) {
  out = MachineDesc{};
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("t.machine", text);
  const bool ok = load_machine(s, "t.machine", out);
  const std::string diags = s.diags.render_text();
  EXPECT_EQ(ok, diags.find("error") == std::string::npos) << diags;
  return diags;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SchemaVehicle, ReferenceTractorLowersToSi) {
  MachineDesc m;
  ASSERT_EQ(load(reference_text(), m), "");
  const VehicleDesc& v = m.vehicle;
  EXPECT_EQ(v.chassis, "chassis");
  ASSERT_EQ(v.engine.full_load_torque.x.size(), 9u);
  EXPECT_NEAR(v.engine.full_load_torque.x[3], 1400 * kRpm, 1e-12);
  EXPECT_NEAR(v.engine.full_load_torque.y[3], 550.0, 1e-12);
  EXPECT_NEAR(v.engine.idle_speed, 800 * kRpm, 1e-12);
  EXPECT_NEAR(v.engine.idle_gain, 1.0 / (47.75 * kRpm), 1e-12);
  EXPECT_NEAR(v.engine.friction_viscous, 0.12, 1e-15);
  EXPECT_NEAR(v.fuel.tank_capacity, 0.180, 1e-15);
  EXPECT_NEAR(v.fuel.initial_level, 1.0, 1e-15);
  ASSERT_EQ(v.fuel.bsfc.v.size(), 16u);
  EXPECT_NEAR(v.fuel.bsfc.v[6], 230e-3 / 3.6e6, 1e-20);  // 230 g/kWh in kg/J
  EXPECT_TRUE(v.fuel.fuel_rate.x.empty());
  ASSERT_EQ(v.gearbox.gears.size(), 7u);
  EXPECT_EQ(v.gearbox.gears[0].number, -1);
  EXPECT_EQ(v.gearbox.gears[1].number, 0);
  EXPECT_EQ(v.gearbox.gears[6].number, 5);
  EXPECT_EQ(v.gearbox.gears[6].ratio, 1.7);
  ASSERT_EQ(v.wheels.size(), 4u);
  EXPECT_EQ(v.wheels[2].name, "rear_left");
  EXPECT_EQ(v.wheels[2].center[0], -1.0);
  EXPECT_EQ(v.wheels[2].parking_torque, 15000.0);
  EXPECT_EQ(v.wheels[2].sigma0, 40.0);      // default, 40 m^-1
  EXPECT_EQ(v.wheels[2].kappa, -1.0);       // default: 2 / contact_length
  EXPECT_EQ(v.wheels[0].discs, 5);
  ASSERT_EQ(v.axles.size(), 2u);
  EXPECT_EQ(v.axles[1].drive, AxleDesc::Drive::four_wheel_drive);
  EXPECT_EQ(v.axles[1].final_drive, 7.5);
}

TEST(SchemaVehicle, TorqueTableSpeedsMustIncrease) {
  MachineDesc m;
  const std::string d = load(replace(reference_text(), "torque 1200 rpm, 520 N m", "torque 1000 rpm, 520 N m"), m);
  EXPECT_NE(d.find("t.machine:13:7: error[E029]: engine full-load torque: the speed column is not strictly increasing"),
            std::string::npos)
      << d;
}

TEST(SchemaVehicle, BsfcSpeedsAndAxisMustIncrease) {
  MachineDesc m;
  std::string d = load(replace(reference_text(), "bsfc 2200 rpm", "bsfc 1300 rpm"), m);
  EXPECT_NE(d.find("BSFC map: the speed column is not strictly increasing"), std::string::npos) << d;
  d = load(replace(reference_text(), "[0 N m, 100 N m, 300 N m", "[0 N m, 300 N m, 300 N m"), m);
  EXPECT_NE(d.find("BSFC map: `bsfc_torques` is not strictly increasing"), std::string::npos) << d;
}

TEST(SchemaVehicle, GearListNeedsNeutral) {
  MachineDesc m;
  const std::string d = load(replace(reference_text(), "[-12, 0, 15", "[-12, 15"), m);
  EXPECT_NE(d.find("error[E029]: gearbox: the gear list has no neutral"), std::string::npos) << d;
}

TEST(SchemaVehicle, NegativeForwardRatioIsReported) {
  MachineDesc m;
  const std::string d = load(replace(reference_text(), "15, 9, 5.5", "15, -9, 5.5"), m);
  EXPECT_NE(d.find("gearbox: a negative ratio after neutral"), std::string::npos) << d;
}

TEST(SchemaVehicle, NegativeCapacityAndFinalDriveAreOutOfBounds) {
  MachineDesc m;
  std::string d = load(replace(reference_text(), "capacity = 1000 N m", "capacity = -1000 N m"), m);
  EXPECT_NE(d.find("error[E025]"), std::string::npos) << d;
  EXPECT_NE(d.find("capacity"), std::string::npos) << d;
  d = load(replace(reference_text(), "final_drive = 10", "final_drive = -10"), m);
  EXPECT_NE(d.find("error[E025]"), std::string::npos) << d;
  d = load(replace(reference_text(), "brake = 8000 N m", "brake = -8000 N m"), m);
  EXPECT_NE(d.find("error[E025]"), std::string::npos) << d;
}

TEST(SchemaVehicle, UnitsAreChecked) {
  MachineDesc m;
  const std::string d = load(replace(reference_text(), "torque 1400 rpm, 550 N m", "torque 1400 rpm, 550 N"), m);
  EXPECT_NE(d.find("error[E011]"), std::string::npos) << d;
}

TEST(SchemaVehicle, AxleNamesAnUnknownWheel) {
  MachineDesc m;
  const std::string d = load(replace(reference_text(), "left = rear_left", "left = rear_lfet"), m);
  EXPECT_NE(d.find("axle 'rear': no wheel named 'rear_lfet'"), std::string::npos) << d;
}

TEST(SchemaVehicle, CoolingDefaultsAndAuthoredValuesLowerToSi) {
  MachineDesc m;
  ASSERT_EQ(load(reference_text(), m), "");
  const CoolingDesc defaults;
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.thermal_mass, 180e3);  // 180 kJ/K
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.heating_value, 42.6e6);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.thermostat_open, defaults.thermostat_open);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.thermostat_leak, 0.05);
  EXPECT_NEAR(m.vehicle.cooling.fan_speed, 2200 * kRpm, 1e-12);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.radiator_scale, 1.0);
  const std::string text = replace(reference_text(), "    clutch {",
                                   "    cooling { thermal_mass = 90 kJ/K  ambient = 313.15 K  radiator = 2 kW/K\n"
                                   "              heating_value = 43 MJ/kg  radiator_scale = 0 }\n    clutch {");
  ASSERT_EQ(load(text, m), "");
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.thermal_mass, 90e3);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.ambient_temperature, 313.15);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.radiator_conductance, 2000.0);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.heating_value, 43e6);
  EXPECT_DOUBLE_EQ(m.vehicle.cooling.radiator_scale, 0.0);
  // A temperature in the wrong unit, a thermostat that closes as it heats.
  std::string d = load(replace(reference_text(), "    clutch {", "    cooling { ambient = 20 m }\n    clutch {"), m);
  EXPECT_NE(d.find("error[E011]"), std::string::npos) << d;
  d = load(replace(reference_text(), "    clutch {",
                   "    cooling { thermostat_open = 370 K  thermostat_full = 360 K }\n    clutch {"),
           m);
  EXPECT_NE(d.find("cooling: thermostat_full must be above thermostat_open"), std::string::npos) << d;
}

TEST(SchemaTerrain, SlopeAndRegionsLowerToSi) {
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("t.world", R"(hudsim 1 world
world "yard" {
  terrain {
    kind = slope   slope = 10 deg   heading = 90 deg   friction = 0.8
    region ice { from = (0, -5) m   to = (10, 5) m   friction = 0.2 }
  }
}
)");
  WorldDesc w;
  ASSERT_TRUE(load_world(s, "t.world", w)) << s.diags.render_text();
  EXPECT_EQ(w.terrain.kind, TerrainDesc::Kind::slope);
  EXPECT_NEAR(w.terrain.slope_angle, 10 * 3.14159265358979323846 / 180, 1e-12);
  EXPECT_NEAR(w.terrain.slope_heading, 3.14159265358979323846 / 2, 1e-12);
  EXPECT_EQ(w.terrain.friction, 0.8);
  ASSERT_EQ(w.terrain.regions.size(), 1u);
  EXPECT_EQ(w.terrain.regions[0].x_max, 10.0);
  EXPECT_EQ(w.terrain.regions[0].friction, 0.2);
}

TEST(SchemaTerrain, HeightmapNeedsAFileAndRegionsAnExtent) {
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("t.world", R"(hudsim 1 world
world "yard" {
  terrain {
    kind = heightmap
    region bad { from = (0, 0) m   to = (0, 5) m }
  }
}
)");
  WorldDesc w;
  EXPECT_FALSE(load_world(s, "t.world", w));
  const std::string d = s.diags.render_text();
  EXPECT_NE(d.find("kind = heightmap needs `heightmap = \"file.png\"`"), std::string::npos) << d;
  EXPECT_NE(d.find("region 'bad': `to` must exceed `from` in x and y"), std::string::npos) << d;
}

}  // namespace
