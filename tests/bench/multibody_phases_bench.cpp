// The phases of one multibody evaluation (one RK4 stage), timed separately on the issue-3
// four-bar and the 13-body chain at their assembled initial states: position and velocity
// kinematics, applied loads, the reduced mass matrix with Qz, the loop-closure terms and the
// penalty solve, plus the whole forward dynamics. Shows where a step's time goes.
#include <benchmark/benchmark.h>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_forces.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"
#include "physics/multibody/mb_mass_matrix.h"
#include "physics/physics.h"

namespace {
using namespace hudsim::physics;

struct Fixture {
  explicit Fixture(Model model) : sim(std::move(model)) {
    const Model& m = sim.model();
    ws = make_workspace(m);
    s = sim.state();
    a.assign(static_cast<std::size_t>(m.nv), 0.0);
    evaluate_terms(m, s.t, s.q.data(), s.v.data(), s.x.data(), ws);
  }
  examples::Simulation sim;
  Workspace ws;
  State s;
  std::vector<double> a;
};

Fixture& four_bar() {
  static Fixture f(examples::four_bar());
  return f;
}
Fixture& chain13() {
  static Fixture f(examples::chain13());
  return f;
}
Fixture& pick(const benchmark::State& st) { return st.range(0) == 0 ? four_bar() : chain13(); }

void BM_Position(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    fwd_position_base_to_tip(f.sim.model(), f.s.q.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_Velocity(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    fwd_velocity_base_to_tip(f.sim.model(), f.s.v.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_Loads(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    applied_loads(f.sim.model(), f.s.t, f.s.q.data(), f.s.v.data(), f.s.x.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_MassMatrix(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    mass_matrix_tip_to_base(f.sim.model(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_Closure(benchmark::State& st) {
  Fixture& f = pick(st);
  if (f.sim.model().rows.empty()) st.SkipWithError("no loops");
  for (auto _ : st) {
    closure_terms(f.sim.model(), f.ws, ClosureRows::kDynamic);
    benchmark::ClobberMemory();
  }
}
void BM_Solve(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    penalty_dynamics(f.sim.model(), f.a.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_ForwardDynamics(benchmark::State& st) {
  Fixture& f = pick(st);
  for (auto _ : st) {
    forward_dynamics(f.sim.model(), f.s.t, f.s.q.data(), f.s.v.data(), f.s.x.data(), f.a.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
// Argument 0: the four-bar; 1: chain13.
BENCHMARK(BM_Position)->Arg(0)->Arg(1);
BENCHMARK(BM_Velocity)->Arg(0)->Arg(1);
BENCHMARK(BM_Loads)->Arg(0)->Arg(1);
BENCHMARK(BM_MassMatrix)->Arg(0)->Arg(1);
BENCHMARK(BM_Closure)->Arg(0);
BENCHMARK(BM_Solve)->Arg(0)->Arg(1);
BENCHMARK(BM_ForwardDynamics)->Arg(0)->Arg(1);
}  // namespace

BENCHMARK_MAIN();
