// Tests of the lumped-fluid circuit (paper Eqs 10-13) against closed forms and conservation laws.
#include "physics/hydraulics/hydraulic_circuit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hydraulics_circuits.h"
#include "hydraulics_harness.h"

namespace hudsim::test {
namespace {

using physics::hydraulics::compile_hydraulics;
using physics::hydraulics::HydraulicCircuit;
using physics::hydraulics::HydraulicsError;

constexpr double kH = 1.3e-3;  // the simulator's step

HydraulicCircuit make(const dsl::HydraulicsDesc& d) { return HydraulicCircuit(compile_hydraulics(d, body_by_name)); }

// The energy stored per unit volume, W(p) = int_0^p p'/B_e(p') dp', in closed form against a fine
// Simpson integration of the law itself: oil with 1 % entrained air (polytropic n = 1.4 and
// isothermal n = 1), from below the law's 1 kPa absolute floor (a constant compliance there) to
// 300 bar.
TEST(BulkModulusLaw, StoredEnergyMatchesTheIntegralOfTheLaw) {
  for (const double n : {1.4, 1.0}) {
    physics::hydraulics::BulkModulusLaw law;
    law.oil = 1.5e9, law.wall = 8e9, law.air_fraction = 0.01, law.polytropic = n;
    for (const double p : {-1.005e5, -0.5e5, 1e3, 1e5, 20e5, 100e5, 300e5}) {
      constexpr int m = 200000;
      double sum = 0.0;
      for (int j = 0; j <= m; ++j) {
        const double pj = p * j / m;
        sum += ((j == 0 || j == m) ? 1.0 : (j % 2 ? 4.0 : 2.0)) * pj / law(pj);
      }
      const double reference = sum * p / (3.0 * m);
      EXPECT_NEAR(law.stored(p), reference, 1e-6 * std::abs(reference)) << "n " << n << ", p " << p;
    }
  }
}

double signal(HydraulicCircuit& c, Harness& hs, const std::string& name) {
  std::vector<physics::ElementSignal> desc;
  c.describe_signals(desc);
  std::vector<double> out(desc.size(), 0.0);
  c.write_signals(hs.context(), hs.x(), out);
  for (std::size_t i = 0; i < desc.size(); ++i)
    if (desc[i].name == "hydraulics." + name) return out[i];
  ADD_FAILURE() << "no signal " << name;
  return NAN;
}

double pump_flow(double rpm) { return 30e-6 * rpm / 60.0 * 0.95; }

// Eq 10 with constant B: a closed volume under constant inflow Q rises as p = B Q t / V.
TEST(HydraulicCircuit, PressureBuildUpInClosedVolumeIsLinear) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("v", 1.0 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "v", 1000.0)};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  const double q = pump_flow(1000.0);
  for (int n = 1; n <= 20; ++n) {
    hs.step(kH);
    const double p_exact = 1.5e9 * q * n * kH / (1.0 * kLitre);
    EXPECT_NEAR(hs.x()[0], p_exact, 1e-10 * p_exact) << "step " << n;
  }
}

// With entrained air, Eq 10 integrates in closed form: V (p/B_oil + X0 (1 - (p_atm/p_abs)^(1/n))) = Q t.
TEST(HydraulicCircuit, PressureBuildUpWithEntrainedAirFollowsClosedForm) {
  dsl::HydraulicsDesc d;
  d.fluid.air_fraction = 0.01;
  d.fluid.polytropic_index = 1.4;
  d.volumes = {volume("v", 1.0 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "v", 1000.0)};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  const double q = pump_flow(1000.0), patm = 101325.0;
  auto swallowed = [&](double p) {
    return 1.0 * kLitre * (p / 1.5e9 + 0.01 * (1.0 - std::pow(patm / (p + patm), 1.0 / 1.4)));
  };
  // The air takes X0 V = 10 cm^3 at low pressure: about 21 ms of pump flow before the oil stiffens.
  double worst = 0.0;
  for (int n = 1; n <= 40; ++n) {
    hs.step(kH);
    worst = std::max(worst, std::abs(swallowed(hs.x()[0]) - q * n * kH) / (q * n * kH));
  }
  EXPECT_GT(hs.x()[0], 50 * kBar);
  // The update conserves the swallowed volume V (G(p_n+1) - G(p_n)) = h Q exactly (Newton to 1e-3 Pa).
  EXPECT_LT(worst, 1e-9);
}

