// The lumped LuGre tire friction model (paper Eqs 20-22) with two bristle states (longitudinal x,
// lateral y) and the contact-patch term of Canudas-de-Wit & Tsiotras (1999):
//
//   zdot_i = v_r,i - (sigma0_i |v_r| / (theta g(|v_r|)) + kappa R |omega|) z_i            (Eq 21 + patch)
//   F_i    = (sigma0_i z_i + sigma1 zdot_i + sigma2 v_r,i) F_n                            (Eq 20)
//   g(v)   = mu_c + (mu_s - mu_c) exp(-sqrt(|v| / v_s))                                   (Eq 22)
//
// v_r = (R omega - v_x, -v_y) is the velocity of the ground relative to the tread (positive when
// driving) and |v_r| its norm (combined slip: the friction limit is a circle). theta = 1/friction
// scales the surface (Canudas-de-Wit's road-condition parameter).
//
// Why the patch term. The paper's Eq (21) is the point-contact LuGre model: at pure rolling
// (v_r = 0) it keeps any bristle deflection for ever, and in steady state it gives the full
// friction force g for any nonzero slip velocity, i.e. no slip stiffness. The 1999 lumped model
// averages the distributed bristles over the patch, whose tread is renewed at the rolling speed
// R |omega|; this adds -kappa R |omega| z. Matching the small-slip steady state of the distributed
// model with a uniform normal load gives kappa = 2 / L (derivation in vehicle_lugre.cpp), i.e. a
// slip stiffness sigma0 L / 2 F_n. kappa = 0 recovers the paper's Eq (21) exactly.
//
// Stiffness at h = 1.3 ms. The relaxation rate a = sigma0 |v_r| / g + kappa R |omega| reaches
// 1e3 1/s when sliding at 10 m/s. bristle_rate() returns the linearly implicit (backward Euler in
// z) rate zdot = (v_r - a z) / (1 + h a): the same steady state, and for any explicit integrator
// the scaled eigenvalue -a / (1 + h a) stays inside (-1/h, 0].
#pragma once

#include <cmath>

namespace hudsim::physics::vehicle {

struct LuGreParams {
  double sigma0 = 40.0;          // 1/m (longitudinal)
  double sigma0_lateral = 40.0;  // 1/m
  double sigma1 = 4.9487;        // s/m
  double sigma2 = 0.0018;        // s/m
  double mu_c = 0.5;
  double mu_s = 0.9;
  double v_s = 12.5;             // m/s
  double kappa = 8.0;            // 1/m (2 / L for L = 0.25 m)
};

// Stribeck curve, Eq (22), scaled by the surface friction factor.
inline double stribeck(const LuGreParams& p, double speed, double friction = 1.0) {
  return friction * (p.mu_c + (p.mu_s - p.mu_c) * std::exp(-std::sqrt(std::abs(speed) / p.v_s)));
}

struct LuGreInput {
  double vr_x = 0.0, vr_y = 0.0;  // m/s, ground relative to tread
  double roll_speed = 0.0;        // R |omega|, m/s
  double friction = 1.0;          // surface factor (1/theta)
};

struct LuGreOutput {
  double zdot_x = 0.0, zdot_y = 0.0;  // m/s
  double mu_x = 0.0, mu_y = 0.0;      // force per unit normal force
  double a = 0.0;                     // relaxation rate, 1/s (longitudinal)
};

// A frictionless surface (friction factor 0, g = 0): Eq (21)'s relaxation rate sigma0 |v_r| / g is
// infinite, so the bristles carry nothing. The tire transmits no tangential force (mu = 0, also no
// viscous sigma2 term) and the bristles relax to 0 with the 20 ms time constant the tire uses when
// airborne (implicit in h), so that the deflection built on a gripping surface does not jump.
// As friction -> 0+ the force tends to sigma2 v_r, a jump of at most sigma2 |v_r| (0.02 at 10 m/s).
inline constexpr double kBristleRelaxRate = 50.0;  // 1/s
inline LuGreOutput lugre_frictionless(double z_x, double z_y, double h) {
  LuGreOutput out;
  out.a = kBristleRelaxRate;
  out.zdot_x = -kBristleRelaxRate * z_x / (1.0 + h * kBristleRelaxRate);
  out.zdot_y = -kBristleRelaxRate * z_y / (1.0 + h * kBristleRelaxRate);
  return out;
}

// Bristle rates and normalised forces for states z = (z_x, z_y). h > 0 applies the linearly
// implicit scaling described above; h = 0 gives the plain ODE right-hand side. A surface friction
// of 0 gives lugre_frictionless().
inline LuGreOutput lugre_evaluate(const LuGreParams& p, const LuGreInput& in, double z_x, double z_y, double h) {
  const double speed = std::hypot(in.vr_x, in.vr_y);
  const double g = stribeck(p, speed, in.friction);
  if (!(g > 0.0)) return lugre_frictionless(z_x, z_y, h);
  const double patch = p.kappa * std::abs(in.roll_speed);
  const double a_x = p.sigma0 * speed / g + patch;
  const double a_y = p.sigma0_lateral * speed / g + patch;
  LuGreOutput out;
  out.a = a_x;
  out.zdot_x = (in.vr_x - a_x * z_x) / (1.0 + h * a_x);
  out.zdot_y = (in.vr_y - a_y * z_y) / (1.0 + h * a_y);
  out.mu_x = p.sigma0 * z_x + p.sigma1 * out.zdot_x + p.sigma2 * in.vr_x;
  out.mu_y = p.sigma0_lateral * z_y + p.sigma1 * out.zdot_y + p.sigma2 * in.vr_y;
  return out;
}

// Closed-form steady state (zdot = 0) of the longitudinal force per unit normal force at
// constant v_r and rolling speed: mu = sigma0 v_r / (sigma0 |v_r| / g + kappa R |omega|) + sigma2 v_r.
double lugre_steady_mu(const LuGreParams& p, double vr_x, double roll_speed, double friction = 1.0);

// Steady state of the distributed (brush) LuGre model with a uniform normal load over a patch of
// length L (Canudas-de-Wit & Tsiotras 1999): the reference the lumped kappa is matched to.
double lugre_distributed_steady_mu(const LuGreParams& p, double vr_x, double roll_speed, double contact_length,
                                   double friction = 1.0);

}  // namespace hudsim::physics::vehicle
