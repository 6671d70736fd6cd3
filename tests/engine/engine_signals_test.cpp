#include "engine/engine_signals.h"

#include <gtest/gtest.h>

namespace hudsim::engine {
namespace {

SignalBus make_bus() {
  SignalBus bus;
  bus.add({"engine.speed", "rad/s", "engine crankshaft speed"}, 84.0);
  bus.add({"vehicle.speed", "m/s", "ground speed"});
  bus.add({"bucket.mass", "kg", "mass in the bucket"});
  return bus;
}

TEST(SignalBus, AddFindSetGet) {
  SignalBus bus = make_bus();
  auto id = bus.find("vehicle.speed");
  ASSERT_TRUE(id);
  EXPECT_EQ(id->index, 1u);
  EXPECT_EQ(bus.get(*bus.find("engine.speed")), 84.0);
  bus.set(*id, 3.5);
  EXPECT_EQ(bus.get(*id), 3.5);
  EXPECT_EQ(bus.values()[1], 3.5);
  EXPECT_EQ(bus.info(*id).unit, "m/s");
  EXPECT_FALSE(bus.find("vehicle.sped"));
  EXPECT_FALSE(bus.find(""));
}

TEST(SignalBus, DuplicatesAndLateRegistrationAreErrors) {
  SignalBus bus = make_bus();
  try {
    bus.add({"engine.speed", "rpm", ""});
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "duplicate signal 'engine.speed'");
  }
  bus.freeze();
  try {
    bus.add({"fuel.level", "1", ""});
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "signal bus is frozen; cannot add 'fuel.level'");
  }
  EXPECT_TRUE(bus.frozen());
}

TEST(SignalBinder, BindsOnceAndReadsByIndex) {
  SignalBus bus = make_bus();
  SignalId speed, mass;
  SignalBinder(bus, "hud gauge 'tach'").bind("engine.speed", speed, "rad/s").bind("bucket.mass", mass).check();
  EXPECT_TRUE(speed.valid());
  EXPECT_EQ(speed, *bus.find("engine.speed"));
  bus.set(mass, 250.0);
  EXPECT_EQ(bus.get(mass), 250.0);
}

TEST(SignalBinder, UnknownNamesAreReportedTogetherWithHints) {
  SignalBus bus = make_bus();
  SignalId a, b, c;
  SignalBinder binder(bus, "scenario 'sand'");
  binder.bind("engine.sped", a).bind("vehicle.speed", b, "km/h").bind("cabin.roll", c);
  EXPECT_FALSE(binder.ok());
  EXPECT_FALSE(a.valid());
  EXPECT_FALSE(b.valid());
  EXPECT_FALSE(c.valid());
  try {
    binder.check();
    FAIL();
  } catch (const SignalBindError& e) {
    EXPECT_STREQ(e.what(),
                 "scenario 'sand': unknown signal 'engine.sped' (did you mean 'engine.speed'?)\n"
                 "scenario 'sand': signal 'vehicle.speed' is in 'm/s', expected 'km/h'\n"
                 "scenario 'sand': unknown signal 'cabin.roll'");
  }
}

TEST(SignalBinder, SingleNameHelper) {
  SignalBus bus = make_bus();
  EXPECT_EQ(bind_signal(bus, "bucket.mass", "test").index, 2u);
  try {
    bind_signal(SignalBus{}, "bucket.mass", "hud");
    FAIL();
  } catch (const SignalBindError& e) {
    EXPECT_STREQ(e.what(), "hud: unknown signal 'bucket.mass' (no signals are registered)");
  }
}

}  // namespace
}  // namespace hudsim::engine
