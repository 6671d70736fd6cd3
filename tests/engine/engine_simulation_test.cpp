// The Simulation end to end on the engine's test cart: determinism (bit-identical hashes), replay of
// recorded controls, failure reporting, and no heap allocation inside the step loop.
#include "engine/engine_simulation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <thread>

#include "engine/engine_driver.h"
#include "engine/engine_signal_log.h"
#include "engine/engine_test_plugin.h"

// A counting global operator new for this test program, enabled only around the step loop.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
namespace hudsim::test {  // for the other tests of this program (engine_scenario_test.cpp)
void set_alloc_counting(bool on) { g_counting = on; }
long alloc_count() { return g_allocations.load(); }
}  // namespace hudsim::test

namespace hudsim::engine {
namespace {

struct AllocationCounter {
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

std::unique_ptr<Simulation> make_sim(std::unique_ptr<InputSource> input = std::make_unique<ScriptedDriver>(),
                                     SimulationConfig config = {}) {
  auto sim = std::make_unique<Simulation>(std::make_unique<EngineTestCart>(), std::move(input), config);
  sim->load({}, {});
  return sim;
}

TEST(Simulation, RepeatedRunsGiveABitIdenticalStateHash) {
  auto a = make_sim(), b = make_sim();
  RunResult ra = a->run(ScriptedDriver::kDuration);
  RunResult rb = b->run(ScriptedDriver::kDuration);
  ASSERT_TRUE(ra.ok) << ra.message;
  EXPECT_EQ(ra.steps, 15385);  // round(20 / 0.0013)
  EXPECT_EQ(ra.state_hash, rb.state_hash);
  EXPECT_EQ(a->recorder().changes(), b->recorder().changes());
  // The run did something: the cart drove off and came back to rest.
  EXPECT_GT(a->bus().get(*a->bus().find("vehicle.odometer")), 40.0);
  EXPECT_EQ(a->bus().get(*a->bus().find("vehicle.speed")), 0.0);

  // A different input gives a different hash (the hash can fail).
  auto c = make_sim(std::make_unique<InputFileSource>(parse_input_table("t,gear_select,throttle\n0,1,0.5\n", "c.csv")));
  EXPECT_NE(c->run(ScriptedDriver::kDuration).state_hash, ra.state_hash);
}

TEST(Simulation, TwoRunsInARowEqualOneLongRun) {
  auto a = make_sim(), b = make_sim();
  a->run_steps(4000);
  RunResult ra = a->run_steps(6000);
  RunResult rb = b->run_steps(10000);
  EXPECT_EQ(ra.total_steps, 10000);
  EXPECT_EQ(ra.state_hash, rb.state_hash);
  EXPECT_EQ(a->recorder().changes(), b->recorder().changes());
}

TEST(Simulation, PacedRunGivesTheSameStateAsHeadless) {
  SimulationConfig paced;
  paced.mode = ClockMode::kRealTime;
  auto a = make_sim(std::make_unique<ScriptedDriver>(), paced), b = make_sim();
  RunResult ra = a->run_steps(40);  // 52 ms of wall time
  RunResult rb = b->run_steps(40);
  EXPECT_EQ(ra.state_hash, rb.state_hash);
  EXPECT_EQ(ra.timing.lateness.count, 40);
  EXPECT_GE(ra.timing.lateness.min_ns, 0);
  EXPECT_GE(ra.timing.wall_s, 39 * 0.0013);  // paced: cannot finish before the 40th boundary
  EXPECT_EQ(rb.timing.lateness.count, 0);
}

TEST(Simulation, RecordedControlsReplayBitIdentically) {
  auto original = make_sim();
  RunResult r = original->run(ScriptedDriver::kDuration);
  const std::string text = format_recording(original->recording());
  Recording rec = parse_recording(text, "mem");
  EXPECT_EQ(rec.state_hash, r.state_hash);
  EXPECT_EQ(rec.steps, r.total_steps);

  auto replay = make_sim(std::make_unique<ReplaySource>(rec.changes, "mem"));
  RunResult rr = replay->run_steps(rec.steps);
  EXPECT_EQ(rr.state_hash, rec.state_hash);
  EXPECT_EQ(replay->recorder().changes(), original->recorder().changes());  // re-recording gives the same file

  // A relative change of 1e-9 in one recorded throttle value changes the hash. (One ulp may not:
  // it can round away in F_drive - R.)
  Recording tampered = rec;
  for (auto& c : tampered.changes)
    if (c.field == 1 && c.value > 0.1 && c.value < 0.9) {
      c.value *= 1.0 + 1e-9;
      break;
    }
  auto other = make_sim(std::make_unique<ReplaySource>(tampered.changes, "tampered"));
  EXPECT_NE(other->run_steps(rec.steps).state_hash, rec.state_hash);
}

TEST(Simulation, TheStepLoopMakesNoHeapAllocation) {
  {
    // The counter itself works.
    AllocationCounter counter;
    std::vector<int>* v = new std::vector<int>(100);
    delete v;
    EXPECT_GE(counter.count(), 2);
  }
  auto sim = make_sim();
  auto log = std::make_unique<SignalLog>(sim->bus(), std::vector<std::string>{});
  log->reserve(2000);
  sim->add_system({"signal-log", Stage::kRecord, Rate::hz(100)}, std::move(log));
  sim->prepare(15385);
  long allocations;
  {
    AllocationCounter counter;
    sim->step_loop();
    allocations = counter.count();
  }
  RunResult r = sim->finish();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.steps, 15385);
  EXPECT_EQ(allocations, 0);

