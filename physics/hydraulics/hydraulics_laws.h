// Constitutive laws of the lumped-fluid hydraulics (paper Sect. II-B), as small pure functions so
// that tests can check each against its closed form.
#pragma once

#include <algorithm>
#include <cmath>

namespace hudsim::physics::hydraulics {

// Square-root law of Eq (11) without the opening: f(dp) = sgn(dp) sqrt(|dp|), regularised to a laminar
// (linear) law for |dp| << dp_tr so that its slope stays finite at dp = 0:
//   f(dp) = dp / (dp^2 + dp_tr^2)^(1/4);  f -> sgn(dp) sqrt(|dp|) (1 - dp_tr^2 / (4 dp^2)) for |dp| >> dp_tr.
struct FlowAndSlope {
  double q = 0.0;      // flow per unit flow constant
  double dq_dp = 0.0;  // derivative with respect to dp
};

inline FlowAndSlope turbulent_flow(double dp, double dp_tr) {
  const double s = dp * dp + dp_tr * dp_tr;
  const double r4 = std::sqrt(std::sqrt(s));  // s^(1/4)
  FlowAndSlope out;
  out.q = dp / r4;
  out.dq_dp = (0.5 * dp * dp + dp_tr * dp_tr) / (s * r4);  // (dp^2/2 + dp_tr^2) / s^(5/4)
  return out;
}

// Effective bulk modulus with entrained air and wall compliance:
//   1/B_e = 1/B_oil + 1/B_wall + X(p) / (n p_abs),  X(p) = X0 (p_atm / p_abs)^(1/n).
struct BulkModulusLaw {
  double oil = 1.5e9;
  double wall = 0.0;          // 0 = rigid
  double air_fraction = 0.0;  // X0 at atmospheric pressure
  double polytropic = 1.4;
  double p_atm = 101325.0;

  double operator()(double p_gauge) const {
    double compliance = 1.0 / oil;
    if (wall > 0.0) compliance += 1.0 / wall;
    if (air_fraction > 0.0) {
      const double p_abs = std::max(p_gauge + p_atm, 1.0e3);
      const double x = air_fraction * std::pow(p_atm / p_abs, 1.0 / polytropic);
      compliance += x / (polytropic * p_abs);
    }
    return 1.0 / compliance;
  }
  // Volume swallowed per unit volume from 0 to p: G(p) = int_0^p dp'/B_e(p')
  //   = p (1/B_oil + 1/B_wall) + X0 (1 - (p_atm / p_abs)^(1/n))   (closed form).
  double swallowed(double p_gauge) const {
    double g = p_gauge / oil;
    if (wall > 0.0) g += p_gauge / wall;
    if (air_fraction > 0.0) {
      const double p_abs = std::max(p_gauge + p_atm, 1.0e3);
      g += air_fraction * (1.0 - std::pow(p_atm / p_abs, 1.0 / polytropic));
    }
    return g;
  }
  // Energy stored per unit volume at p: W(p) = int_0^p p'/B_e(p') dp' = p G(p) - int_0^p G, in closed
  // form with r = p_atm / p_abs, a = r^(1/n):
  //   W = p^2 (1/B_oil + 1/B_wall) / 2 + X0 (p_atm n/(n-1) (a/r - 1) - p a)      (n != 1)
  //   W = p^2 (1/B_oil + 1/B_wall) / 2 + X0 p_atm (ln(1/r) + r - 1)              (n = 1)
  // Below the law's 1 kPa absolute floor the compliance C_f is constant: W(p_f) + C_f (p^2 - p_f^2) / 2.
  double stored(double p_gauge) const {
    double c0 = 1.0 / oil;
    if (wall > 0.0) c0 += 1.0 / wall;
    const double w = 0.5 * p_gauge * p_gauge * c0;
    if (air_fraction <= 0.0) return w;
    constexpr double kFloor = 1.0e3;  // Pa absolute, as in operator()
    const double p_abs = p_gauge + p_atm;
    if (p_abs < kFloor) {
      const double p_f = kFloor - p_atm;
      return stored(p_f) + 0.5 * (p_gauge * p_gauge - p_f * p_f) / (*this)(p_f);
    }
    const double r = p_atm / p_abs, n = polytropic;
    if (std::abs(n - 1.0) < 1e-9) return w + air_fraction * p_atm * (-std::log(r) + r - 1.0);
    const double a = std::pow(r, 1.0 / n);
    return w + air_fraction * (p_atm * n / (n - 1.0) * (a / r - 1.0) - p_gauge * a);
  }
  bool constant() const { return air_fraction <= 0.0; }
};

// Seal friction, Stribeck-Tustin with a tanh-smoothed sign (opposes the rod velocity v):
//   F_mu = (F_c + (F_s - F_c) exp(-(v/v_s)^2)) tanh(v / v_t) + b v.
struct SealFriction {
  double coulomb = 0.0;
  double stiction = 0.0;
  double stribeck_velocity = 0.01;
  double tanh_velocity = 1e-3;
  double viscous = 0.0;

  double operator()(double v) const {
    const double vs = v / stribeck_velocity;
    const double level = coulomb + (stiction - coulomb) * std::exp(-vs * vs);
    return level * std::tanh(v / tanh_velocity) + viscous * v;
  }
};

}  // namespace hudsim::physics::hydraulics
