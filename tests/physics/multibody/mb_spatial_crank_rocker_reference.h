// An independent spatial crank-rocker (RSSR) for the multibody tests: one coordinate (the crank
// angle), the rocker angle in closed form, kinematic coefficients from the derivatives of the
// loop equation, the equation of motion from Lagrange's equation in that one coordinate, and its
// own RK4 with Richardson extrapolation. Nothing here calls the solver under test: plain 3-vectors
// written from the textbook equations.
//
//   crank  A -> B: revolute about k1 through A,   B(t) = A + a (cos t e1 + sin t e2)
//   rocker D -> C: revolute about k2 through D,   C(p) = D + c (cos p f1 + sin p f2)
//   coupler B -> C (length b) with a ball at each end; the loop equation g = |C - B|^2 - b^2 = 0
//   gives p(t) in closed form (P cos p + Q sin p + R = 0), and by differentiating g once and
//   twice p' = -g_t / g_p and p'' = -(g_tt + 2 g_tp p' + g_pp p'^2) / g_p.
// Uniform rods of square section w: inertia m (L^2 + w^2) / 12 across the rod, m w^2 / 6 along it.
// The coupler's spin about its own axis is a free coordinate of the mechanism that no load drives
// (the balls and gravity act on its axis, and its inertia is axisymmetric): started at zero it
// stays zero, so its angular velocity is u x u' t' with u = (C - B) / b. Then
//   M(t) = sum m |G'|^2 + I1 + I3 p'^2 + I2 |u x u'|^2,
//   M(t) t'' + M'(t) t'^2 / 2 = tau + sum m g . G',
//   M'(t) = 2 sum m G' . G'' + 2 I3 p' p'' + 2 I2 (u x u') . (u x u'').
#pragma once

#include <array>
#include <cmath>

