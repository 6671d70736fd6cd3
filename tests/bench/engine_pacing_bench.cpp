// Engine benchmarks:
//  - pacing accuracy of the real-time clock (lateness after each 1.3 ms step boundary) for several
//    spin margins, 0 = sleep only (the baseline);
//  - per-step overhead of the scheduler and of the whole Simulation loop, against the bare test-cart
//    step as the baseline from the same run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <fmt/format.h>
#include <vector>

#include "engine/engine.h"

namespace hudsim::engine {
namespace {

constexpr double kH = 0.0013;

void report_lateness(benchmark::State& state, const std::vector<std::int64_t>& late_ns) {
  DurationStats s = duration_stats(late_ns);
  state.counters["late_median_us"] = static_cast<double>(s.median_ns) * 1e-3;
  state.counters["late_mean_us"] = s.mean_ns * 1e-3;
  state.counters["late_p99_us"] = static_cast<double>(s.p99_ns) * 1e-3;
  state.counters["late_max_us"] = static_cast<double>(s.max_ns) * 1e-3;
}

// One iteration = wait for the next 1.3 ms boundary. Arg: spin margin in us.
void BM_PacingLateness(benchmark::State& state) {
  PacingClock clock(kH, std::chrono::microseconds(state.range(0)));
  std::vector<std::int64_t> late;
  late.reserve(4096);
  clock.start();
  std::int64_t n = 0;
  for (auto _ : state) late.push_back(clock.wait_for_boundary(++n).count());
  report_lateness(state, late);
}
BENCHMARK(BM_PacingLateness)->Arg(0)->Arg(50)->Arg(200)->Arg(500)->Iterations(1500)->Unit(benchmark::kMicrosecond);

// A paced Simulation of the test cart: lateness of each step's start as the run itself records it.
void BM_PacedSimulation(benchmark::State& state) {
  for (auto _ : state) {
    SimulationConfig config;
    config.mode = ClockMode::kRealTime;
    Simulation sim(std::make_unique<EngineTestCart>(), std::make_unique<ScriptedDriver>(), config);
    sim.load({}, {});
    RunResult r = sim.run_steps(1500);
    state.counters["late_median_us"] = static_cast<double>(r.timing.lateness.median_ns) * 1e-3;
    state.counters["late_p99_us"] = static_cast<double>(r.timing.lateness.p99_ns) * 1e-3;
    state.counters["late_max_us"] = static_cast<double>(r.timing.lateness.max_ns) * 1e-3;
    state.counters["late_starts"] = static_cast<double>(r.timing.late_starts);
    state.counters["overruns"] = static_cast<double>(r.timing.overruns);
  }
}
BENCHMARK(BM_PacedSimulation)->Iterations(1)->Unit(benchmark::kMillisecond);

// Baseline: the test cart's own step (apply controls, step, publish), no engine around it.
void BM_CartStepAlone(benchmark::State& state) {
  EngineTestCart cart;
  cart.load({}, {});
  SignalBus bus;
  cart.register_signals(bus);
  Controls c;
  c.gear_select = 1;
  std::int64_t n = 0;
  for (auto _ : state) {
    c.throttle = (++n & 1024) ? 0.6 : 0.0;  // drive and coast, so the cart keeps moving
    c.brake = (n & 1024) ? 0.0 : 0.1;
    cart.apply_controls(c);
    benchmark::DoNotOptimize(cart.step(kH));
    cart.publish_signals(bus);
  }
}
BENCHMARK(BM_CartStepAlone);

// The cost of one reading of the monotonic clock (the step timer reads it twice per step).
void BM_SteadyClockNow(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(MonoClock::now());
}
BENCHMARK(BM_SteadyClockNow);

// The scheduler alone: run_step over N systems that do nothing but count. Per-step cost / N is the
// cost of dispatching one system.
void BM_SchedulerDispatch(benchmark::State& state) {
  Scheduler s(kH);
  std::int64_t counter = 0;
  const auto systems = state.range(0);
  for (std::int64_t i = 0; i < systems; ++i)
    s.add({fmt::format("s{}", i), Stage::kSensors, Rate::every(i % 3 == 0 ? 1 : 13)},
          [&counter](const StepContext&) { ++counter; });
  StepContext ctx;
  ctx.h = kH;
  for (auto _ : state) {
    s.run_step(ctx);
    ++ctx.step;
  }
  benchmark::DoNotOptimize(counter);
  state.counters["systems"] = static_cast<double>(systems);
}
BENCHMARK(BM_SchedulerDispatch)->Arg(1)->Arg(4)->Arg(16);

// The same drive-and-coast pattern as BM_CartStepAlone, as an input source.
class DriveCoastSource final : public InputSource {
 public:
  std::string describe() const override { return "drive and coast"; }
  void fill(std::int64_t step, double, const SignalBus&, Controls& out) override {
    out = Controls{};
    out.gear_select = 1;
    out.throttle = (step & 1024) ? 0.6 : 0.0;
    out.brake = (step & 1024) ? 0.0 : 0.1;
  }
};

// The whole headless Simulation step (input + checks + record + physics + poses at 60 Hz + step
// timing) around the same cart and controls as BM_CartStepAlone. Arg: record controls. Items = steps.
void BM_SimulationStep(benchmark::State& state) {
  const bool record = state.range(0) != 0;
  SimulationConfig config;
  config.record_controls = record;
  Simulation sim(std::make_unique<EngineTestCart>(), std::make_unique<DriveCoastSource>(), config);
  sim.load({}, {});
  constexpr std::int64_t kBatch = 2048;  // one drive-and-coast cycle
  for (auto _ : state) {
    state.PauseTiming();
    sim.prepare(kBatch);
    state.ResumeTiming();
    sim.step_loop();
    state.PauseTiming();
    benchmark::DoNotOptimize(sim.finish());
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kBatch), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulationStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hudsim::engine

BENCHMARK_MAIN();