// Relief valve under blocked flow: steady p = p_crack + Q (p_full - p_crack) / Q_rated, all flow over it.
TEST(HydraulicCircuit, ReliefValveLimitsPressureUnderBlockedFlow) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("line", 0.2 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "line", 2000.0)};
  d.relief_valves = {relief("relief", "line", "tank")};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  double p_max = 0.0;
  for (int n = 0; n < 200; ++n) {
    hs.step(kH);
    p_max = std::max(p_max, hs.x()[0]);
  }
  const double q = pump_flow(2000.0);
  const double p_steady = 190 * kBar + q * 10 * kBar / 1e-3;
  EXPECT_NEAR(hs.x()[0], p_steady, 1.0);  // Pa
  EXPECT_LE(p_max, p_steady + 1.0);       // no overshoot past the cap (implicit relief)
  EXPECT_NEAR(signal(c, hs, "relief.flow"), q, 1e-9 * q);
  EXPECT_NEAR(signal(c, hs, "pump.flow"), q, 1e-12);
}

// Eq 11 on every metering edge: Q = Cv U sgn(dp) sqrt(|dp|), with P, T, A, B at fixed pressures.
TEST(HydraulicCircuit, ValveSquareRootLawAndSignOnEveryEdge) {
  const double cv = 5.3e-7;
  auto law = [&](double u, double dp) { return cv * u * (dp > 0 ? 1.0 : -1.0) * std::sqrt(std::abs(dp)); };
  struct Case {
    double u, pp, pa, pb;
  };
  // Relative error of the laminar regularisation at dp >= 20 bar: dp_tr^2 / (4 dp^2) = 2.5e-5.
  const double tol = 5e-5;
  for (const Case k : {Case{0.6, 100 * kBar, 60 * kBar, 20 * kBar}, Case{0.6, 100 * kBar, 150 * kBar, 20 * kBar},
                       Case{-0.6, 100 * kBar, 60 * kBar, 20 * kBar}, Case{-0.6, 100 * kBar, 60 * kBar, 180 * kBar},
                       Case{1.0, 50 * kBar, 120 * kBar, 30 * kBar}}) {
    dsl::HydraulicsDesc d;
    d.fixed_nodes = {source("P", k.pp), tank("T"), source("A", k.pa), source("B", k.pb)};
    auto v = valve("dcv", "P", "T", "A", "B");
    v.initial_spool = k.u;
    d.directional_valves = {v};
    HydraulicCircuit c = make(d);
    Harness hs({}, c);
    hs.step(kH);
    const double up = std::max(k.u, 0.0), un = std::max(-k.u, 0.0);
    const double expect[4] = {law(up, k.pp - k.pa), law(up, k.pb), law(un, k.pp - k.pb), law(un, k.pa)};
    const char* edge[4] = {"dcv.p_to_a.flow", "dcv.b_to_t.flow", "dcv.p_to_b.flow", "dcv.a_to_t.flow"};
    for (int e = 0; e < 4; ++e) {
      const double got = signal(c, hs, edge[e]);
      if (expect[e] == 0.0) {
        EXPECT_EQ(got, 0.0) << edge[e] << " must be closed at U = " << k.u;
      } else {
        EXPECT_NEAR(got, expect[e], tol * std::abs(expect[e])) << edge[e] << " U = " << k.u;
        EXPECT_EQ(std::signbit(got), std::signbit(expect[e])) << edge[e];
      }
    }
  }
}

// Underlap and leakage open every edge at U = 0; an open centre connects P to T in neutral.
TEST(HydraulicCircuit, ValveUnderlapLeakageAndOpenCentre) {
  const double cv = 5.3e-7;
  dsl::HydraulicsDesc d;
  d.fixed_nodes = {source("P", 100 * kBar), tank("T"), source("A", 40 * kBar), source("B", 40 * kBar)};
  auto v = valve("dcv", "P", "T", "A", "B");
  v.underlap = 0.05;
  v.leakage = 0.01;
  v.open_centre = true;
  v.open_centre_flow_constant = 1.4e-6;
  d.directional_valves = {v};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  hs.step(kH);
  const double x = 0.05 + 0.01, tol = 1e-4;
  EXPECT_NEAR(signal(c, hs, "dcv.p_to_a.flow"), cv * x * std::sqrt(60 * kBar), tol * cv * x * std::sqrt(60 * kBar));
  EXPECT_NEAR(signal(c, hs, "dcv.a_to_t.flow"), cv * x * std::sqrt(40 * kBar), tol * cv * x * std::sqrt(40 * kBar));
  const double q_centre = 1.4e-6 * (1.0 + 0.01) * std::sqrt(100 * kBar);
  EXPECT_NEAR(signal(c, hs, "dcv.p_to_bypass.flow"), q_centre, tol * q_centre);
}