  // The input-file source and the paced clock too.
  SimulationConfig paced;
  paced.mode = ClockMode::kRealTime;
  auto file = make_sim(std::make_unique<InputFileSource>(parse_input_table(
                           "hold = linear\nt,gear_select,throttle,gear_up\n0,1,0,0\n0.01,1,1,1\n0.02,1,0.5,0\n", "f.csv")),
                       paced);
  file->prepare(30);
  {
    AllocationCounter counter;
    file->step_loop();
    allocations = counter.count();
  }
  EXPECT_TRUE(file->finish().ok);
  EXPECT_EQ(allocations, 0);
}

TEST(Simulation, PosesAreSyncedIntoTheRegistryAtTheirRate) {
  auto sim = make_sim();
  EXPECT_EQ(sim->scheduler().period("poses"), 13);
  sim->run_steps(2000);  // the last pose sync is at step 1989
  std::vector<double> xs;
  sim->registry().view<BodyPose>().each([&](Entity, BodyPose& b) { xs.push_back(b.pose.position[0]); });
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_GT(xs[0], 0.0);
  EXPECT_LT(xs[0], sim->bus().get(*sim->bus().find("vehicle.position")));  // 10 steps old
  sim->run_steps(1);  // step 2000: not a pose step (2000 % 13 = 11)
  sim->run_steps(2);  // step 2002 is (2002 = 154 * 13)
  sim->registry().view<BodyPose>().each([&](Entity, BodyPose& b) { xs[0] = b.pose.position[0]; });
  EXPECT_EQ(xs[0], sim->bus().get(*sim->bus().find("vehicle.position")));
}

// A plugin that diverges at a given step, to check failure reporting.
class DivergingPlugin final : public PhysicsPlugin {
 public:
  std::string_view name() const override { return "diverging"; }
  void load(const dsl::MachineDesc&, const dsl::WorldDesc&) override {}
  void register_signals(SignalBus&) override {}
  void apply_controls(const Controls&) override {}
  StepStatus step(double) override {
    if (++steps_ == 10) return {false, "joint 'boom_pivot' diverged (|z| > 1e6)"};
    return {};
  }
  void publish_signals(SignalBus&) const override {}
  void poses(std::vector<Pose>& out) const override { out.clear(); }
  double time() const override { return 0; }
  std::uint64_t state_hash() const override { return steps_; }

 private:
  std::uint64_t steps_ = 0;
};

class NullSource final : public InputSource {
 public:
  explicit NullSource(double throttle = 0.0) : throttle_(throttle) {}
  std::string describe() const override { return "nothing"; }
  void fill(std::int64_t, double, const SignalBus&, Controls& out) override {
    out = Controls{};
    out.throttle = throttle_;
  }

 private:
  double throttle_;
};

TEST(Simulation, APluginFailureStopsTheRunAndNamesTheStep) {
  Simulation sim(std::make_unique<DivergingPlugin>(), std::make_unique<NullSource>());
  sim.load({}, {});
  RunResult r = sim.run_steps(100);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "step 9 (t = 0.0117 s): joint 'boom_pivot' diverged (|z| > 1e6)");
  EXPECT_EQ(r.steps, 9);
  EXPECT_THROW(sim.run_steps(1), std::logic_error);  // no continuing from a diverged state
}

TEST(Simulation, OutOfRangeControlsFromASourceStopTheRun) {
  auto sim = make_sim(std::make_unique<NullSource>(2.0));
  RunResult r = sim->run_steps(10);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "step 0 (t = 0 s): the input source gave throttle = 2, outside 0..1");
  auto nan = make_sim(std::make_unique<NullSource>(NAN));
  EXPECT_EQ(nan->run_steps(10).message, "step 0 (t = 0 s): the input source gave throttle = nan, outside 0..1");
}

