// The coolant thermal model (physics/vehicle/vehicle_coolant.h): its pieces by hand, and the
// vehicle's coolant state against the closed forms at constant speed and load: the exponential
// approach with time constant C / G, and overheating with a blocked radiator at the rate Q / C.
#include "physics/vehicle/vehicle_coolant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

constexpr double kH = 1.3e-3;

TEST(Coolant, HeatThermostatAndRadiatorByHand) {
  dsl::CoolingDesc d;
  const Coolant c(d, "vehicle");
  // 10 g/s of diesel (426 kW) with 150 kW of brake power: 0.3 x 276 kW.
  EXPECT_NEAR(c.heat_in(0.01, 1000.0, 150.0), 0.3 * (0.01 * 42.6e6 - 150e3), 1e-6);
  EXPECT_NEAR(c.heat_in(0.0, -50.0, 100.0), 0.3 * 5000.0, 1e-9);  // motored: friction heat
  EXPECT_EQ(c.heat_in(0.0, 50.0, 100.0), 0.0);                    // never negative
  EXPECT_DOUBLE_EQ(c.thermostat(300.0), 0.05);
  EXPECT_DOUBLE_EQ(c.thermostat(0.5 * (355.15 + 368.15)), 0.05 + 0.95 * 0.5);
  EXPECT_DOUBLE_EQ(c.thermostat(400.0), 1.0);
  // Fully open, fan at its reference speed: hull + radiator; fan at rest: hull + ram share.
  EXPECT_DOUBLE_EQ(c.conductance(400.0, d.fan_speed), 20.0 + 1500.0);
  EXPECT_DOUBLE_EQ(c.conductance(400.0, 0.0), 20.0 + 0.2 * 1500.0);
  Coolant blocked = c;
  blocked.set_radiator_scale(0.0);
  EXPECT_DOUBLE_EQ(blocked.conductance(400.0, d.fan_speed), 20.0);
}

// The reference tractor at rest in neutral, engine governed at a constant speed by a pump load
// (so fuel rate and brake torque are constant once the engine has settled, ~1 s).
struct Scene {
  std::unique_ptr<Terrain> terrain = make_terrain({});
  std::unique_ptr<VehicleElement> vehicle;
  test::Rig rig;
  explicit Scene(const dsl::VehicleDesc& d) {
    const BodyIndex chassis = rig.add(test::reference_chassis());
    vehicle = std::make_unique<VehicleElement>(d, *terrain, [&](const std::string&) { return chassis; });
    rig.attach(vehicle.get());
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / kH));
    for (int i = 0; i < n; ++i) rig.step(kH);
  }
  double signal(const std::string& name) {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    std::vector<double> v(names.size());
    vehicle->write_signals(rig.current(), rig.x, v);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].name == name) return v[i];
    ADD_FAILURE() << "no signal " << name;
    return NAN;
  }
  double temperature() const { return rig.x[static_cast<std::size_t>(vehicle->coolant_index())]; }
};

TEST(Coolant, ApproachesTheSteadyStateWithTimeConstantCOverG) {
  dsl::VehicleDesc d = test::reference_tractor();
  d.cooling.thermal_mass = 2.0e4;        // J/K: a small mass, a short test
  d.cooling.ambient_temperature = 373.15;  // hot: the thermostat stays fully open (G constant)
  d.cooling.initial_temperature = 380.0;
  Scene s(d);
  s.rig.inputs.throttle = 0.6;
  s.rig.pump_torque = 250.0;
  s.run(25.0);  // the engine settles (time constant ~1.6 s)
  const double w = s.signal("engine.speed");
  const double q = s.signal("engine.coolant_heat");
  // Hand: Q = 0.3 (mdot H - T_b w) from the element's fuel rate and brake torque.
  const double brake = s.signal("engine.torque");
  EXPECT_NEAR(q, 0.3 * (s.signal("fuel.rate") * 42.6e6 - brake * w), 1e-6 * q);
  const double G = 20.0 + 1500.0 * (0.2 + 0.8 * w / d.cooling.fan_speed);  // thermostat fully open
  const double T_ss = d.cooling.ambient_temperature + q / G;
  const double tau = d.cooling.thermal_mass / G;
  const double T0 = s.temperature();
  ASSERT_GT(T0, d.cooling.thermostat_full);
  const double t = 2.0 * tau;
  s.run(t);
  EXPECT_NEAR(s.signal("engine.speed"), w, 1e-5 * w);  // constant speed and load throughout
  const double expected = T_ss + (T0 - T_ss) * std::exp(-t / tau);
  std::printf("coolant: w %.1f rad/s, Q %.0f W, G %.0f W/K, tau %.2f s, T_ss %.3f K; after 2 tau %.4f K (closed form %.4f)\n",
              w, q, G, tau, T_ss, s.temperature(), expected);
  EXPECT_NEAR(s.temperature(), expected, 1e-3 * std::abs(T0 - T_ss)) << "tau " << tau << " s, T_ss " << T_ss;
  EXPECT_EQ(s.signal("engine.coolant_temperature"), s.temperature());
}

TEST(Coolant, OverheatsAtTheRateQOverCWithABlockedRadiator) {
  dsl::VehicleDesc d = test::reference_tractor();
  d.cooling.radiator_scale = 0.0;       // blocked
  d.cooling.hull_conductance = 0.0;     // and no loss through the block: dT/dt = Q / C
  d.cooling.initial_temperature = 360.0;
  Scene s(d);
  s.rig.inputs.throttle = 1.0;
  s.rig.pump_torque = 300.0;            // full fuel up to the rev limiter, which then governs the speed
  s.run(25.0);
  const double q = s.signal("engine.coolant_heat");
  ASSERT_GT(q, 10e3);
  ASSERT_GT(s.signal("engine.speed"), 200.0);
  const double T0 = s.temperature();
  s.run(30.0);
  std::printf("blocked radiator: Q %.0f W, rise in 30 s %.4f K (Q t / C = %.4f K)\n", q, s.temperature() - T0,
              q / d.cooling.thermal_mass * 30.0);
  EXPECT_NEAR(s.temperature() - T0, q / d.cooling.thermal_mass * 30.0, 1e-3 * q / d.cooling.thermal_mass * 30.0);
  // A clean radiator set at run time brings the rate down.
  s.vehicle->set_radiator_scale(1.0);
  const double T1 = s.temperature();
  s.run(5.0);
  EXPECT_LT(s.temperature() - T1, 0.5 * q / d.cooling.thermal_mass * 5.0);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