// Eq 12: a step of the reference gives U = U_ref (1 - exp(-t / tau)).
TEST(HydraulicCircuit, SpoolStepResponseHasTheTimeConstant) {
  dsl::HydraulicsDesc d;
  d.fixed_nodes = {source("P", 100 * kBar), tank("T"), tank("A"), tank("B")};
  auto v = valve("dcv", "P", "T", "A", "B");
  v.time_constant = 0.03;
  v.input = dsl::HydraulicDirectionalValveDesc::Input::kLoaderLift;
  v.input_gain = -1.0;
  d.directional_valves = {v};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  hs.inputs.loader_lift = -0.8;  // U_ref = +0.8
  double t_63 = -1.0, u_prev = 0.0;
  for (int n = 1; n <= 100; ++n) {
    hs.step(kH);
    const double u = signal(c, hs, "dcv.spool");
    EXPECT_NEAR(u, 0.8 * (1.0 - std::exp(-n * kH / 0.03)), 1e-12);
    const double target = 0.8 * (1.0 - std::exp(-1.0));
    if (t_63 < 0 && u >= target) t_63 = (n - 1) * kH + kH * (target - u_prev) / (u - u_prev);
    u_prev = u;
  }
  EXPECT_NEAR(t_63, 0.03, 2e-4);  // linear interpolation between samples
}

// A vertical cylinder holds a 1 t load with the valve closed: p_A A_A - p_B A_B = m g at rest, and the
// static compression matches the closed form p = p_0 + B ln(V_0 / V) of Eq 10.
TEST(HydraulicCircuit, CylinderHoldingLoadBalancesWeight) {
  OneDofBody load;
  load.mass = 1000.0;
  load.axis = Vec3::UnitZ();
  load.origin = Vec3(0, 0, 1.0);
  dsl::HydraulicsDesc d;
  d.volumes = {volume("a", 0.2 * kLitre, 20 * kBar), volume("b", 0.2 * kLitre, 20 * kBar)};
  d.fixed_nodes = {source("P", 100 * kBar), tank("T")};
  d.directional_valves = {valve("dcv", "P", "T", "a", "b")};
  auto cyl = cylinder("cyl", 0.070, 0.040, 0.65);
  cyl.body_a = "ground";
  cyl.body_b = "b1";
  cyl.closed_length = 0.7;  // stroke 0.3 m at q = 0
  cyl.port_a = "a";
  cyl.port_b = "b";
  cyl.coulomb_friction = 0.0;
  cyl.static_friction = 0.0;
  cyl.viscous_friction = 2.0e4;
  d.cylinders = {cyl};
  HydraulicCircuit c = make(d);
  Harness hs({load}, c);
  for (int n = 0; n < 3000; ++n) hs.step(kH);  // 3.9 s
  const double aa = std::numbers::pi / 4 * 0.07 * 0.07, ab = std::numbers::pi / 4 * (0.07 * 0.07 - 0.04 * 0.04);
  const double pa = hs.x()[0], pb = hs.x()[1], w = 1000.0 * 9.81;
  EXPECT_NEAR(pa * aa - pb * ab, w, 1e-4 * w);
  EXPECT_NEAR(hs.bodies()[0].qdot, 0.0, 1e-6);
  // Closed form: find ds with (p0 + B ln(Va0/Va)) A_A - (p0 + B ln(Vb0/Vb)) A_B = m g.
  const double va0 = 0.25 * kLitre + aa * 0.3, vb0 = 0.25 * kLitre + ab * 0.35;
  auto net = [&](double ds) {
    return (20 * kBar + 1.5e9 * std::log(va0 / (va0 + aa * ds))) * aa -
           (20 * kBar + 1.5e9 * std::log(vb0 / (vb0 - ab * ds))) * ab - w;
  };
  double lo = -0.05, hi = 0.0;
  for (int i = 0; i < 100; ++i) (net(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(hs.bodies()[0].q, 0.5 * (lo + hi), 0.01 * std::abs(lo));
  EXPECT_NEAR(signal(c, hs, "cyl.force"), w, 1e-3 * w);
}

// Check valve: passes forward flow above its cracking pressure, blocks reverse flow.
TEST(HydraulicCircuit, CheckValveBlocksReverseFlow) {
  for (double p_in : {100 * kBar, -100 * kBar}) {
    dsl::HydraulicsDesc d;
    d.fixed_nodes = {source("in", std::max(p_in, 0.0)), source("out", std::max(-p_in, 0.0))};
    dsl::HydraulicCheckValveDesc cv;
    cv.name = "check";
    cv.inlet = "in";
    cv.outlet = "out";
    cv.flow_constant = 5e-7;
    d.check_valves = {cv};
    HydraulicCircuit c = make(d);
    Harness hs({}, c);
    hs.step(kH);
    const double q = signal(c, hs, "check.flow");
    if (p_in > 0) {
      const double qx = 5e-7 * std::sqrt(100 * kBar);
      EXPECT_NEAR(q, qx, 1e-4 * qx);
    } else {
      EXPECT_EQ(q, 0.0);
    }
  }
}

// The pump's flow follows the engine speed and its torque loads the engine: T = D dp / (2 pi eta_hm).
TEST(HydraulicCircuit, PumpDrivenByEngineLoadsIt) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("line", 0.2 * kLitre, 150 * kBar)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "line", 0.0, true)};
  d.relief_valves = {relief("relief", "line", "tank")};
  HydraulicCircuit c = make(d);
  Harness hs({}, c);
  const double w_engine = 1500.0 * 2 * std::numbers::pi / 60;
  hs.coupling.engine_speed = w_engine;
  for (int n = 0; n < 100; ++n) hs.step(kH);
  const double q = 30e-6 / (2 * std::numbers::pi) * w_engine * 0.95;
  EXPECT_NEAR(signal(c, hs, "pump.flow"), q, 1e-12);
  hs.coupling.engine_load_torque = 0.0;
  hs.evaluate_now();  // one evaluation outside a step
  const double p = hs.x()[0];
  EXPECT_NEAR(hs.coupling.engine_load_torque, 30e-6 * p / (2 * std::numbers::pi * 0.9), 1e-9);
  EXPECT_GT(p, 190 * kBar);
}

