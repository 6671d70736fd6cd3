// sin and cos together for the analytic terrain's undulations, without libm: the tires and the
// contact points query the ground hundreds of times a step, and glibc's sin/cos set and restore
// the rounding mode on every call (a third of their cost). Arithmetic only, so the results are the
// same on every machine and C library.
//
// Reduction: x = n pi/2 + r with n = round(2x/pi) and pi/2 split in three parts (Cody-Waite), |r| <=
// pi/4; then Taylor series of sin r (to r^17) and cos r (to r^18), whose truncation error at pi/4
// is below 5e-17, evaluated by Horner in r^2; the quadrant n mod 4 picks the signs. Accurate to a
// few ulp for |x| < 1e5 (ground coordinates times 2 pi / wavelength); beyond that, libm.
#pragma once

#include <cmath>

namespace hudsim::physics::vehicle {

inline void sincos_terrain(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x), c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  // pi/2 = p1 + p2 + p3: p1, p2 with 33 significant bits (so n p1, n p2 are exact for |n| < 2^20).
  constexpr double p1 = 1.5707963267341256;
  constexpr double p2 = 6.077100506303966e-11;
  constexpr double p3 = 2.0222662487959506e-21;
  const double n = std::nearbyint(x * kTwoOverPi);
  const double r = ((x - n * p1) - n * p2) - n * p3;
  const double z = r * r;
  // 1/k! for the odd and even k.
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0, s9 = 1.0 / 362880.0,
                   s11 = -1.0 / 39916800.0, s13 = 1.0 / 6227020800.0, s15 = -1.0 / 1307674368000.0,
                   s17 = 1.0 / 355687428096000.0;
  constexpr double c2 = -1.0 / 2.0, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0, c10 = -1.0 / 3628800.0,
                   c12 = 1.0 / 479001600.0, c14 = -1.0 / 87178291200.0, c16 = 1.0 / 20922789888000.0,
                   c18 = -1.0 / 6402373705728000.0;
  const double sr = r + r * z * (s3 + z * (s5 + z * (s7 + z * (s9 + z * (s11 + z * (s13 + z * (s15 + z * s17)))))));
  const double cr = 1.0 + z * (c2 + z * (c4 + z * (c6 + z * (c8 + z * (c10 + z * (c12 + z * (c14 + z * (c16 + z * c18))))))));
  switch (static_cast<long long>(n) & 3) {
    case 0: s = sr, c = cr; break;
    case 1: s = cr, c = -sr; break;
    case 2: s = -sr, c = -cr; break;
    default: s = -cr, c = sr; break;
  }
}

}  // namespace hudsim::physics::vehicle
