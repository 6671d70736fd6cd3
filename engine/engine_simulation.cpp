#include "engine/engine_simulation.h"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "engine/engine_hash.h"

namespace hudsim::engine {

Simulation::Simulation(std::unique_ptr<PhysicsPlugin> plugin, std::unique_ptr<InputSource> input, SimulationConfig config)
    : config_(config),
      plugin_(std::move(plugin)),
      input_(std::move(input)),
      scheduler_(config.h),
      clock_(config.h, config.spin_margin) {
  if (!plugin_) throw std::invalid_argument("simulation: no physics plugin");
  if (!input_) throw std::invalid_argument("simulation: no input source");
}

void Simulation::load(const dsl::MachineDesc& machine, const dsl::WorldDesc& world) {
  if (loaded_) throw std::logic_error("simulation: load() called twice");
  plugin_->load(machine, world);
  plugin_->register_signals(bus_);
  input_->bind(bus_);
  plugin_->publish_signals(bus_);  // the initial state, before step 0
  plugin_->poses(pose_buffer_);
  for (std::uint32_t i = 0; i < pose_buffer_.size(); ++i) {
    Entity e = registry_.create();
    registry_.emplace<BodyPose>(e, BodyPose{i, pose_buffer_[i]});
    bodies_.push_back(e);
  }

  scheduler_.add({"input", Stage::kInput, Rate::every(1)}, [this](const StepContext& ctx) {
    input_->fill(ctx.step, ctx.t, bus_, controls_);
    const auto fields = control_fields();
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const double v = get_control(controls_, f);
      const bool keep = fields[f].kind == ControlKind::kGear && controls_.gear_select == Controls::kKeepGear;
      if (!keep && !(v >= fields[f].min && v <= fields[f].max)) {
        fail(fmt::format("step {} (t = {:.9g} s): the input source gave {} = {}, outside {}..{}", ctx.step, ctx.t,
                         fields[f].name, v, fields[f].min, fields[f].max));
        return;
      }
    }
    if (config_.record_controls) recorder_.record(ctx.step, controls_);
  });
  scheduler_.add({"physics", Stage::kPhysics, Rate::every(1)}, [this](const StepContext& ctx) {
    if (failed_) return;
    plugin_->apply_controls(controls_);
    StepStatus status = plugin_->step(ctx.h);
    if (!status.ok) {
      fail(fmt::format("step {} (t = {:.9g} s): {}", ctx.step, ctx.t, status.message));
      return;
    }
    plugin_->publish_signals(bus_);
  });
  scheduler_.add({"poses", Stage::kSensors, Rate::hz(config_.pose_rate_hz)}, [this](const StepContext&) {
    plugin_->poses(pose_buffer_);
    registry_.view<BodyPose>().each([this](Entity, BodyPose& b) {
      if (b.slot < pose_buffer_.size()) b.pose = pose_buffer_[b.slot];
    });
  });
  loaded_ = true;
}

System& Simulation::add_system(SystemDecl decl, std::unique_ptr<System> system) {
  if (!loaded_) throw std::logic_error("simulation: add systems after load()");
  if (decl.stage < Stage::kSensors)
    throw std::logic_error(fmt::format("system '{}': user systems run at stage sensors or later", decl.name));
  return scheduler_.add(std::move(decl), std::move(system));
}

System& Simulation::add_system(SystemDecl decl, std::function<void(const StepContext&)> f) {
  return add_system(std::move(decl), std::make_unique<FunctionSystem>(std::move(f)));
}

void Simulation::fail(std::string message) {
  if (failed_) return;
  failed_ = true;
  failure_ = std::move(message);
}

RunResult Simulation::run(double duration) {
  if (!std::isfinite(duration) || duration < 0.0)
    throw std::invalid_argument(fmt::format("simulation: duration {} s must be a finite number >= 0", duration));
  const double steps = std::round(duration / config_.h);
  if (steps > 1e12) throw std::invalid_argument(fmt::format("simulation: duration {} s is too long", duration));
  return run_steps(static_cast<std::int64_t>(steps));
}

