// The Simulation: registry + ordered systems + physics plugin + signal bus + input source +
// controls recorder + timing, stepped by the fixed-step scheduler.
//
// The step (every h), in declared order:
//   input    (every step)  the input source fills the Controls; they are checked and recorded
//   physics  (every step)  plugin: apply controls, step h, publish signals
//   poses    (pose rate)   the plugin's body poses are copied into the registry (BodyPose components)
//   ...      user systems added after load(), at their own rates (sensors, scenario, HUD, recording)
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/engine_clock.h"
#include "engine/engine_input.h"
#include "engine/engine_plugin.h"
#include "engine/engine_recording.h"
#include "engine/engine_registry.h"
#include "engine/engine_scheduler.h"
#include "engine/engine_signals.h"

namespace hudsim::engine {

// Component: the pose of one drawable body, refreshed by the 'poses' system.
struct BodyPose {
  std::uint32_t slot = 0;  // index into the plugin's pose list
  Pose pose;
};

struct SimulationConfig {
  double h = 0.0013;                  // s: physics step
  ClockMode mode = ClockMode::kHeadless;
  double pose_rate_hz = 60.0;         // rate of the 'poses' system
  bool record_controls = true;
  std::chrono::nanoseconds spin_margin = std::chrono::microseconds(200);  // real-time: spin this long before a boundary
  // Reads the thread's usage around every step (~4 us a step) and keeps the details of each step
  // over h (TimingSummary::slow): why a step was slow, in the process or outside it.
  bool account_slow_steps = false;
};

struct RunResult {
  bool ok = true;
  std::string message;      // when !ok: the step and what failed
  std::int64_t steps = 0;   // steps run in this run
  std::int64_t total_steps = 0;
  double sim_time = 0.0;    // s: total_steps * h
  TimingSummary timing;
  std::uint64_t state_hash = 0;
  bool stopped = false;     // a system ended the run early (StepContext::stop)
};

class Simulation {
 public:
  Simulation(std::unique_ptr<PhysicsPlugin> plugin, std::unique_ptr<InputSource> input, SimulationConfig config = {});

  // Loads the plugin, registers its signals, binds the input source, declares the built-in systems.
  // The bus stays open for user systems to register their signals until the first run freezes it.
  void load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world);
  // Adds a system after the built-in ones (stage sensors or later). Call after load(), before running.
  System& add_system(SystemDecl decl, std::unique_ptr<System> system);
  System& add_system(SystemDecl decl, std::function<void(const StepContext&)> f);

  // Runs for `duration` seconds of simulated time (round(duration / h) steps) in the configured mode.
  RunResult run(double duration);
  RunResult run_steps(std::int64_t steps);

  // run_steps() in three parts, so tests can watch the loop alone:
  void prepare(std::int64_t steps);  // allocates every buffer of the run
  // Runs the prepared steps that are left; no heap allocation. After a system stopped it
  // (StepContext::stop), a second call continues the same run (play's pause): its pacing starts
  // again from the call, its statistics and wall time add up.
  void step_loop();
  RunResult finish();                // statistics, hash

  // Hash of the plugin state, the step counter, the signal values and the last controls (bitwise).
  std::uint64_t state_hash() const;
  // The controls recorded so far, with the final hash.
  Recording recording() const;

  std::int64_t step_count() const { return step_; }
  double h() const { return config_.h; }
  const SimulationConfig& config() const { return config_; }
  PhysicsPlugin& plugin() { return *plugin_; }
  InputSource& input() { return *input_; }
  SignalBus& bus() { return bus_; }
  const SignalBus& bus() const { return bus_; }
  Registry& registry() { return registry_; }
  Scheduler& scheduler() { return scheduler_; }
  const Controls& controls() const { return controls_; }
  const ControlsRecorder& recorder() const { return recorder_; }
  const StepTimer& timer() const { return timer_; }  // every step's compute time (the report's Fig. 11)

 private:
  void fail(std::string message);

  SimulationConfig config_;
  std::unique_ptr<PhysicsPlugin> plugin_;
  std::unique_ptr<InputSource> input_;
  SignalBus bus_;
  Registry registry_;
  Scheduler scheduler_;
  PacingClock clock_;
  StepTimer timer_;
  ControlsRecorder recorder_;
  Controls controls_;
  std::vector<Pose> pose_buffer_;
  std::vector<Entity> bodies_;

  bool loaded_ = false;
  std::int64_t step_ = 0;            // steps run so far (t = step_ h)
  std::int64_t prepared_ = 0;        // steps of the prepared run
  std::int64_t run_start_ = 0;
  MonoClock::time_point wall_start_{};
  double wall_s_ = 0.0;
  MonoClock::duration frame_work_{};
  bool failed_ = false;
  bool stop_ = false;
  std::string failure_;
};

}  // namespace hudsim::engine
