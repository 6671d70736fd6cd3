// sin and cos of a joint angle together, for the revolute-type joints (every RK4 stage needs one
// pair per revolute; libm's sincos is about half of the position pass of a small mechanism).
// Cody-Waite reduction by pi/2 in three parts, then the classic minimax polynomials on
// [-pi/4, pi/4] (the coefficients of fdlibm's kernels). Error below 2 ulp for |x| < 1e6 (tested
// against libm); larger angles fall back to libm. Pure IEEE arithmetic (no fast-math), so the
// result is deterministic.
#pragma once

#include <cmath>

namespace hudsim::physics {

inline void angle_sincos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e6)) {  // also NaN: libm propagates it
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // k = nearest integer to x 2/pi, by the 1.5 * 2^52 rounding trick (round to nearest even).
  constexpr double kShift = 6755399441055744.0;
  const double kd = (x * 0.63661977236758134308 + kShift) - kShift;
  // pi/2 = p1 + p2 + p3, p1 and p2 with 33 significant bits: k * p1 and k * p2 are exact.
  constexpr double p1 = 1.57079632673412561417e+00, p2 = 6.07710050630396597660e-11,
                   p3 = 2.02226624879595063154e-21;
  const double r = ((x - kd * p1) - kd * p2) - kd * p3;
  const double z = r * r;
  const double sr = r + r * z * (-1.66666666666666324348e-01 +
                                 z * (8.33333333332248946124e-03 +
                                      z * (-1.98412698298579493134e-04 +
                                           z * (2.75573137070700676789e-06 +
                                                z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double cr = 1.0 - 0.5 * z +
                    z * z * (4.16666666666666019037e-02 +
                             z * (-1.38888888888741095749e-03 +
                                  z * (2.48015872894767294178e-05 +
                                       z * (-2.75573143513906633035e-07 +
                                            z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  switch (static_cast<long long>(kd) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace hudsim::physics