RunResult Simulation::run_steps(std::int64_t steps) {
  prepare(steps);
  step_loop();
  return finish();
}

void Simulation::prepare(std::int64_t steps) {
  if (!loaded_) throw std::logic_error("simulation: run before load()");
  if (steps < 0) throw std::invalid_argument("simulation: negative step count");
  if (failed_) throw std::logic_error("simulation: cannot continue after a failed run (" + failure_ + ")");
  bus_.freeze();
  timer_.reserve(steps);
  if (config_.account_slow_steps) timer_.reserve_slow();
  if (config_.record_controls) recorder_.reserve(steps);
  prepared_ = steps;
  run_start_ = step_;
  wall_s_ = 0.0;
  frame_work_ = {};
  failure_.reserve(256);
}

void Simulation::step_loop() {
  const bool paced = config_.mode == ClockMode::kRealTime;
  StepContext ctx;
  ctx.h = config_.h;
  ctx.registry = &registry_;
  ctx.bus = &bus_;
  ctx.controls = &controls_;
  ctx.stop = &stop_;
  stop_ = false;
  // One clock reading per step: a step's end is the next step's start (headless), or the wait for
  // the boundary returns the time it read (paced).
  clock_.start();
  wall_start_ = clock_.boundary(0);
  auto began = wall_start_;
  for (std::int64_t n = 0; step_ - run_start_ < prepared_ && !failed_ && !stop_; ++n) {
    if (paced) {
      const auto late = clock_.wait_for_boundary(n);
      timer_.record_lateness(late);
      began = clock_.boundary(n) + late;
    }
    ctx.step = step_;
    ctx.t = static_cast<double>(step_) * config_.h;
    // The step time is the loop integration (input, physics, sensors, scenario: the paper's Fig. 11);
    // the HUD and recording systems are timed apart (in `play` they run on the drawing thread).
    const ThreadUsage before = config_.account_slow_steps ? thread_usage() : ThreadUsage{};
    scheduler_.run_step_until(ctx, Stage::kScenario);
    const auto integrated = MonoClock::now();
    timer_.record(integrated - began);
    if (config_.account_slow_steps && integrated - began > clock_.h_ns()) {
      const ThreadUsage after = thread_usage();
      timer_.record_slow({step_, (integrated - began).count(), after.cpu_ns - before.cpu_ns,
                          after.minor_faults - before.minor_faults, after.major_faults - before.major_faults,
                          after.involuntary_switches - before.involuntary_switches,
                          after.voluntary_switches - before.voluntary_switches});
    }
    scheduler_.run_step_after(ctx, Stage::kScenario);
    const auto ended = MonoClock::now();
    frame_work_ += ended - integrated;
    began = ended;
    if (!failed_) ++step_;
  }
  wall_s_ += std::chrono::duration<double>(began - wall_start_).count();
}

RunResult Simulation::finish() {
  RunResult r;
  r.ok = !failed_;
  r.message = failure_;
  r.steps = step_ - run_start_;
  r.total_steps = step_;
  r.sim_time = static_cast<double>(step_) * config_.h;
  r.timing = timer_.summarize(config_.mode, config_.h, wall_s_, static_cast<double>(r.steps) * config_.h);
  r.timing.frame_work_s = std::chrono::duration<double>(frame_work_).count();
  r.state_hash = state_hash();
  r.stopped = stop_;
  if (recorder_.overflowed() && r.ok) {
    r.ok = false;
    r.message = "the controls recorder ran out of its reserved room (internal error)";
  }
  prepared_ = 0;
  return r;
}

std::uint64_t Simulation::state_hash() const {
  StateHasher hs;
  hs.add_u64(plugin_->state_hash());
  hs.add(step_);
  hs.add(bus_.values());
  for (std::size_t f = 0; f < control_fields().size(); ++f) hs.add(get_control(controls_, f));
  return hs.value();
}

Recording Simulation::recording() const {
  Recording r;
  r.plugin = std::string(plugin_->name());
  r.h = config_.h;
  r.steps = step_;
  r.source = input_->describe();
  r.state_hash = state_hash();
  r.changes = recorder_.changes();
  return r;
}

}  // namespace hudsim::engine
