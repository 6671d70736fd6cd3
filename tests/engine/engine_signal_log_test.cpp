#include "engine/engine_signal_log.h"

#include <gtest/gtest.h>

namespace hudsim::engine {
namespace {

TEST(SignalLog, SamplesBoundSignalsIntoItsBuffer) {
  SignalBus bus;
  SignalId a = bus.add({"a.x", "m", ""});
  bus.add({"b.y", "1", ""});
  SignalLog log(bus, {"a.x"});
  log.reserve(2);
  StepContext ctx;
  ctx.bus = &bus;
  ctx.h = 0.5;
  for (int n = 0; n < 3; ++n) {
    bus.set(a, n * 1.5);
    ctx.step = n;
    log.update(ctx);
  }
  EXPECT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.dropped(), 1u);
  EXPECT_EQ(log.csv(), "t [s],a.x [m]\n0.5,0\n1,1.5\n");
  EXPECT_THROW(SignalLog(bus, {"a.y"}), SignalBindError);
  SignalLog all(bus, {});
  all.reserve(1);
  all.update(ctx);
  EXPECT_EQ(all.csv(), "t [s],a.x [m],b.y [1]\n1.5,3,0\n");
}

}  // namespace
}  // namespace hudsim::engine
