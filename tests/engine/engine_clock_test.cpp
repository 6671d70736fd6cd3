// Statistics and pacing semantics. How accurately the clock paces is measured in
// tests/bench/engine_pacing_bench.cpp, not asserted here.
#include "engine/engine_clock.h"

#include <gtest/gtest.h>

namespace hudsim::engine {
namespace {

TEST(DurationStats, MinMedianP99Max) {
  std::vector<std::int64_t> v;
  for (int i = 1000; i >= 1; --i) v.push_back(i);  // 1..1000, unsorted
  DurationStats s = duration_stats(v);
  EXPECT_EQ(s.count, 1000);
  EXPECT_EQ(s.min_ns, 1);
  EXPECT_EQ(s.max_ns, 1000);
  EXPECT_EQ(s.median_ns, 500);  // (500 + 501) / 2 in integer ns
  EXPECT_EQ(s.p99_ns, 990);     // nearest rank: ceil(0.99 * 1000) = 990th value
  EXPECT_DOUBLE_EQ(s.mean_ns, 500.5);
  EXPECT_EQ(duration_stats({7}).p99_ns, 7);
  EXPECT_EQ(duration_stats({}).count, 0);
  EXPECT_EQ(duration_stats({1, 2, 3}).median_ns, 2);
}

TEST(StepTimer, CountsOverrunsOfH) {
  StepTimer t;
  t.reserve(4);
  const auto us = [](int n) { return std::chrono::microseconds(n); };
  t.record(us(100));
  t.record(us(1300));  // exactly h: not an overrun
  t.record(us(1301));
  t.record(us(5000));
  t.record(us(9999));  // beyond the reservation: dropped, never allocates
  TimingSummary s = t.summarize(ClockMode::kHeadless, 0.0013, 1.0, 2.0);
  EXPECT_EQ(s.step.count, 4);
  EXPECT_EQ(s.overruns, 2);
  EXPECT_EQ(s.step.max_ns, 5000000);
  EXPECT_EQ(s.format(),
            "step compute time over 4 steps of h = 1.3 ms: min 100.00 us, median 1300.50 us, p99 5000.00 us, "
            "max 5000.00 us, mean 1925.25 us\n"
            "overruns of h: 2 of 4 steps\n"
            "simulated 2 s in 1 s of wall time (2.0x real time, headless)\n");
}

// A run (or a recording) claiming 2^40 steps reserves a bounded timer, not 16 TB.
TEST(StepTimer, ReservesAtMostKMaxTimedSteps) {
  StepTimer t;
  t.reserve(std::int64_t{1} << 40);
  EXPECT_LE(t.samples().capacity(), static_cast<std::size_t>(kMaxTimedSteps) + 16);
  for (int i = 0; i < 3; ++i) t.record(std::chrono::nanoseconds(100));
  EXPECT_EQ(t.samples().size(), 3u);
  t.reserve(100);
  EXPECT_TRUE(t.samples().empty());
}

TEST(PacingClock, AStepTooLargeForNanosecondsIsNamed) {
  try {
    PacingClock clock(1e300);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "clock: step h = 1e+300 s is longer than an hour");
  }
}

TEST(PacingClock, BoundariesComeFromTheStepCounterAndWaitsAreNeverEarly) {
  PacingClock clock(0.0013);
  EXPECT_EQ(clock.h_ns(), std::chrono::nanoseconds(1300000));
  clock.start();
  EXPECT_EQ(clock.boundary(1000) - clock.boundary(0), std::chrono::nanoseconds(1300000000));
  for (int n = 1; n <= 3; ++n) {
    auto late = clock.wait_for_boundary(n);
    EXPECT_GE(late.count(), 0);
    EXPECT_GE(MonoClock::now(), clock.boundary(n));
  }
  // A boundary in the past returns at once, reporting how late it is.
  EXPECT_GT(clock.wait_for_boundary(0), std::chrono::milliseconds(3));
  EXPECT_THROW(PacingClock(0.0), std::invalid_argument);
  EXPECT_THROW(PacingClock(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace hudsim::engine
