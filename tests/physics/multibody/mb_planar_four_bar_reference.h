// An independent planar four-bar for the multibody tests: one coordinate (the crank angle),
// closed-form position kinematics (the intersection of two circles), kinematic coefficients from
// the derivatives of the loop equation, the equation of motion from Lagrange's equation in that
// one coordinate, and its own RK4 with Richardson extrapolation. Nothing here calls the solver
// under test: plain doubles in the plane, written from the textbook equations.
//
//   Loop:   a u(t2) + b u(t3) = d e_x + c u(t4)     (crank a from O2 = 0, coupler b, rocker c from O4 = (d, 0))
//   d/dt2:  [b n3, -c n4] (t3', t4')  = -a n2                         (n = u rotated by +90 degrees)
//   d2:     [b n3, -c n4] (t3'', t4'') = a u2 + b u3 t3'^2 - c u4 t4'^2
//   Body i (angle phi_i, base point B_i): centre of mass p_i = B_i + s_i u(phi_i) + e_i n(phi_i), so
//   J_i = dp_i/dt2 and H_i = d2 p_i / dt2^2 follow from the coefficients above, and
//   (sum m J.J + I phi'^2) t2'' + (sum m J.H + I phi' phi'') t2'^2 = tau + sum m g.J + Q_spring.
#pragma once

#include <array>
#include <cmath>

namespace hudsim::physics::testing {

struct PlanarFourBar {
  // Geometry (m), masses (kg), inertias about the centre of mass (kg m^2), centres of mass in
  // each link's frame (s along the link from its base joint, e to its left).
  double a = 0.3, b = 1.0, c = 0.8, d = 1.0;
  std::array<double, 3> mass{1, 1, 1}, inertia{0.0075, 1.0 / 12, 0.8 * 0.8 / 12};
  std::array<double, 3> s{0.15, 0.5, 0.4}, e{0, 0, 0};
  double gx = 0.0, gy = -9.81;  // gravity in the plane
  double torque = 0.0;          // on the crank, N m
  // A spring from the ground point (sx, sy) to a point of the coupler (coupler frame: sa along, se left).
  double stiffness = 0.0, rest = 0.0, sx = 0.0, sy = 0.0, sa = 0.0, se = 0.0;
  double branch = 1.0;  // +1: the rocker-coupler joint to the left of O2 -> O4 seen from the crank tip

  struct Vec {
    double x, y;
  };
  static Vec u(double t) { return {std::cos(t), std::sin(t)}; }
  static Vec n(const Vec& v) { return {-v.y, v.x}; }
  static double dot(const Vec& p, const Vec& q) { return p.x * q.x + p.y * q.y; }
  static double cross(const Vec& p, const Vec& q) { return p.x * q.y - p.y * q.x; }

  // Everything at crank angle t2: unit vectors of the links, the rocker-coupler joint B and the
  // kinematic coefficients.
  struct Kinematics {
    Vec u2, u3, u4, A, B;
    double t3p, t4p, t3pp, t4pp;
  };
  Kinematics kinematics(double t2) const {
    Kinematics k{};
    k.u2 = u(t2);
    k.A = {a * k.u2.x, a * k.u2.y};
    const Vec ex{d - k.A.x, -k.A.y};
    const double L = std::sqrt(ex.x * ex.x + ex.y * ex.y);
    const Vec eh{ex.x / L, ex.y / L};
    const double xa = (b * b - c * c + L * L) / (2.0 * L);
    const double hy = branch * std::sqrt(b * b - xa * xa);
    const Vec en = n(eh);
    k.B = {k.A.x + xa * eh.x + hy * en.x, k.A.y + xa * eh.y + hy * en.y};
    k.u3 = {(k.B.x - k.A.x) / b, (k.B.y - k.A.y) / b};
    k.u4 = {(k.B.x - d) / c, k.B.y / c};
    const Vec n2 = n(k.u2), n3 = n(k.u3), n4 = n(k.u4);
    const Vec c1{b * n3.x, b * n3.y}, c2{-c * n4.x, -c * n4.y};
    const double det = cross(c1, c2);
    const Vec r1{-a * n2.x, -a * n2.y};
    k.t3p = cross(r1, c2) / det;
    k.t4p = cross(c1, r1) / det;
    const Vec r2{a * k.u2.x + b * k.u3.x * k.t3p * k.t3p - c * k.u4.x * k.t4p * k.t4p,
                 a * k.u2.y + b * k.u3.y * k.t3p * k.t3p - c * k.u4.y * k.t4p * k.t4p};
    k.t3pp = cross(r2, c2) / det;
    k.t4pp = cross(c1, r2) / det;
    return k;
  }

