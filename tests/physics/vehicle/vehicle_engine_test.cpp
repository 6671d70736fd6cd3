// The engine (physics/vehicle/vehicle_engine.h): governor, rev limiter, friction, fuel use,
// start/stall; and its load from the Coupling (physics_element.h): a consumer's torque of the same
// evaluation, whatever the element order.
#include "physics/vehicle/vehicle_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

// A flat 500 N m curve, friction 20 N m + 1 N m s/rad, no throttle map: the test's own table.
dsl::VehicleDesc flat_engine_tractor() {
  dsl::VehicleDesc d = test::reference_tractor();
  d.engine.full_load_torque.x = {0.0, 300.0};
  d.engine.full_load_torque.y = {500.0, 500.0};
  d.engine.friction_static = 20.0;
  d.engine.friction_viscous = 1.0;
  d.engine.friction_quadratic = 0.0;
  return d;
}

TEST(Engine, GovernorPedalAndRevLimiterByHand) {
  const dsl::VehicleDesc d = flat_engine_tractor();
  const Engine e(d.engine, d.fuel, "vehicle");
  const double idle = d.engine.idle_speed, gain = d.engine.idle_gain;
  // Above idle and below the limiter band: the pedal.
  EXPECT_DOUBLE_EQ(e.fuel_command(0.5, 150.0), 0.5);
  // Below idle: the proportional governor wins when it asks for more.
  EXPECT_DOUBLE_EQ(e.fuel_command(0.0, idle - 1.0), gain * 1.0);
  EXPECT_DOUBLE_EQ(e.fuel_command(0.1, idle - 1.0), std::max(0.1, gain * 1.0));
  // In the limiter band: linear cut to 0 at the rev limit.
  const double w = d.engine.rev_limit - 0.25 * d.engine.rev_limit_band;
  EXPECT_NEAR(e.fuel_command(1.0, w), 0.25, 1e-12);
  EXPECT_EQ(e.fuel_command(1.0, d.engine.rev_limit + 1.0), 0.0);
  EXPECT_DOUBLE_EQ(e.indicated_torque(0.5, 150.0), 250.0);
  EXPECT_DOUBLE_EQ(e.friction_torque(100.0), 100.0);
  EXPECT_DOUBLE_EQ(e.combustion_torque(0.5, 100.0), 150.0);
}

TEST(Engine, FuelRateFromBsfcOrFromARateMap) {
  dsl::VehicleDesc d = flat_engine_tractor();
  constexpr double kGkWh = 1e-3 / 3.6e6;
  d.fuel.bsfc = {{0.0, 300.0}, {0.0, 1000.0}, {250 * kGkWh, 250 * kGkWh, 250 * kGkWh, 250 * kGkWh}};
  const Engine e(d.engine, d.fuel, "vehicle");
  // 250 g/kWh at 250 N m x 150 rad/s = 37.5 kW: 9.375 kg/h.
  EXPECT_NEAR(e.fuel_flow(0.5, 150.0, 1.0), 9.375 / 3600.0, 1e-15);
  EXPECT_EQ(e.fuel_flow(0.5, 150.0, 0.0), 0.0);  // empty tank
  d.fuel.bsfc = {};
  d.fuel.fuel_rate = {{0.0, 300.0}, {0.0, 1.0}, {0.0, 0.01, 0.0, 0.01}};
  const Engine r(d.engine, d.fuel, "vehicle");
  EXPECT_DOUBLE_EQ(r.fuel_flow(0.5, 150.0, 1.0), 0.005);
}

TEST(Engine, EmptyTankAndStallStopItCrankingStartsIt) {
  const dsl::VehicleDesc d = flat_engine_tractor();
  Engine e(d.engine, d.fuel, "vehicle");
  double fuel = -1e-9;
  e.end_step(100.0, fuel);
  EXPECT_FALSE(e.running());
  EXPECT_EQ(fuel, 0.0);
  fuel = 10.0;
  e.request_start();
  EXPECT_EQ(e.starter_torque(), d.engine.starter_torque);
  e.end_step(d.engine.start_speed - 1.0, fuel);
  EXPECT_FALSE(e.running());
  e.end_step(d.engine.start_speed, fuel);
  EXPECT_TRUE(e.running());
  EXPECT_EQ(e.starter_torque(), 0.0);
  e.end_step(d.engine.stall_speed - 1e-9, fuel);
  EXPECT_FALSE(e.running());
  EXPECT_EQ(e.combustion_torque(1.0, 100.0), -e.friction_torque(100.0));  // no fuel when stopped
}

