// Circuit-level tests: a hydraulically lifted boom (static pressure, energy balance) and the tractor's
// four-cylinder, two-spool loader circuit (stability at h = 1.3 ms against an h/100 reference,
// determinism). The mechanics is the one-DOF harness (see hydraulics_harness.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "hydraulics_circuits.h"
#include "hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"

namespace hudsim::test {
namespace {

using physics::hydraulics::compile_hydraulics;
using physics::hydraulics::HydraulicCircuit;

constexpr double kH = 1.3e-3;

// Static cylinder pressure that holds the boom at q: p_A A_A ((p_eye - J) x e) . a = -tau_gravity.
double static_pressure(const LoaderGeometry& g, double q, double area_a, double p_b_times_area_b = 0.0) {
  const OneDofBody& b = g.boom;
  const physics::BodyKinematics k = b.kinematics(q, 0.0);
  const Vec3 p_W_eye = k.point_position(g.lift_eye_B);
  const Vec3 e = (p_W_eye - g.lift_base_W).normalized();
  const double arm = (p_W_eye - b.origin).cross(e).dot(b.axis);
  const double tau_g = b.gravity_force(Vec3(0, 0, -9.81), q);
  return (-tau_g / arm + p_b_times_area_b) / area_a;
}

// The boom circuit with the eye of the loader geometry.
dsl::HydraulicsDesc boom_desc(const LoaderGeometry& g, double viscous, double p_a0) {
  return boom_circuit(g, g.lift_eye_B, viscous, p_a0);
}

constexpr double kAreaLiftA = std::numbers::pi / 4 * 0.07 * 0.07;

// Lift the boom with the valve fully open for 1.5 s, close it, let it settle: the piston-side pressure
// reaches the analytic static value for the final angle.
TEST(HydraulicLoader, LiftedBoomReachesAnalyticStaticPressure) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(boom_desc(g, 2.0e4, 0.0), body_by_name));
  Harness hs({g.boom}, c);
  hs.inputs.loader_lift = 1.0;
  for (int n = 0; n < 1150; ++n) hs.step(kH);  // 1.5 s
  const double q_lifted = hs.bodies()[0].q;
  EXPECT_GT(q_lifted, 0.2);  // it did lift (about 0.36 m of stroke)
  hs.inputs.loader_lift = 0.0;
  for (int n = 0; n < 8000; ++n) hs.step(kH);  // 10.4 s to settle
  const double q = hs.bodies()[0].q;
  EXPECT_NEAR(hs.bodies()[0].qdot, 0.0, 1e-6);
  EXPECT_NEAR(hs.x()[2], 0.0, 1.0);  // rod side vented (Pa)
  const double p_static = static_pressure(g, q, kAreaLiftA);
  EXPECT_GT(p_static, 80e5);
  EXPECT_NEAR(hs.x()[1], p_static, 1e-4 * p_static);
  EXPECT_GT(q, q_lifted - 0.02);  // held by the closed valve (oil compression only)
}

// Energy: pump work = work on the piston + throttling losses + compression energy, and the work on
// the piston = the boom's mechanical energy gain (frictionless cylinder).
TEST(HydraulicLoader, EnergyBalanceOfALift) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(boom_desc(g, 0.0, static_pressure(g, 0.0, kAreaLiftA)), body_by_name));
  Harness hs({g.boom}, c);
  const double e_stored0 = c.stored_energy(hs.context(), hs.x());
  const double e_mech0 = hs.mechanical_energy();
  hs.inputs.loader_lift = 1.0;
  for (int n = 0; n < 1000; ++n) hs.step(kH);
  hs.inputs.loader_lift = 0.0;
  for (int n = 0; n < 300; ++n) hs.step(kH);
  const auto& m = c.model();
  const double w_pump = HydraulicCircuit::pump_work(m, hs.x());
  const double w_loss = HydraulicCircuit::throttling_loss(m, hs.x());
  const double w_piston = HydraulicCircuit::piston_work(m, hs.x());
  const double de_stored = c.stored_energy(hs.context(), hs.x()) - e_stored0;
  const double de_mech = hs.mechanical_energy() - e_mech0;
  EXPECT_GT(w_pump, 20e3);  // about 25 kJ
  EXPECT_GT(de_mech, 0.4 * w_pump);  // about half is throttled in the valve
  const double imbalance = w_pump - (w_piston + w_loss + de_stored);
  EXPECT_LT(std::abs(imbalance), 0.005 * w_pump) << "pump " << w_pump << " piston " << w_piston << " loss " << w_loss
                                                  << " stored " << de_stored;
  EXPECT_LT(std::abs(w_piston - de_mech), 0.005 * w_pump) << "piston " << w_piston << " mechanical " << de_mech;
}

struct LoaderRun {
  std::vector<double> t, p_max_err;
  std::vector<std::vector<double>> p, s;  // per coarse sample
};

// The tractor's loader: idle, lift, tilt while lifting (series priority), lower, hold.
void drive(Harness& hs, double t) {
  hs.inputs.loader_lift = (t >= 0.3 && t < 2.0) ? 1.0 : (t >= 2.4 && t < 3.0 ? -0.5 : 0.0);
  hs.inputs.loader_tilt = (t >= 1.2 && t < 2.6) ? -0.7 : 0.0;
}