namespace hudsim::physics::testing {

struct SpatialCrankRocker {
  struct V {
    double x = 0, y = 0, z = 0;
  };
  static V add(V p, V q) { return {p.x + q.x, p.y + q.y, p.z + q.z}; }
  static V sub(V p, V q) { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
  static V mul(double s, V p) { return {s * p.x, s * p.y, s * p.z}; }
  static double dot(V p, V q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
  static V cross(V p, V q) { return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x}; }

  // Geometry: crank a, coupler b, rocker c (m); pivots A and D; the crank turns in the plane of
  // (e1, e2) (axis k1 = e1 x e2), the rocker in the plane of (f1, f2) (axis k2 = f1 x f2).
  double a = 0.5, b = 1.7, c = 1.2;
  V A{0, 0, 0}, D{1.6, 0, 0};
  V e1{1, 0, 0}, e2{0, 1, 0};
  V f1{1, 0, 0}, f2{0, 1, 0};
  double branch = 1.0;  // which of the two rocker angles of a crank angle
  std::array<double, 3> mass{2.0, 5.0, 4.0};  // crank, coupler, rocker (kg)
  double section = 0.05;                      // w (m)
  V g{0, -9.81, 0};
  double torque = 0.0;  // on the crank about k1, N m

  double transverse_inertia(int i) const {
    const double L = i == 0 ? a : i == 1 ? b : c;
    return mass[i] * (L * L + section * section) / 12.0;
  }

  struct Kinematics {
    double p, pp, ppp;  // rocker angle and its first two derivatives in t
    V B, C;
    V G[3], J[3], H[3];  // centres of mass and their first two derivatives in t
    V w2, w2p;           // coupler angular velocity per unit t' (u x u') and its derivative
  };
  Kinematics kinematics(double t) const {
    Kinematics k{};
    const double ct = std::cos(t), st = std::sin(t);
    k.B = add(A, mul(a, add(mul(ct, e1), mul(st, e2))));
    const V Bt = mul(a, sub(mul(ct, e2), mul(st, e1)));
    const V Btt = mul(-a, add(mul(ct, e1), mul(st, e2)));
    // |D - B + c (cos p f1 + sin p f2)|^2 = b^2:  P cos p + Q sin p + R = 0
    const V r = sub(D, k.B);
    const double P = 2.0 * c * dot(r, f1), Q = 2.0 * c * dot(r, f2), R = dot(r, r) + c * c - b * b;
    const double rho = std::hypot(P, Q);
    k.p = std::atan2(Q, P) + branch * std::acos(-R / rho);
    const double cp = std::cos(k.p), sp = std::sin(k.p);
    k.C = add(D, mul(c, add(mul(cp, f1), mul(sp, f2))));
    const V Cp = mul(c, sub(mul(cp, f2), mul(sp, f1)));
    const V Cpp = mul(-c, add(mul(cp, f1), mul(sp, f2)));
    const V d = sub(k.C, k.B);
    const double g_t = -2.0 * dot(d, Bt), g_p = 2.0 * dot(d, Cp);
    const double g_tt = 2.0 * (dot(Bt, Bt) - dot(d, Btt)), g_tp = -2.0 * dot(Cp, Bt);
    const double g_pp = 2.0 * (dot(Cp, Cp) + dot(d, Cpp));
    k.pp = -g_t / g_p;
    k.ppp = -(g_tt + 2.0 * g_tp * k.pp + g_pp * k.pp * k.pp) / g_p;
    const V C1 = mul(k.pp, Cp);                                   // dC/dt
    const V C2 = add(mul(k.pp * k.pp, Cpp), mul(k.ppp, Cp));      // d2C/dt2
    k.G[0] = mul(0.5, add(A, k.B)), k.J[0] = mul(0.5, Bt), k.H[0] = mul(0.5, Btt);
    k.G[1] = mul(0.5, add(k.B, k.C)), k.J[1] = mul(0.5, add(Bt, C1)), k.H[1] = mul(0.5, add(Btt, C2));
    k.G[2] = mul(0.5, add(D, k.C)), k.J[2] = mul(0.5, C1), k.H[2] = mul(0.5, C2);
    const V u = mul(1.0 / b, d), u1 = mul(1.0 / b, sub(C1, Bt)), u2 = mul(1.0 / b, sub(C2, Btt));
    k.w2 = cross(u, u1);
    k.w2p = cross(u, u2);
    return k;
  }

  double mass_term(const Kinematics& k, double* dM) const {
    double M = transverse_inertia(0) + transverse_inertia(2) * k.pp * k.pp +
               transverse_inertia(1) * dot(k.w2, k.w2);
    double Mp = 2.0 * transverse_inertia(2) * k.pp * k.ppp + 2.0 * transverse_inertia(1) * dot(k.w2, k.w2p);
    for (int i = 0; i < 3; ++i) {
      M += mass[i] * dot(k.J[i], k.J[i]);
      Mp += 2.0 * mass[i] * dot(k.J[i], k.H[i]);
    }
    if (dM) *dM = Mp;
    return M;
  }

  double acceleration(double t, double w) const {
    const Kinematics k = kinematics(t);
    double Mp;
    const double M = mass_term(k, &Mp);
    double Q = torque;
    for (int i = 0; i < 3; ++i) Q += mass[i] * dot(g, k.J[i]);
    return (Q - 0.5 * Mp * w * w) / M;
  }

  double energy(double t, double w) const {
    const Kinematics k = kinematics(t);
    double E = 0.5 * mass_term(k, nullptr) * w * w;
    for (int i = 0; i < 3; ++i) E -= mass[i] * dot(g, k.G[i]);
    return E;
  }

  // (t, w) after time T from (t0, w0): RK4 with n steps, Richardson-extrapolated from n and 2n.
  std::array<double, 2> solve(double t0, double w0, double T, long n) const {
    auto rk4 = [&](long steps) {
      double t = t0, w = w0;
      const double h = T / static_cast<double>(steps);
      for (long i = 0; i < steps; ++i) {
        const double k1t = w, k1w = acceleration(t, w);
        const double k2t = w + 0.5 * h * k1w, k2w = acceleration(t + 0.5 * h * k1t, k2t);
        const double k3t = w + 0.5 * h * k2w, k3w = acceleration(t + 0.5 * h * k2t, k3t);
        const double k4t = w + h * k3w, k4w = acceleration(t + h * k3t, k4t);
        t += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
        w += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
      }
      return std::array<double, 2>{t, w};
    };
    const auto y1 = rk4(n), y2 = rk4(2 * n);
    return {(16.0 * y2[0] - y1[0]) / 15.0, (16.0 * y2[1] - y1[1]) / 15.0};
  }
};

}  // namespace hudsim::physics::testing
