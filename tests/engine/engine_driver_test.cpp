#include "engine/engine_driver.h"

#include <gtest/gtest.h>

namespace hudsim::engine {
namespace {

TEST(ScriptedDriver, BindsVehicleSpeedOrFailsClearly) {
  ScriptedDriver d;
  SignalBus empty;
  try {
    d.bind(empty);
    FAIL();
  } catch (const SignalBindError& e) {
    EXPECT_STREQ(e.what(), "built-in driver: unknown signal 'vehicle.speed' (no signals are registered)");
  }
  Controls c;
  EXPECT_THROW(d.fill(0, 0.0, empty, c), std::logic_error);  // unbound
  SignalBus wrong_unit;
  wrong_unit.add({"vehicle.speed", "km/h", ""});
  EXPECT_THROW(d.bind(wrong_unit), SignalBindError);
}

TEST(ScriptedDriver, FollowsItsProgrammeAndClosesTheLoopOnSpeed) {
  ScriptedDriver d;
  SignalBus bus;
  SignalId v = bus.add({"vehicle.speed", "m/s", ""});
  d.bind(bus);
  Controls c;
  d.fill(0, 0.5, bus, c);
  EXPECT_TRUE(c.parking_brake);
  EXPECT_EQ(c.gear_select, 0);
  d.fill(1, 1.5, bus, c);
  EXPECT_EQ(c.gear_select, 1);
  EXPECT_DOUBLE_EQ(c.throttle, 0.3);
  bus.set(v, 5.0);
  d.fill(2, 3.0, bus, c);
  EXPECT_DOUBLE_EQ(c.throttle, 0.3);  // at the target: feed-forward only
  bus.set(v, 4.0);
  d.fill(3, 3.9999, bus, c);
  EXPECT_DOUBLE_EQ(c.throttle, 0.8);
  EXPECT_FALSE(c.gear_up);
  d.fill(4, 4.0, bus, c);
  EXPECT_TRUE(c.gear_up);  // the one upshift
  d.fill(5, 4.0013, bus, c);
  EXPECT_FALSE(c.gear_up);
  d.fill(6, 11.0, bus, c);
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_EQ(c.brake, 0.5);
  bus.set(v, 0.0);
  d.fill(7, 13.5, bus, c);
  EXPECT_EQ(c.gear_select, -1);
  d.fill(8, 15.0, bus, c);
  EXPECT_DOUBLE_EQ(c.throttle, 1.0);  // 0.3 + 0.5 * 2, clamped to 1
  d.fill(9, 19.0, bus, c);
  EXPECT_TRUE(c.parking_brake);
  EXPECT_EQ(c.gear_select, 0);
}

}  // namespace
}  // namespace hudsim::engine