LoaderRun simulate(double h, int every, double t_end, int explicit_substeps = 0) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(tractor_loader_desc(g), body_by_name));
  c.set_explicit_substeps(explicit_substeps);
  Harness hs({g.boom, g.bucket}, c);
  LoaderRun r;
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int k = 0; k < n; ++k) {
    drive(hs, hs.t + 1e-12);
    hs.step(h);
    if ((k + 1) % every == 0) {
      r.t.push_back(hs.t);
      r.p.emplace_back(hs.x().begin(), hs.x().begin() + c.model().volume_count);
      std::vector<double> s;
      for (std::size_t i = 0; i < c.model().cylinder.size(); ++i) {
        double si, vi;
        c.cylinder_kinematics(hs.context(), i, si, vi);
        s.push_back(si);
      }
      r.s.push_back(s);
    }
  }
  return r;
}

// The whole loader is stable at h = 1.3 ms and close to a reference at h/100: pressure and piston
// position errors (max over the run and all volumes/cylinders) stated in the assertions.
TEST(HydraulicLoader, TractorCircuitAtSimulatorStepMatchesFineReference) {
  const double t_end = 3.9;
  const LoaderRun coarse = simulate(kH, 1, t_end);
  const LoaderRun fine = simulate(kH / 100, 100, t_end);
  ASSERT_EQ(coarse.t.size(), fine.t.size());
  double e_p = 0.0, e_p_mean = 0.0, e_s = 0.0, p_max = 0.0, e_p_end = 0.0, e_s_end = 0.0;
  for (std::size_t k = 0; k < coarse.t.size(); ++k) {
    for (std::size_t i = 0; i < coarse.p[k].size(); ++i) {
      ASSERT_TRUE(std::isfinite(coarse.p[k][i]));
      e_p_mean += std::abs(coarse.p[k][i] - fine.p[k][i]) / (coarse.t.size() * coarse.p[k].size());
      e_p = std::max(e_p, std::abs(coarse.p[k][i] - fine.p[k][i]));
      p_max = std::max(p_max, coarse.p[k][i]);
      if (k + 1 == coarse.t.size()) e_p_end = std::max(e_p_end, std::abs(coarse.p[k][i] - fine.p[k][i]));
    }
    for (std::size_t i = 0; i < coarse.s[k].size(); ++i) {
      e_s = std::max(e_s, std::abs(coarse.s[k][i] - fine.s[k][i]));
      if (k + 1 == coarse.t.size()) e_s_end = std::max(e_s_end, std::abs(coarse.s[k][i] - fine.s[k][i]));
    }
  }
  RecordProperty("max_pressure_error_Pa", std::to_string(e_p));
  RecordProperty("max_stroke_error_m", std::to_string(e_s));
  std::printf("h = 1.3 ms vs h/100: pressure error max %.3g bar, mean %.3g bar, final %.3g bar; stroke error "
              "max %.3g mm, final %.3g mm; peak pressure %.1f bar\n",
              e_p / kBar, e_p_mean / kBar, e_p_end / kBar, e_s * 1e3, e_s_end * 1e3, p_max / kBar);
  EXPECT_LT(p_max, 201 * kBar);  // capped by the relief valve
  EXPECT_LT(e_s, 2e-3);
  // The largest pressure error is a one-step lag of implicit Euler where the pump-line pressure rises
  // at ~15 bar/ms (the lift spool closing the open centre); elsewhere the errors are far smaller.
  EXPECT_LT(e_p, 20 * kBar);
  EXPECT_LT(e_p_mean, 1 * kBar);
  EXPECT_LT(e_p_end, 1 * kBar);
  // the lift and the tilt really moved
  EXPECT_GT(coarse.s[1200][0] - coarse.s[200][0], 0.1);
  EXPECT_GT(std::abs(coarse.s[2000][1] - coarse.s[900][1]), 0.05);

  // The same pressures integrated explicitly at h (one sub-step) chatter: the stiffness is real.
  const LoaderRun naive = simulate(kH, 1, t_end, 1);
  double e_naive = 0.0;
  for (std::size_t k = 0; k < naive.t.size(); ++k)
    for (std::size_t i = 0; i < naive.p[k].size(); ++i) e_naive = std::max(e_naive, std::abs(naive.p[k][i] - fine.p[k][i]));
  std::printf("explicit Euler pressures at h = 1.3 ms: max pressure error %.3g bar\n", e_naive / kBar);
  EXPECT_GT(e_naive, 10 * e_p);
}

// Same input, same result, bit for bit.
TEST(HydraulicLoader, DeterministicRun) {
  const LoaderRun a = simulate(kH, 1, 1.5), b = simulate(kH, 1, 1.5);
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    ASSERT_EQ(std::memcmp(a.p[k].data(), b.p[k].data(), a.p[k].size() * sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(a.s[k].data(), b.s[k].data(), a.s[k].size() * sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace hudsim::test
