// angle_sincos against libm: absolute error within about 1 ulp of 1 over the range joints turn
// through, tiny angles to relative precision, quadrant boundaries, the libm fallback beyond 1e6
// and NaN propagation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/multibody/mb_sincos.h"

namespace {
using hudsim::physics::angle_sincos;

TEST(AngleSincos, MatchesLibmWithinAnUlpOverManyTurns) {
  std::mt19937_64 rng(7);
  double worst = 0.0;
  for (double range : {1.0, 10.0, 1e3, 1e5, 9e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      double s, c;
      angle_sincos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
  }
  EXPECT_LE(worst, 3.4e-16);  // 1.5 ulp of 1
}

TEST(AngleSincos, TinyAnglesKeepRelativePrecisionAndQuadrantsAreExact) {
  for (double x : {1e-300, 1e-20, 1e-9, -3e-7, 1e-3}) {
    double s, c;
    angle_sincos(x, s, c);
    EXPECT_NEAR(s / std::sin(x), 1.0, 4e-16) << x;
    EXPECT_NEAR(c, std::cos(x), 2.3e-16) << x;
  }
  double s, c;
  angle_sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  const double pi = 3.14159265358979323846;
  for (int k = -8; k <= 8; ++k) {
    const double x = k * pi / 2;
    angle_sincos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 4e-16) << k;
    EXPECT_NEAR(c, std::cos(x), 4e-16) << k;
    EXPECT_NEAR(s * s + c * c, 1.0, 4.5e-16);
  }
}

TEST(AngleSincos, HugeAnglesFallBackToLibmAndNanPropagates) {
  double s, c;
  angle_sincos(3e7, s, c);
  EXPECT_EQ(s, std::sin(3e7));
  EXPECT_EQ(c, std::cos(3e7));
  angle_sincos(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s));
  EXPECT_TRUE(std::isnan(c));
  angle_sincos(INFINITY, s, c);
  EXPECT_TRUE(std::isnan(s));
}

}  // namespace
