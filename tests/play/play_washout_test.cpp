// The washout filter against its transfer functions: for a step input held between samples, the
// exactly discretised critically damped filters equal the continuous step responses at the sample
// times, y_lp(t) = 1 - (1 + w t) e^{-w t} and y_hp(t) = (1 - w t) e^{-w t}; the tilt coordination is
// asin of the low-passed specific force over g, held under its rate limit; the limits hold.
#include "tools/play/play_washout.h"

#include <gtest/gtest.h>

#include <cmath>

using hudsim::play::CriticalSecondOrder;
using hudsim::play::MotionInput;
using hudsim::play::Washout;

TEST(Washout, TheSecondOrderFilterIsItsTransferFunctionAtTheSamples) {
  const double w = 2.0 * M_PI * 0.5, T = 0.01;
  CriticalSecondOrder f(w, T);
  double worst_lp = 0, worst_hp = 0;
  for (int n = 1; n <= 1000; ++n) {
    f.step(1.0);
    const double t = n * T;
    worst_lp = std::max(worst_lp, std::fabs(f.low() - (1.0 - (1.0 + w * t) * std::exp(-w * t))));
    worst_hp = std::max(worst_hp, std::fabs(f.high(1.0) - (1.0 - w * t) * std::exp(-w * t)));
  }
  EXPECT_LT(worst_lp, 1e-12);
  EXPECT_LT(worst_hp, 1e-12);
}

TEST(Washout, AStepInRollIsAnOnsetCueThatWashesOut) {
  hudsim::dsl::MotionDesc d;  // 0.3 Hz onset corner, limits far away
  d.rate_limit = 100.0, d.roll_limit = 0.8;
  const double T = 0.01, w = 2.0 * M_PI * d.onset_cutoff;
  Washout washout(d, T);
  MotionInput in;
  washout.step(in);  // at rest, level
  in.roll = 0.05;    // the cabin rolls 0.05 rad and stays there
  double worst = 0;
  for (int n = 1; n <= 2000; ++n) {
    const auto s = washout.step(in);
    const double t = n * T;
    worst = std::max(worst, std::fabs(s.roll - 0.05 * (1.0 - w * t) * std::exp(-w * t)));
    if (n == 2000) EXPECT_NEAR(s.roll, 0.0, 1e-6);  // washed out after 20 s
    EXPECT_EQ(s.pitch, 0.0);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Washout, SustainedAccelerationIsATiltUnderItsRateLimit) {
  hudsim::dsl::MotionDesc d;
  d.tilt_rate_limit = 10.0;  // out of the way: the tilt follows asin(lp(f) / g)
  d.rate_limit = 100.0;
  const double T = 0.01, w = 2.0 * M_PI * d.tilt_cutoff;
  Washout washout(d, T);
  MotionInput in;
  washout.step(in);
  in.f_x = 1.5;  // m/s^2 forward, sustained
  double worst = 0, last = 0;
  for (int n = 1; n <= 1000; ++n) {
    const auto s = washout.step(in);
    const double t = n * T;
    const double lp = 1.5 * (1.0 - (1.0 + w * t) * std::exp(-w * t));
    worst = std::max(worst, std::fabs(s.pitch - std::asin(lp / 9.81)));
    last = s.pitch;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(last, std::asin(1.5 / 9.81), 1e-6);  // the sustained tilt
  // With the default 3 deg/s the tilt ramps no faster than that.
  Washout slow(hudsim::dsl::MotionDesc{}, T);
  slow.step({});
  double prev = 0;
  for (int n = 1; n <= 500; ++n) {
    const auto s = slow.step(in);
    EXPECT_LE(s.pitch - prev, hudsim::dsl::MotionDesc{}.tilt_rate_limit * T + 1e-15);
    prev = s.pitch;
  }
}

TEST(Washout, TheOutputStaysInsideTheRateAndAngleLimits) {
  hudsim::dsl::MotionDesc d;
  const double T = 0.01;
  Washout washout(d, T);
  washout.step({});
  MotionInput in;
  in.roll = 0.5, in.pitch = -0.6, in.f_x = -9.0, in.f_y = 30.0;  // a crash
  double roll = 0, pitch = 0;
  for (int n = 1; n <= 1000; ++n) {  // the tilt reaches the roll limit after about 5 s at 3 deg/s
    const auto s = washout.step(in);
    EXPECT_LE(std::fabs(s.roll - roll), d.rate_limit * T + 1e-12);
    EXPECT_LE(std::fabs(s.pitch - pitch), d.rate_limit * T + 1e-12);
    EXPECT_LE(std::fabs(s.roll), d.roll_limit);
    EXPECT_LE(std::fabs(s.pitch), d.pitch_limit);
    EXPECT_NEAR(s.roll_rate, (s.roll - roll) / T, 1e-9);
    roll = s.roll, pitch = s.pitch;
  }
  EXPECT_DOUBLE_EQ(std::fabs(roll), d.roll_limit);  // held at the limit
}
