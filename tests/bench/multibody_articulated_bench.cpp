// The articulated-body recursion alone (after kinematics and loads) and the whole forward dynamics
// of open trees at their initial states: chain13 (arg 13) and the growth chains (arg = bodies).
#include <benchmark/benchmark.h>

#include "physics/multibody/mb_articulated.h"
#include "physics/multibody/mb_forces.h"
#include "physics/physics.h"

namespace {
using namespace hudsim::physics;

struct Fixture {
  explicit Fixture(int n) : m(n == 13 ? examples::chain13() : examples::chain(n)), s(make_state(m)), ws(make_workspace(m)) {
    a.assign(static_cast<std::size_t>(m.nv), 0.0);
    fwd_position_base_to_tip(m, s.q.data(), ws);
    fwd_velocity_base_to_tip(m, s.v.data(), ws);
    applied_loads(m, s.t, s.q.data(), s.v.data(), s.x.data(), ws);
  }
  Model m;
  State s;
  Workspace ws;
  std::vector<double> a;
};

void BM_ArticulatedRecursion(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    articulated_dynamics(f.m, f.a.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
void BM_ArticulatedForwardDynamics(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    forward_dynamics(f.m, f.s.t, f.s.q.data(), f.s.v.data(), f.s.x.data(), f.a.data(), f.ws);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ArticulatedRecursion)->Arg(13)->Arg(64);
BENCHMARK(BM_ArticulatedForwardDynamics)->Arg(13)->Arg(64);
}  // namespace

BENCHMARK_MAIN();