TEST(HydraulicCircuit, SealFrictionIsStribeckTustin) {
  physics::hydraulics::SealFriction f{450, 675, 0.01, 1e-3, 3000};
  EXPECT_EQ(f(0.0), 0.0);
  EXPECT_NEAR(f(0.5), 450 + 3000 * 0.5, 1e-6);     // far above the Stribeck velocity: Coulomb + viscous
  EXPECT_NEAR(f(-0.5), -(450 + 3000 * 0.5), 1e-6);  // odd
  EXPECT_GT(f(0.004), 600.0);                       // stiction peak near zero velocity
  EXPECT_LT(f(0.004), 675 + 3000 * 0.004);
}

// Driving a cylinder into its end at full pump flow: the cushion and the stop hold it within
// a few mm, and the relief valve caps the pressure.
TEST(HydraulicCircuit, EndStopAndReliefHoldACylinderDrivenIntoItsEnd) {
  OneDofBody load;
  load.mass = 200.0;
  load.axis = Vec3::UnitX();
  load.origin = Vec3(1.0, 0, 0);
  dsl::HydraulicsDesc d;
  d.volumes = {volume("line", 0.3 * kLitre), volume("a", 0.2 * kLitre), volume("b", 0.2 * kLitre)};
  d.fixed_nodes = {tank()};
  d.pumps = {pump("pump", "tank", "line", 2000.0)};
  d.relief_valves = {relief("relief", "line", "tank")};
  auto v = valve("dcv", "line", "tank", "a", "b");
  v.initial_spool = 1.0;
  d.directional_valves = {v};
  auto cyl = cylinder("cyl", 0.063, 0.035, 0.55);
  cyl.body_a = "ground";
  cyl.body_b = "b1";
  cyl.closed_length = 0.7;  // stroke 0.3 m at q = 0: 0.25 m to go
  cyl.port_a = "a";
  cyl.port_b = "b";
  d.cylinders = {cyl};
  HydraulicCircuit c = make(d);
  Harness hs({load}, c);
  double s_max = 0.0, p_max = 0.0;
  for (int n = 0; n < 2000; ++n) {
    hs.step(kH);
    s_max = std::max(s_max, signal(c, hs, "cyl.stroke"));
    p_max = std::max({p_max, hs.x()[0], hs.x()[1]});
  }
  EXPECT_GT(s_max, 0.55 - 1e-3);
  EXPECT_LT(s_max, 0.55 + 5e-3);
  EXPECT_LT(p_max, 201 * kBar);
  EXPECT_NEAR(signal(c, hs, "relief.flow"), pump_flow(2000.0), 1e-3 * pump_flow(2000.0));
}