// A consumer of engine torque (as the hydraulic pump): T(t) = T0 + T1 sin(2 pi t), added in couple().
class LoadElement final : public ForceElement {
 public:
  LoadElement(double t0, double t1) : t0_(t0), t1_(t1) {}
  std::string_view name() const override { return "load"; }
  void couple(const ElementContext& ctx, std::span<const double>) override {
    ctx.coupling->engine_load_torque += t0_ + t1_ * std::sin(2.0 * 3.14159265358979323846 * ctx.t);
  }
  void evaluate(const ElementContext&, std::span<const double>, std::span<double>, Loads&) override {}

 private:
  double t0_, t1_;
};

struct EngineOnMultibody {
  std::unique_ptr<Terrain> terrain = make_terrain({});
  std::shared_ptr<VehicleElement> vehicle;
  Model model;
  State state;
  Workspace ws;
  EngineOnMultibody(const dsl::VehicleDesc& d, std::shared_ptr<ForceElement> load, bool load_first) {
    ModelBuilder b("tractor");
    const test::RigidBody chassis = test::reference_chassis();
    const int body = b.add_body("chassis", chassis.mass, Vec3::Zero(), chassis.inertia_B);
    b.add_joint("free", JointType::kFloating, 0, {}, body, {}, {0, 0, chassis.p_W.z(), 1, 0, 0, 0});
    vehicle = std::make_shared<VehicleElement>(d, *terrain, [&](const std::string&) { return BodyIndex{body}; });
    if (load_first) b.add_element(load);
    b.add_element(vehicle);
    if (!load_first) b.add_element(load);
    model = b.build();
    state = make_state(model);
    ws = make_workspace(model);
    ws.inputs.throttle = 0.5;
  }
  double engine_speed() const { return state.x[model.element_state_start[vehicle_index()]]; }
  std::size_t vehicle_index() const { return model.elements[0].get() == vehicle.get() ? 0 : 1; }
};

TEST(Engine, PumpLoadOfTheSameEvaluationWhateverTheElementOrder) {
  // A load varying along the step: with a one-stage lag the two orders would differ.
  auto run = [](bool load_first) {
    EngineOnMultibody s(flat_engine_tractor(), std::make_shared<LoadElement>(130.0, 50.0), load_first);
    const Status st = simulate_until(s.model, s.state, s.ws, 3.0);
    EXPECT_TRUE(st.ok()) << describe(s.model, st);
    return s.engine_speed();
  };
  const double a = run(true), b = run(false);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << a << " vs " << b;
}

TEST(Engine, ConstantPumpLoadSettlesWhereIndicatedMinusFrictionEqualsTheLoad) {
  // Fuel command 0.5 (pedal, above idle, below the limiter): 0.5 x 500 - (20 + 1 w) = T.
  const double load = 130.0;
  const double expected = (0.5 * 500.0 - 20.0 - load) / 1.0;  // 100 rad/s
  EngineOnMultibody s(flat_engine_tractor(), std::make_shared<LoadElement>(load, 0.0), false);
  // Engine + clutch disc in neutral: time constant (1.5 + 0.08) kg m^2 / 1 N m s = 1.58 s.
  const Status st = simulate_until(s.model, s.state, s.ws, 25.0);
  ASSERT_TRUE(st.ok()) << describe(s.model, st);
  EXPECT_NEAR(s.engine_speed(), expected, 1e-4);
  EXPECT_TRUE(s.vehicle->engine_running());
}

}  // namespace
}  // namespace hudsim::physics::vehicle