  // Position, dp/dt2 and d2p/dt2^2 of the point (sp along, ep left) of link i (0 crank, 1 coupler, 2 rocker).
  struct Point {
    Vec p, J, H;
  };
  Point point(const Kinematics& k, int i, double sp, double ep) const {
    Vec base{0, 0}, bJ{0, 0}, bH{0, 0}, uu = k.u2;
    double f1 = 1.0, f2 = 0.0;  // phi', phi''
    if (i == 1) {
      base = k.A, bJ = {a * n(k.u2).x, a * n(k.u2).y}, bH = {-a * k.u2.x, -a * k.u2.y};
      uu = k.u3, f1 = k.t3p, f2 = k.t3pp;
    } else if (i == 2) {
      base = {d, 0.0}, uu = k.u4, f1 = k.t4p, f2 = k.t4pp;
    }
    const Vec nn = n(uu);
    const Vec r{sp * uu.x + ep * nn.x, sp * uu.y + ep * nn.y};  // base -> point
    const Vec rn = n(r);                                       // d r / d phi
    Point P;
    P.p = {base.x + r.x, base.y + r.y};
    P.J = {bJ.x + rn.x * f1, bJ.y + rn.y * f1};
    P.H = {bH.x + rn.x * f2 - r.x * f1 * f1, bH.y + rn.y * f2 - r.y * f1 * f1};
    return P;
  }

  // Angular rates of the links per unit crank rate, and their derivatives.
  static void link_rates(const Kinematics& k, int i, double& f1, double& f2) {
    f1 = i == 0 ? 1.0 : i == 1 ? k.t3p : k.t4p;
    f2 = i == 0 ? 0.0 : i == 1 ? k.t3pp : k.t4pp;
  }

  // Crank acceleration at (t2, w2).
  double acceleration(double t2, double w2) const {
    const Kinematics k = kinematics(t2);
    double M = 0.0, C = 0.0, Q = torque;
    for (int i = 0; i < 3; ++i) {
      const Point P = point(k, i, s[i], e[i]);
      double f1, f2;
      link_rates(k, i, f1, f2);
      M += mass[i] * dot(P.J, P.J) + inertia[i] * f1 * f1;
      C += mass[i] * dot(P.J, P.H) + inertia[i] * f1 * f2;
      Q += mass[i] * (gx * P.J.x + gy * P.J.y);
    }
    if (stiffness > 0.0) {
      const Point S = point(k, 1, sa, se);
      const Vec r{S.p.x - sx, S.p.y - sy};
      const double l = std::sqrt(dot(r, r));
      Q += -stiffness * (l - rest) * dot(r, S.J) / l;
    }
    return (Q - C * w2 * w2) / M;
  }
  double energy(double t2, double w2) const {
    const Kinematics k = kinematics(t2);
    double E = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Point P = point(k, i, s[i], e[i]);
      double f1, f2;
      link_rates(k, i, f1, f2);
      E += 0.5 * (mass[i] * dot(P.J, P.J) + inertia[i] * f1 * f1) * w2 * w2 - mass[i] * (gx * P.p.x + gy * P.p.y);
    }
    if (stiffness > 0.0) {
      const Point S = point(k, 1, sa, se);
      const Vec r{S.p.x - sx, S.p.y - sy};
      const double l = std::sqrt(dot(r, r));
      E += 0.5 * stiffness * (l - rest) * (l - rest);
    }
    return E;
  }

  // (t2, w2) after time T from (t20, w20): RK4 with n steps, Richardson-extrapolated from n and 2n.
  std::array<double, 2> solve(double t20, double w20, double T, long n) const {
    auto rk4 = [&](long steps) {
      double t = t20, w = w20;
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