TEST(HydraulicCircuit, DescriptionErrorsNameTheEntry) {
  auto base = [] {
    dsl::HydraulicsDesc d;
    d.volumes = {volume("a", 0.2 * kLitre), volume("b", 0.2 * kLitre)};
    d.fixed_nodes = {tank()};
    auto c = cylinder("lift", 0.07, 0.04, 0.6);
    c.body_a = "ground";
    c.body_b = "b1";
    c.closed_length = 0.8;
    c.port_a = "a";
    c.port_b = "b";
    d.cylinders = {c};
    return d;
  };
  auto message = [](const dsl::HydraulicsDesc& d) {
    try {
      compile_hydraulics(d, body_by_name);
    } catch (const HydraulicsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(base()), "no error");
  auto d = base();
  d.cylinders[0].rod = 0.07;
  EXPECT_EQ(message(d), "error: hydraulics: cylinder 'lift': rod diameter 0.07 m must be smaller than the bore 0.07 m");
  d = base();
  d.cylinders[0].port_b = "";
  EXPECT_EQ(message(d), "error: hydraulics: cylinder 'lift': port 'port_b' is not connected");
  d = base();
  d.cylinders[0].port_b = "bb";
  EXPECT_EQ(message(d), "error: hydraulics: cylinder 'lift': port 'port_b' opens into unknown node 'bb'");
  d = base();
  d.volumes.push_back(volume("orphan", 1e-4));
  d.volumes.back().where = {"tractor.machine", 12, 5};
  EXPECT_EQ(message(d), "tractor.machine:12:5: error: hydraulics: volume 'orphan' has no component opening into it");
  d = base();
  d.volumes[0].volume = -1e-4;
  EXPECT_EQ(message(d), "error: hydraulics: volume 'a': volume must not be negative, got -0.0001");
  d = base();
  d.cylinders[0].bore = 0.0;
  EXPECT_EQ(message(d), "error: hydraulics: cylinder 'lift': bore must be positive, got 0");
  d = base();
  d.cylinders[0].body_b = "boom";
  EXPECT_EQ(message(d), "error: hydraulics: cylinder 'lift': unknown body 'boom'");
}

// Bad input at run time is reported with a message, never a crash or NaN.
TEST(HydraulicCircuit, RunTimeErrorsAreReported) {
  dsl::HydraulicsDesc d;
  d.volumes = {volume("a", 0.2 * kLitre), volume("b", 0.2 * kLitre)};
  d.fixed_nodes = {tank()};
  auto cyl = cylinder("lift", 0.07, 0.04, 0.6);
  cyl.body_a = "ground";
  cyl.body_b = "b3";  // the harness below has one body
  cyl.closed_length = 0.8;
  cyl.port_a = "a";
  cyl.port_b = "b";
  d.cylinders = {cyl};
  HydraulicCircuit c = make(d);
  OneDofBody body;
  body.mass = 10;
  Harness hs({body}, c);
  try {
    hs.step(kH);
    ADD_FAILURE() << "no error";
  } catch (const HydraulicsError& e) {
    EXPECT_STREQ(e.what(), "hydraulics 'hydraulics': cylinder 'lift' is attached to body 0 / 3, but the model has 2 bodies");
  }
  dsl::HydraulicsDesc v;
  v.fixed_nodes = {source("P", 100 * kBar), tank("T"), tank("A"), tank("B")};
  auto dcv = valve("dcv", "P", "T", "A", "B");
  dcv.input = dsl::HydraulicDirectionalValveDesc::Input::kLoaderTilt;
  v.directional_valves = {dcv};
  HydraulicCircuit cv = make(v);
  Harness hv({}, cv);
  hv.inputs.loader_tilt = NAN;
  try {
    hv.step(kH);
    ADD_FAILURE() << "no error";
  } catch (const HydraulicsError& e) {
    EXPECT_STREQ(e.what(), "hydraulics 'hydraulics': spool of valve 'dcv' is not finite at t = 0.0013 s");
  }
  EXPECT_THROW(hv.step(0.0), HydraulicsError);
}

}  // namespace
}  // namespace hudsim::test