TEST(Simulation, SystemsAreDeclaredAfterTheBuiltInOnes) {
  Simulation early(std::make_unique<EngineTestCart>(), std::make_unique<ScriptedDriver>());
  EXPECT_THROW(early.add_system({"hud", Stage::kHud}, [](const StepContext&) {}), std::logic_error);
  auto sim = make_sim();
  EXPECT_THROW(sim->add_system({"early", Stage::kInput}, [](const StepContext&) {}), std::logic_error);
  int runs = 0;
  sim->add_system({"hud", Stage::kHud, Rate::hz(30)}, [&](const StepContext& ctx) {
    ++runs;
    EXPECT_EQ(ctx.t, static_cast<double>(ctx.step) * 0.0013);
  });
  sim->run_steps(2565);  // 1 / (30 * 0.0013) = 25.6 -> every 26 steps
  EXPECT_EQ(runs, 99);   // ceil(2565 / 26)
  EXPECT_THROW(sim->run(-1.0), std::invalid_argument);
  EXPECT_THROW(sim->run(NAN), std::invalid_argument);
}

TEST(Simulation, TheDriverMustFindItsSignals) {
  Simulation sim(std::make_unique<DivergingPlugin>(), std::make_unique<ScriptedDriver>());
  try {
    sim.load({}, {});
    FAIL();
  } catch (const SignalBindError& e) {
    EXPECT_STREQ(e.what(), "built-in driver: unknown signal 'vehicle.speed' (no signals are registered)");
  }
}

}  // namespace
}  // namespace hudsim::engine

namespace hudsim::engine {
namespace {

// The cause of a slow step from what its thread did.
TEST(SlowStep, TheCauseFollowsTheThreadsUsage) {
  auto cause = [](std::int64_t wall, std::int64_t cpu, std::int64_t voluntary, std::int64_t involuntary) {
    SlowStep s;
    s.wall_ns = wall, s.cpu_ns = cpu, s.voluntary_switches = voluntary, s.involuntary_switches = involuntary;
    return std::string(s.cause());
  };
  EXPECT_EQ(cause(3'000'000, 2'900'000, 0, 0), "computing");
  EXPECT_EQ(cause(3'000'000, 2'900'000, 1, 3), "computing");  // most of it on the CPU whatever else happened
  EXPECT_EQ(cause(3'000'000, 100'000, 1, 0), "blocked");
  EXPECT_EQ(cause(3'000'000, 100'000, 0, 2), "preempted");
  EXPECT_EQ(cause(3'000'000, 100'000, 0, 0), "lost");
  EXPECT_EQ(cause(3'000'000, 1'500'000, 0, 0), "lost");  // exactly half is not "most"
}

// With slow steps accounted, each step over h says why: one that computes for 4 ms used its wall
// time on the CPU ("computing", unless others ran meanwhile); one that sleeps 4 ms used almost none
// and blocked ("blocked").
// Without the accounting, the same overruns are counted but not explained.
TEST(Simulation, SlowStepsSayWhyTheyWereSlow) {
  for (bool accounted : {true, false}) {
    SimulationConfig config;
    config.account_slow_steps = accounted;
    auto sim = make_sim(std::make_unique<ScriptedDriver>(), config);
    sim->add_system({"slow", Stage::kSensors, Rate::every(1)}, [](const StepContext& ctx) {
      if (ctx.step == 10) {  // compute: spin until the thread has used 4 ms of CPU
        const std::int64_t until = thread_usage().cpu_ns + 4'000'000;
        while (thread_usage().cpu_ns < until) {
        }
      }
      if (ctx.step == 20) std::this_thread::sleep_for(std::chrono::milliseconds(4));
    });
    const RunResult r = sim->run_steps(40);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_GE(r.timing.overruns, 2);
    if (!accounted) {
      EXPECT_TRUE(r.timing.slow.empty());
      continue;
    }
    const SlowStep* computing = nullptr;
    const SlowStep* blocked = nullptr;
    for (const SlowStep& s : r.timing.slow) {
      if (s.step == 10) computing = &s;
      if (s.step == 20) blocked = &s;
    }
    ASSERT_NE(computing, nullptr);
    ASSERT_NE(blocked, nullptr);
    EXPECT_GE(computing->wall_ns, 4'000'000);
    EXPECT_GE(computing->cpu_ns, 4'000'000);
    // On a busy machine the scheduler may also have run others for more than half the step.
    EXPECT_STREQ(computing->cause(), computing->involuntary_switches > 0 && !computing->in_process() ? "preempted" : "computing");
    EXPECT_GE(blocked->wall_ns, 4'000'000);
    EXPECT_STREQ(blocked->cause(), "blocked");
    EXPECT_LT(blocked->cpu_ns, 2'000'000);
    EXPECT_GE(blocked->voluntary_switches, 1);
    EXPECT_NE(r.timing.format().find("step 20 (t = 0.026 s)"), std::string::npos) << r.timing.format();
  }
}

}  // namespace
}  // namespace hudsim::engine
