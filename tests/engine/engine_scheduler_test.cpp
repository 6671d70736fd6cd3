#include "engine/engine_scheduler.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hudsim::engine {
namespace {

StepContext at(std::int64_t n, double h) {
  StepContext c;
  c.step = n;
  c.t = static_cast<double>(n) * h;
  c.h = h;
  return c;
}

TEST(Scheduler, RatesInHzBecomeStepPeriods) {
  const double h = 0.0013;
  EXPECT_EQ(Rate::every(1).period(h), 1);
  EXPECT_EQ(Rate::every(7).period(h), 7);
  EXPECT_EQ(Rate::hz(60).period(h), 13);    // 1 / (60 * 0.0013) = 12.82
  EXPECT_EQ(Rate::hz(100).period(h), 8);    // 7.69
  EXPECT_EQ(Rate::hz(1000).period(h), 1);   // faster than the step: every step
  EXPECT_EQ(Rate::hz(1.0 / 0.0013).period(h), 1);
  EXPECT_EQ(Rate::hz(0.5).period(h), 1538);  // 1538.46
  EXPECT_THROW(Rate::hz(0).period(h), std::invalid_argument);
  EXPECT_THROW(Rate::hz(-3).period(h), std::invalid_argument);
  EXPECT_THROW(Rate::every(-2).period(h), std::invalid_argument);
}

TEST(Scheduler, EachSystemRunsAtItsRateForAWholeRun) {
  const double h = 0.0013;
  Scheduler s(h);
  std::vector<std::int64_t> physics, sensors, hud, record;
  s.add({"physics", Stage::kPhysics, Rate::every(1)}, [&](const StepContext& c) { physics.push_back(c.step); });
  s.add({"sensors", Stage::kSensors, Rate::every(4), 1}, [&](const StepContext& c) { sensors.push_back(c.step); });
  s.add({"hud", Stage::kHud, Rate::hz(60)}, [&](const StepContext& c) { hud.push_back(c.step); });
  s.add({"record", Stage::kRecord, Rate::hz(100)}, [&](const StepContext& c) { record.push_back(c.step); });
  const std::int64_t steps = 10000;
  for (std::int64_t n = 0; n < steps; ++n) s.run_step(at(n, h));
  EXPECT_EQ(physics.size(), 10000u);
  EXPECT_EQ(sensors.size(), 2500u);   // n = 1, 5, 9, ...
  EXPECT_EQ(hud.size(), 770u);        // ceil(10000 / 13)
  EXPECT_EQ(record.size(), 1250u);    // 10000 / 8
  EXPECT_EQ(sensors.front(), 1);
  for (std::size_t i = 1; i < hud.size(); ++i) EXPECT_EQ(hud[i] - hud[i - 1], 13);
  EXPECT_EQ(s.run_count("hud"), 770);
  EXPECT_NEAR(s.effective_rate("hud"), 59.17, 0.01);
  EXPECT_DOUBLE_EQ(s.effective_rate("record"), 1.0 / (8 * h));
}

TEST(Scheduler, RunsInDeclaredOrder) {
  Scheduler s(0.001);
  std::string order;
  s.add({"a", Stage::kInput}, [&](const StepContext&) { order += 'a'; });
  s.add({"b", Stage::kPhysics}, [&](const StepContext&) { order += 'b'; });
  s.add({"c", Stage::kPhysics}, [&](const StepContext&) { order += 'c'; });
  s.add({"d", Stage::kHud, Rate::every(2)}, [&](const StepContext&) { order += 'd'; });
  for (int n = 0; n < 3; ++n) s.run_step(at(n, 0.001));
  EXPECT_EQ(order, "abcdabcabcd");
}

TEST(Scheduler, RejectsOutOfOrderStagesDuplicatesAndBadPhases) {
  Scheduler s(0.001);
  s.add({"hud", Stage::kHud}, [](const StepContext&) {});
  try {
    s.add({"physics", Stage::kPhysics}, [](const StepContext&) {});
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "system 'physics' (stage physics) declared after 'hud' (stage hud): stages must be declared in order");
  }
  EXPECT_THROW(s.add({"hud", Stage::kHud}, [](const StepContext&) {}), std::logic_error);
  try {
    s.add({"rec", Stage::kRecord, Rate::every(4), 4}, [](const StepContext&) {});
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "system 'rec': phase 4 is outside 0..3");
  }
  try {
    s.add({"slow", Stage::kRecord, Rate::hz(0)}, [](const StepContext&) {});
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "system 'slow': rate: 0 Hz is not a positive finite rate");
  }
  EXPECT_THROW(Scheduler(0.0), std::invalid_argument);
  EXPECT_THROW(s.period("nope"), std::out_of_range);
}

TEST(Scheduler, TimeIsComputedFromTheStepCounter) {
  // t = n h exactly as the product of two doubles, never a running sum: after a million steps the
  // accumulated sum drifts, the product does not.
  const double h = 0.0013;
  double sum = 0.0;
  const std::int64_t n = 1000000;
  for (std::int64_t i = 0; i < n; ++i) sum += h;
  const double product = static_cast<double>(n) * h;
  EXPECT_DOUBLE_EQ(product, 1300.0);
  EXPECT_NE(sum, product);  // why the engine never accumulates
  Scheduler s(h);
  double seen = -1;
  s.add({"probe", Stage::kSensors}, [&](const StepContext& c) { seen = c.t; });
  s.run_step(at(n, h));
  EXPECT_EQ(seen, product);
}

TEST(Scheduler, DescribeListsTheOrder) {
  Scheduler s(0.0013);
  s.add({"physics", Stage::kPhysics}, [](const StepContext&) {});
  s.add({"hud", Stage::kHud, Rate::hz(60)}, [](const StepContext&) {});
  EXPECT_EQ(s.describe(),
            " 1. physics          physics  every     1 steps (769.2 Hz)\n"
            " 2. hud              hud      every    13 steps (59.17 Hz)\n");
}

}  // namespace
}  // namespace hudsim::engine
