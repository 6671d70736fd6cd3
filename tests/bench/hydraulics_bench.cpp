// Cost per step of the tractor's loader circuit: 4 cylinders, 2 spools (lift, tilt, open centre in
// series), pump and relief valve, coupled to two one-DOF bodies integrated with RK4 at h = 1.3 ms.
//   BM_MechanicsOnly        the harness with an element that does nothing (baseline to subtract)
//   BM_LoaderStep/implicit  implicit pressures (the default numerics: 1 sub-step), and in 4 sub-steps
//   BM_LoaderStep/explicit  explicit Euler sub-stepping of the pressures, N sub-steps per step;
//                           counters: finite (no blow-up), err_p_bar / err_s_mm = max pressure and
//                           stroke errors on the tests' 3.9 s manoeuvre against implicit at h/100
//   BM_ElementOnly          begin_step + 4 evaluate + end_step of the circuit on frozen kinematics
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "../physics/hydraulics/hydraulics_circuits.h"
#include "../physics/hydraulics/hydraulics_harness.h"
#include "physics/hydraulics/hydraulic_circuit.h"

namespace {

using hudsim::test::Harness;
using hudsim::test::LoaderGeometry;
using hudsim::physics::hydraulics::compile_hydraulics;
using hudsim::physics::hydraulics::HydraulicCircuit;

constexpr double kH = 1.3e-3;

class NullElement final : public hudsim::physics::ForceElement {
 public:
  std::string_view name() const override { return "null"; }
  void evaluate(const hudsim::physics::ElementContext&, std::span<const double>, std::span<double>,
                hudsim::physics::Loads&) override {}
};

// Joystick cycle: lift up/down and tilt in/out with a 1.6 s period, both spools moving.
void drive(Harness& hs, long k) {
  const double phase = std::fmod(k * kH, 1.6);
  hs.inputs.loader_lift = phase < 0.8 ? 1.0 : -0.6;
  hs.inputs.loader_tilt = phase < 0.4 || phase > 1.2 ? -0.7 : 0.7;
}

void BM_MechanicsOnly(benchmark::State& state) {
  LoaderGeometry g;
  NullElement e;
  Harness hs({g.boom, g.bucket}, e);
  long k = 0;
  for (auto _ : state) {
    drive(hs, k++);
    hs.step(kH);
    if (k % 1000 == 0) hs.bodies()[0].q = hs.bodies()[1].q = 0.0, hs.bodies()[0].qdot = hs.bodies()[1].qdot = 0.0;
    benchmark::DoNotOptimize(hs.bodies()[0].q);
  }
}
BENCHMARK(BM_MechanicsOnly);

// Accuracy of a variant on the 3.9 s manoeuvre of the tests, against implicit pressures at h/100.
struct Accuracy {
  double p_max = 0.0, s_max = 0.0;
};
// substeps > 0: explicit sub-steps; < 0: -substeps implicit sub-steps.
void configure(HydraulicCircuit& c, int substeps) {
  if (substeps > 0) c.set_explicit_substeps(substeps);
  if (substeps < 0) c.set_implicit_substeps(-substeps);
}
std::vector<std::vector<double>> manoeuvre(double h, int every, int substeps) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(hudsim::test::tractor_loader_desc(g), hudsim::test::body_by_name));
  configure(c, substeps);
  Harness hs({g.boom, g.bucket}, c);
  std::vector<std::vector<double>> out;
  const long n = std::lround(3.9 / h);
  for (long k = 0; k < n; ++k) {
    const double t = hs.t + 1e-12;
    hs.inputs.loader_lift = (t >= 0.3 && t < 2.0) ? 1.0 : (t >= 2.4 && t < 3.0 ? -0.5 : 0.0);
    hs.inputs.loader_tilt = (t >= 1.2 && t < 2.6) ? -0.7 : 0.0;
    hs.step(h);
    if ((k + 1) % every) continue;
    std::vector<double> v(hs.x().begin(), hs.x().begin() + c.model().volume_count);
    for (std::size_t i = 0; i < c.model().cylinder.size(); ++i) {
      double s, sd;
      c.cylinder_kinematics(hs.context(), i, s, sd);
      v.push_back(s);
    }
    out.push_back(v);
  }
  return out;
}
Accuracy accuracy(int substeps) {
  static const std::vector<std::vector<double>> reference = manoeuvre(kH / 100, 100, 0);
  const auto run = manoeuvre(kH, 1, substeps);
  Accuracy a;
  for (std::size_t k = 0; k < run.size(); ++k)
    for (std::size_t i = 0; i < run[k].size(); ++i) {
      const double e = std::abs(run[k][i] - reference[k][i]);
      if (i < 6)
        a.p_max = std::max(a.p_max, e);
      else
        a.s_max = std::max(a.s_max, e);
    }
  return a;
}

void loader_step(benchmark::State& state, int substeps) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(hudsim::test::tractor_loader_desc(g), hudsim::test::body_by_name));
  configure(c, substeps);
  Harness hs({g.boom, g.bucket}, c);
  long k = 0;
  bool stable = true;
  double newton = 0.0;
  for (auto _ : state) {
    drive(hs, k++);
    try {
      hs.step(kH);
    } catch (const std::exception&) {
      stable = false;
      state.SkipWithError("blow-up");
      break;
    }
    newton += c.last_newton_iterations();
    for (std::size_t i = 0; i < c.model().volume_count; ++i)
      if (!std::isfinite(hs.x()[i])) stable = false;
    benchmark::DoNotOptimize(hs.x().data());
  }
  state.counters["finite"] = stable ? 1 : 0;
  const Accuracy a = accuracy(substeps);
  state.counters["err_p_bar"] = a.p_max / 1e5;
  state.counters["err_s_mm"] = a.s_max * 1e3;
  state.counters["newton_per_step"] = k ? newton / k : 0.0;
  state.counters["sim_s"] = k * kH;
}
void BM_LoaderStep_implicit(benchmark::State& state) { loader_step(state, -static_cast<int>(state.range(0))); }
void BM_LoaderStep_explicit(benchmark::State& state) { loader_step(state, static_cast<int>(state.range(0))); }
BENCHMARK(BM_LoaderStep_implicit)->Arg(1)->Arg(4);
BENCHMARK(BM_LoaderStep_explicit)->Arg(1)->Arg(10)->Arg(50)->Arg(200);

void BM_ElementOnly(benchmark::State& state) {
  LoaderGeometry g;
  HydraulicCircuit c(compile_hydraulics(hudsim::test::tractor_loader_desc(g), hudsim::test::body_by_name));
  Harness hs({g.boom, g.bucket}, c);
  hs.inputs.loader_lift = 1.0;
  hs.inputs.loader_tilt = -0.7;
  for (int n = 0; n < 500; ++n) hs.step(kH);
  std::vector<double> x = hs.x(), xdot(x.size(), 0.0);
  hudsim::physics::Loads loads;
  loads.resize(3, 0);
  const hudsim::physics::ElementContext& ctx = hs.context();
  for (auto _ : state) {
    c.begin_step(ctx, kH, x);
    for (int s = 0; s < 4; ++s) {
      loads.clear();
      c.evaluate(ctx, x, xdot, loads);
    }
    c.end_step(ctx, kH, x);
    benchmark::DoNotOptimize(loads.wrenches().data());
  }
}
BENCHMARK(BM_ElementOnly);

}  // namespace

BENCHMARK_MAIN();
