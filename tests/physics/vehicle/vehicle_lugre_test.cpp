// The lumped LuGre model (paper Eqs 20-22 with the patch term of Canudas-de-Wit & Tsiotras 1999):
// steady state vs its closed form, the patch term vs the distributed model, relaxation at pure
// rolling, and the stability of the linearly implicit bristle rate at h = 1.3 ms.
#include "physics/vehicle/vehicle_lugre.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hudsim::physics::vehicle {
namespace {

constexpr double kH = 1.3e-3;

// Integrates the bristle ODE at constant slip to its steady state (explicit Euler on the
// linearly implicit rate, which converges for any h a).
double simulate_mu(const LuGreParams& p, double vr, double roll, double friction = 1.0, double seconds = 2.0) {
  double z = 0.0, mu = 0.0;
  for (int i = 0; i < static_cast<int>(seconds / kH); ++i) {
    const LuGreOutput o = lugre_evaluate(p, {vr, 0.0, roll, friction}, z, 0.0, kH);
    z += kH * o.zdot_x;
    mu = o.mu_x;
  }
  return mu;
}

TEST(LuGre, StribeckCurve) {
  const LuGreParams p;
  EXPECT_DOUBLE_EQ(stribeck(p, 0.0), p.mu_s);
  EXPECT_NEAR(stribeck(p, p.v_s), p.mu_c + (p.mu_s - p.mu_c) / std::exp(1.0), 1e-15);
  EXPECT_NEAR(stribeck(p, 1e6), p.mu_c, 1e-6);
  EXPECT_DOUBLE_EQ(stribeck(p, -3.0), stribeck(p, 3.0));
  EXPECT_DOUBLE_EQ(stribeck(p, 3.0, 0.5), 0.5 * stribeck(p, 3.0));
}

// The steady state by hand: zdot = 0 in Eq (21) + patch gives z = v_r / (sigma0 |v_r| / g + kappa R|omega|),
// and Eq (20) with zdot = 0 gives mu = sigma0 z + sigma2 v_r, g from Eq (22). Written here from the
// parameters, without the library's stribeck() or lugre_steady_mu().
double steady_mu_by_hand(const LuGreParams& p, double vr, double roll, double friction) {
  if (vr == 0.0) return 0.0;  // no slip: the bristles, starting undeflected, stay so
  const double g = friction * (p.mu_c + (p.mu_s - p.mu_c) * std::exp(-std::sqrt(std::abs(vr) / p.v_s)));
  return p.sigma0 * vr / (p.sigma0 * std::abs(vr) / g + p.kappa * std::abs(roll)) + p.sigma2 * vr;
}

// Steady-state force of the simulated ODE vs the closed form over slips -1..1, with and without
// the patch term, on two surfaces.
TEST(LuGre, SteadyStateMatchesClosedFormOverSlips) {
  // One point worked on paper: slip 0.1 at 5 m/s (v_r = 0.5, R omega = 5.5), kappa 8, default
  // parameters: g = 0.5 + 0.4 exp(-0.2) = 0.82749230, mu = 20 / (20 / g + 44) + 0.0009 = 0.29428673.
  EXPECT_NEAR(simulate_mu(LuGreParams{}, 0.5, 5.5), 0.29428673, 1e-8);
  for (double kappa : {0.0, 8.0}) {
    LuGreParams p;
    p.kappa = kappa;
    for (double friction : {1.0, 0.4}) {
      for (int i = 0; i <= 40; ++i) {
        const double slip = -1.0 + 0.05 * i;
        const double v = 5.0;                // vehicle speed
        const double roll = v * (1.0 + slip);  // R omega
        const double vr = roll - v;
        const double expected = steady_mu_by_hand(p, vr, roll, friction);
        const double mu = simulate_mu(p, vr, roll, friction);
        EXPECT_NEAR(mu, expected, 1e-9 + 1e-7 * std::abs(expected)) << "kappa " << kappa << " slip " << slip;
        // The friction limit: |mu| <= theta mu_s + sigma2 |v_r|.
        EXPECT_LE(std::abs(mu), friction * p.mu_s + p.sigma2 * std::abs(vr) + 1e-12);
      }
    }
  }
}

// Without the patch term the steady force is the full sliding friction for any nonzero slip
// (no slip stiffness); with kappa = 2 / L it rises linearly with the brush stiffness sigma0 L / 2.
TEST(LuGre, PatchTermGivesTheBrushSlipStiffness) {
  LuGreParams p;
  const double L = 0.25;
  p.kappa = 2.0 / L;
  const double v = 8.0, s = 1e-4;
  const double mu = lugre_steady_mu(p, v * s, v * (1 + s));
  EXPECT_NEAR(mu / s, p.sigma0 * L / 2.0, 0.01 * p.sigma0 * L / 2.0);
  p.kappa = 0.0;
  EXPECT_NEAR(lugre_steady_mu(p, v * s, v * (1 + s)), stribeck(p, v * s) + p.sigma2 * v * s, 1e-12);
}

// kappa = 2 / L reproduces the distributed model's steady state at small slip (where it was
// matched) and stays within 13 % of it at all slips; kappa = 1 / L does not match small slip.
TEST(LuGre, LumpedPatchTermTracksTheDistributedModel) {
  LuGreParams p;
  const double L = 0.25, v = 8.0;
  p.kappa = 2.0 / L;
  for (double s : {0.001, 0.005, 0.01}) {
    const double lumped = lugre_steady_mu(p, v * s, v * (1 + s));
    const double distributed = lugre_distributed_steady_mu(p, v * s, v * (1 + s), L);
    EXPECT_NEAR(lumped, distributed, 0.05 * distributed) << "slip " << s;
  }
  double worst = 0.0;
  for (double s = 0.01; s <= 1.0; s += 0.01) {
    const double lumped = lugre_steady_mu(p, v * s, v * (1 + s));
    const double distributed = lugre_distributed_steady_mu(p, v * s, v * (1 + s), L);
    worst = std::max(worst, std::abs(lumped - distributed) / distributed);
  }
  EXPECT_LT(worst, 0.13);
  p.kappa = 1.0 / L;
  const double s = 0.001;
  EXPECT_GT(std::abs(lugre_steady_mu(p, v * s, v * (1 + s)) - lugre_distributed_steady_mu(p, v * s, v * (1 + s), L)),
            0.5 * lugre_distributed_steady_mu(p, v * s, v * (1 + s), L));
}

// At pure rolling a deflection decays as exp(-kappa R omega t) with the patch term; the paper's
// point model keeps it (and its force) for ever.
TEST(LuGre, DeflectionRelaxesAtPureRollingOnlyWithThePatchTerm) {
  for (double kappa : {0.0, 8.0}) {
    LuGreParams p;
    p.kappa = kappa;
    const double roll = 5.0, z0 = 0.01, h = 1e-5;
    double z = z0;
    const double T = 0.05;
    for (int i = 0; i < static_cast<int>(T / h); ++i) z += h * lugre_evaluate(p, {0.0, 0.0, roll, 1.0}, z, 0.0, 0.0).zdot_x;
    EXPECT_NEAR(z, z0 * std::exp(-kappa * roll * T), 1e-4 * z0) << "kappa " << kappa;
  }
}

// Sliding at 30 m/s the relaxation rate is sigma0 |v| / g ~ 2050 1/s: h a = 2.7 at h = 1.3 ms.
// Explicit Euler on the plain rate diverges; on the linearly implicit rate it converges
// monotonically to the same steady state.
TEST(LuGre, LinearlyImplicitRateIsStableAtTheRealTimeStep) {
  const LuGreParams p;
  const double vr = -30.0, roll = 0.0;
  double z_plain = 0.0, z_implicit = 0.0;
  double previous = 0.0;
  bool monotonic = true;
  for (int i = 0; i < 200; ++i) {
    z_plain += kH * lugre_evaluate(p, {vr, 0.0, roll, 1.0}, z_plain, 0.0, 0.0).zdot_x;
    z_implicit += kH * lugre_evaluate(p, {vr, 0.0, roll, 1.0}, z_implicit, 0.0, kH).zdot_x;
    if (i > 0 && z_implicit > previous) monotonic = false;
    previous = z_implicit;
  }
  const double z_ss = vr * stribeck(p, vr) / (p.sigma0 * std::abs(vr));
  EXPECT_GT(std::abs(z_plain - z_ss), 10.0 * std::abs(z_ss));  // the plain explicit update blew up
  EXPECT_NEAR(z_implicit, z_ss, 1e-12);
  EXPECT_TRUE(monotonic);
}

// Combined slip: the steady force points along v_r and its magnitude is g(|v_r|) + sigma2 |v_r|
// (the friction circle) when sliding with a locked wheel.
TEST(LuGre, CombinedSlipStaysOnTheFrictionCircle) {
  LuGreParams p;
  for (double angle : {0.0, 0.5, 1.2, 2.5}) {
    const double vx = 3.0 * std::cos(angle), vy = 3.0 * std::sin(angle);
    double zx = 0, zy = 0;
    LuGreOutput o;
    for (int i = 0; i < 2000; ++i) {
      o = lugre_evaluate(p, {vx, vy, 0.0, 1.0}, zx, zy, kH);
      zx += kH * o.zdot_x;
      zy += kH * o.zdot_y;
    }
    EXPECT_NEAR(std::hypot(o.mu_x, o.mu_y), stribeck(p, 3.0) + p.sigma2 * 3.0, 1e-9);
    EXPECT_NEAR(std::atan2(o.mu_y, o.mu_x), angle > 3.14159 ? angle - 2 * 3.14159265358979 : angle, 1e-9);
  }
}

}  // namespace
}  // namespace hudsim::physics::vehicle
