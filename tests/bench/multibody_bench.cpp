// Multibody solver benchmarks (issue 3): us per step at h = 1.3 ms for the benchmark four-bar,
// chains of N = 2..64 bodies (floating base + revolute rods) and a 13-body tree with 3 loops, per
// integrator and loop-closure method. Each benchmark iteration simulates 10 s from the assembled
// initial state; counters: us_per_step, energy_drift (max |E - E0| over the 10 s, J) and
// closure_max (max |Phi| over the 10 s, m) and newton_it (the trapezoidal rule's iterations per
// step), the last three from an untimed checking run.
// us_per_step is thread CPU time (the machine is shared; wall time includes waiting).
#include <benchmark/benchmark.h>

#include <ctime>
#include <cmath>

#include "physics/physics.h"

namespace {
using namespace hudsim::physics;

constexpr double kDuration = 10.0;

void run(benchmark::State& bs, const Model& model) {
  examples::Simulation sim(model);
  const State s0 = sim.state();
  const long steps = std::lround(kDuration / model.h);
  // untimed checking run
  double E0 = sim.energy(), dE = 0.0, err = 0.0;
  long iterations = 0;
  bool failed = false;
  for (long i = 0; i < steps; ++i) {
    if (!sim.step().ok()) {
      failed = true;
      break;
    }
    iterations += sim.workspace().newton_iterations;
    if (i % 10 == 9 || i == steps - 1) {
      dE = std::max(dE, std::abs(sim.energy() - E0));
      err = std::max(err, sim.closure_error());
    }
  }
  if (failed) {
    bs.SkipWithError("simulation failed");
    return;
  }
  double seconds = 0.0;
  long total = 0;
  for (auto _ : bs) {
    sim.state() = s0;
    timespec t0, t1;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
    for (long i = 0; i < steps; ++i) sim.step();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
    seconds += static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
    total += steps;
    benchmark::DoNotOptimize(sim.state().q.data());
  }
  bs.counters["us_per_step"] = 1e6 * seconds / static_cast<double>(total);
  bs.counters["energy_drift"] = dE;
  bs.counters["closure_max"] = err;
  bs.counters["nv"] = model.nv;
  bs.counters["newton_it"] = static_cast<double>(iterations) / static_cast<double>(steps);
}

void BM_FourBar_Rk4_Penalty(benchmark::State& s) { run(s, examples::four_bar(Integrator::kRk4, LoopMethod::kPenalty)); }
void BM_FourBar_Trapezoidal_Penalty(benchmark::State& s) {
  run(s, examples::four_bar(Integrator::kTrapezoidal, LoopMethod::kPenalty));
}
void BM_FourBar_Trapezoidal_Ali3p(benchmark::State& s) {
  run(s, examples::four_bar(Integrator::kTrapezoidal, LoopMethod::kAli3p));
}
void BM_Chain13_Rk4(benchmark::State& s) { run(s, examples::chain13(Integrator::kRk4)); }
void BM_Chain13_Trapezoidal(benchmark::State& s) { run(s, examples::chain13(Integrator::kTrapezoidal)); }
// Growth with N: the same chains started at 0.1 rad/s per joint (at 1 rad/s the light base whips
// the chains of 32 and more bodies into instability at h = 1.3 ms).
void BM_Chain_Rk4(benchmark::State& s) {
  run(s, examples::chain(static_cast<int>(s.range(0)), Integrator::kRk4, 1.3e-3, 0.1));
}
void BM_Tree13Loops_Rk4_Penalty(benchmark::State& s) {
  run(s, examples::tree13_three_loops(Integrator::kRk4, LoopMethod::kPenalty));
}
void BM_Tree13Loops_Trapezoidal_Ali3p(benchmark::State& s) {
  run(s, examples::tree13_three_loops(Integrator::kTrapezoidal, LoopMethod::kAli3p));
}

BENCHMARK(BM_FourBar_Rk4_Penalty)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_FourBar_Trapezoidal_Penalty)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_FourBar_Trapezoidal_Ali3p)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Chain13_Rk4)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Chain13_Trapezoidal)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Chain_Rk4)->RangeMultiplier(2)->Range(2, 64)->Unit(benchmark::kMillisecond)->MinTime(0.2);
BENCHMARK(BM_Tree13Loops_Rk4_Penalty)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_Tree13Loops_Trapezoidal_Ali3p)->Unit(benchmark::kMillisecond)->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
