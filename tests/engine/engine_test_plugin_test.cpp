// The engine's test cart against closed forms (it is integrated exactly, so tolerances are a few ulps
// of accumulated rounding over thousands of steps).
#include "engine/engine_test_plugin.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hudsim::engine {
namespace {

constexpr double kH = 0.0013;

EngineTestCart loaded() {
  EngineTestCart cart;
  cart.load({}, {});
  return cart;
}

void run(EngineTestCart& cart, const Controls& c, int steps, double h = kH) {
  for (int i = 0; i < steps; ++i) {
    cart.apply_controls(c);
    ASSERT_TRUE(cart.step(h).ok);
  }
}

TEST(EngineTestCart, AcceleratesFromRestAsTheClosedForm) {
  EngineTestCart cart = loaded();
  Controls c;
  c.gear_select = 1;
  c.throttle = 1.0;
  const int n = 10000;  // 13 s
  run(cart, c, n);
  const CartParams& p = cart.params();
  const double F = p.drive_force[2] - p.rolling_coeff * p.mass * p.gravity;
  const double v_inf = F / p.damping, k = p.damping / p.mass, t = n * kH;
  const double v = v_inf * (1.0 - std::exp(-k * t));
  const double x = v_inf * (t - (1.0 - std::exp(-k * t)) / k);
  EXPECT_NEAR(cart.speed(), v, 1e-12 * v);
  EXPECT_NEAR(cart.position(), x, 1e-11 * x);
  EXPECT_DOUBLE_EQ(cart.time(), t);
}

TEST(EngineTestCart, BrakesToAStopAtTheAnalyticTimeAndDistanceThenStays) {
  EngineTestCart cart = loaded();
  Controls drive;
  drive.gear_select = 1;
  drive.throttle = 1.0;
  run(cart, drive, 5000);
  const double v0 = cart.speed(), x0 = cart.position();
  ASSERT_GT(v0, 1.0);
  Controls brake;
  brake.brake = 0.3;
  const CartParams& p = cart.params();
  const double R = p.rolling_coeff * p.mass * p.gravity + 0.3 * p.brake_force;
  const double k = p.damping / p.mass, v_inf = -R / p.damping;
  const double t_stop = std::log((v0 - v_inf) / -v_inf) / k;
  const double x_stop = x0 + v_inf * t_stop + (v0 - v_inf) * (1.0 - std::exp(-k * t_stop)) / k;
  const int steps_to_stop = static_cast<int>(std::ceil(t_stop / kH));
  run(cart, brake, steps_to_stop - 1);
  EXPECT_GT(cart.speed(), 0.0);  // still rolling one step before
  run(cart, brake, 1);
  EXPECT_EQ(cart.speed(), 0.0);  // exactly at rest, no creeping backwards
  EXPECT_NEAR(cart.position(), x_stop, 1e-9);
  run(cart, brake, 1000);
  EXPECT_EQ(cart.speed(), 0.0);
  EXPECT_NEAR(cart.position(), x_stop, 1e-9);
}

TEST(EngineTestCart, StaticResistanceHoldsASmallThrottle) {
  EngineTestCart cart = loaded();
  Controls c;
  c.gear_select = 1;
  c.parking_brake = true;
  c.throttle = 1.0;  // 12 kN < 30 kN parking brake + rolling
  run(cart, c, 1000);
  EXPECT_EQ(cart.speed(), 0.0);
  EXPECT_EQ(cart.position(), 0.0);
}

TEST(EngineTestCart, ReverseGearClutchAndShifts) {
  EngineTestCart cart = loaded();
  Controls c;
  c.gear_select = -1;
  c.throttle = 1.0;
  run(cart, c, 2000);
  EXPECT_LT(cart.speed(), 0.0);
  EXPECT_EQ(cart.gear(), -1);
  EXPECT_EQ(cart.drive_force(), -cart.params().drive_force[0]);
  c = Controls{};
  c.throttle = 1.0;
  c.clutch = 1.0;
  cart.apply_controls(c);
  EXPECT_EQ(cart.drive_force(), 0.0);  // clutch pressed: no drive
  EXPECT_EQ(cart.engine_speed(), cart.params().max_engine_speed);  // free revving at full throttle
  c = Controls{};
  c.gear_up = true;
  for (int i = 0; i < 6; ++i) cart.apply_controls(c);
  EXPECT_EQ(cart.gear(), CartParams::kMaxGear);
  c = Controls{};
  c.gear_down = true;
  for (int i = 0; i < 9; ++i) cart.apply_controls(c);
  EXPECT_EQ(cart.gear(), CartParams::kMinGear);
}

TEST(EngineTestCart, SignalsHaveUnitsAndFollowTheState) {
  EngineTestCart cart = loaded();
  SignalBus bus;
  cart.register_signals(bus);
  EXPECT_EQ(bus.info(*bus.find("vehicle.speed")).unit, "m/s");
  EXPECT_EQ(bus.info(*bus.find("engine.speed")).unit, "rad/s");
  Controls c;
  c.gear_select = 2;
  c.throttle = 0.5;
  run(cart, c, 3000);
  cart.publish_signals(bus);
  EXPECT_EQ(bus.get(*bus.find("vehicle.speed")), cart.speed());
  EXPECT_EQ(bus.get(*bus.find("vehicle.gear")), 2.0);
  EXPECT_EQ(bus.get(*bus.find("engine.speed")),
            std::clamp(cart.speed() * cart.params().engine_ratio[3], cart.params().idle_speed, cart.params().max_engine_speed));
  std::vector<Pose> poses;
  cart.poses(poses);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].position[0], cart.position());
}

TEST(EngineTestCart, HashSeesEveryBitAndRejectsBadSteps) {
  EngineTestCart a = loaded(), b = loaded();
  EXPECT_EQ(a.state_hash(), b.state_hash());
  Controls c;
  c.gear_select = 1;
  c.throttle = 0.5;
  run(a, c, 100);
  c.throttle = std::nextafter(0.5, 1.0);  // one ulp more throttle
  run(b, c, 100);
  EXPECT_NE(a.state_hash(), b.state_hash());
  EXPECT_FALSE(a.step(0.0).ok);
  EXPECT_FALSE(a.step(NAN).ok);
}

}  // namespace
}  // namespace hudsim::engine
