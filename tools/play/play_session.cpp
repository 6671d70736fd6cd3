#include "tools/play/play_session.h"

#include "tools/results/results_db.h"

#include <pthread.h>
#include <sys/mman.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "tools/play/play_motion_link.h"
#include "tools/play/play_washout.h"
#include "tools/scenario_job.h"
#include "tools/scene_view.h"

namespace hudsim::play {

namespace {

// The live devices through the mapping: the latest state the window published, every step.
class LiveInputSource final : public engine::InputSource {
 public:
  LiveInputSource(TripleBuffer<DeviceState>& devices, const dsl::InputMapDesc& map, std::string trainee, double h)
      : devices_(devices), mapper_(map), trainee_(std::move(trainee)), h_(h), map_name_(map.source_file) {}
  std::string describe() const override {
    return fmt::format("the trainee '{}' (keyboard and game controllers, mapped by '{}')", trainee_, map_name_);
  }
  void fill(std::int64_t, double, const engine::SignalBus&, engine::Controls& out) override {
    devices_.take();
    mapper_.map(devices_.read_slot(), h_, out);
  }

 private:
  TripleBuffer<DeviceState>& devices_;
  InputMapper mapper_;
  std::string trainee_;
  double h_;
  std::string map_name_;
};

// Publishes a snapshot for the window (stage record, 60 Hz of simulated time).
class SnapshotSystem final : public engine::System {
 public:
  SnapshotSystem(const physics::MachinePlugin& plugin, const engine::ScenarioRuntime& rt,
                 TripleBuffer<PlaySnapshot>& out, std::uint64_t attempt)
      : plugin_(plugin), rt_(rt), out_(out), attempt_(attempt) {}
  void update(const engine::StepContext& ctx) override {
    const double t = static_cast<double>(ctx.step + 1) * ctx.h;
    publish(t, *ctx.bus, false);
  }
  void publish(double t, const engine::SignalBus& bus, bool paused) {
    PlaySnapshot& s = out_.write_slot();
    s.attempt = attempt_;
    s.t = t;
    s.paused = paused;
    reader_.read(plugin_, t);
    const scene::SceneFrame& f = reader_.frame();
    s.poses.assign(f.poses.begin(), f.poses.end());
    s.sand.assign(f.sand_height.begin(), f.sand_height.end());
    s.particles.assign(f.particles.begin(), f.particles.end());
    s.particle_count = f.particles.size() / 3;
    s.signals.assign(bus.values().begin(), bus.values().end());
    s.visible.assign(rt_.visible().begin(), rt_.visible().end());
    s.blink.assign(rt_.blinking().begin(), rt_.blinking().end());
    s.highlight_rgb.assign(rt_.highlight_rgb().begin(), rt_.highlight_rgb().end());
    s.title = rt_.title();
    s.message = rt_.message();
    const engine::BannerState& b = rt_.banner();
    s.banner = b.active;
    s.banner_blink = b.blink;
    s.banner_priority = b.priority;
    if (b.active) {
      s.banner_text = b.text ? *b.text : std::string();
      s.banner_detail = b.detail ? *b.detail : std::string();
      s.banner_image = b.image ? *b.image : std::string();
    }
    s.score = rt_.score();
    s.outcome = rt_.outcome();
    out_.publish();
  }

 private:
  const physics::MachinePlugin& plugin_;
  const engine::ScenarioRuntime& rt_;
  TripleBuffer<PlaySnapshot>& out_;
  std::uint64_t attempt_;
  tools::SceneFrameReader reader_;
};

// The motion platform: the cabin's attitude and horizontal acceleration (from its pose at the
// platform's rate) through the washout, sent as a datagram.
class MotionSystem final : public engine::System {
 public:
  MotionSystem(const physics::MachinePlugin& plugin, int cabin, const dsl::MotionDesc& d, MotionLink& link)
      : plugin_(plugin), cabin_(cabin), washout_(d, 1.0 / d.rate), link_(link) {}
  void update(const engine::StepContext& ctx) override {
    plugin_.poses(poses_);
    if (cabin_ < 0 || cabin_ >= static_cast<int>(poses_.size())) return;
    const engine::Pose& p = poses_[static_cast<std::size_t>(cabin_)];
    const double w = p.orientation[0], x = p.orientation[1], y = p.orientation[2], z = p.orientation[3];
    MotionInput in;
    in.roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
    in.pitch = -std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));  // nose up positive (y points left)
    const double heading = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
    const double T = washout_.period();
    if (samples_ >= 2) {
      const double ax = (p.position[0] - 2.0 * p1_[0] + p2_[0]) / (T * T);
      const double ay = (p.position[1] - 2.0 * p1_[1] + p2_[1]) / (T * T);
      in.f_x = std::cos(heading) * ax + std::sin(heading) * ay;
      in.f_y = -std::sin(heading) * ax + std::cos(heading) * ay;
    }
    for (int k = 0; k < 2; ++k) p2_[k] = p1_[k], p1_[k] = p.position[k];
    ++samples_;
    const double t = static_cast<double>(ctx.step + 1) * ctx.h;
    link_.send(t, washout_.step(in));
  }

 private:
  const physics::MachinePlugin& plugin_;
  int cabin_;
  Washout washout_;
  MotionLink& link_;
  std::vector<engine::Pose> poses_;
  double p1_[2] = {0, 0}, p2_[2] = {0, 0};
  int samples_ = 0;
};

int body_index(const dsl::MachineDesc& m, const char* name) {
  for (std::size_t i = 0; i < m.mechanism.bodies.size(); ++i)
    if (m.mechanism.bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

struct AttemptSystems {
  std::unique_ptr<tools::ScenarioSystems> scenario;
  SnapshotSystem* snapshot = nullptr;
  std::unique_ptr<MotionLink> motion;
  tools::TraceRecorder* trace = nullptr;
};

PlaySession::PlaySession(const tools::JobContent& content, const dsl::InputMapDesc& map, const PlayOptions& options,
                         const InputScript* script)
    : content_(content), map_(map), options_(options), script_(script) {}

PlaySession::~PlaySession() {
  command(Command::kQuit);
  join();
  sim_.reset();  // before the systems it points into
}

void PlaySession::command(Command c) {
  if (c == Command::kPause) {
    paused_.store(!paused_.load());
    if (paused_.load()) command_.store(static_cast<int>(Command::kPause));
    return;
  }
  command_.store(static_cast<int>(c));
  paused_.store(false);
}

void PlaySession::join() {
  if (thread_.joinable()) thread_.join();
}

void PlaySession::start_attempt() {
  command(Command::kRestart);  // ends a running attempt (none: nothing happens)
  join();
  ++attempt_;
  command_.store(0);
  paused_.store(false);
  ended_.store(false);
  result_ = PlayResult{};
  // The memory is locked before the attempt is built, present and future mappings alike, so the
  // build's own allocations are resident and still in the caches at step 0. Locking later, in the
  // physics thread just before the first step, faulted in the whole process (the software
  // rasteriser's LLVM among it) and left the caches cold: step 0 took 1.1-1.5 ms in 2 of 4
  // attempts (h = 1.3 ms) against 0.41-0.58 ms in 4 of 4 locked first. Best effort: without the
  // permission (CAP_IPC_LOCK or a large RLIMIT_MEMLOCK) nothing changes.
  if (!memory_locked_) memory_locked_ = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  build_attempt();
  thread_ = std::thread([this] { run_attempt(); });
}

std::optional<std::size_t> PlaySession::signal_index(const std::string& name) const {
  if (!sim_) return std::nullopt;
  const auto id = sim_->bus().find(name);
  if (!id) return std::nullopt;
  return id->index;
}

const physics::MachinePlugin& PlaySession::plugin() const {
  return dynamic_cast<const physics::MachinePlugin&>(sim_->plugin());
}

void PlaySession::build_attempt() {
  const dsl::ScenarioDesc& sc = content_.scenario;
  engine::SimulationConfig config;
  config.mode = engine::ClockMode::kRealTime;
  config.h = h();
  // A short spin before each step boundary: the physics thread runs under SCHED_FIFO, which wakes
  // it within tens of microseconds, and every microsecond it spins is taken from the drawing and
  // the software rasteriser on a 2-core machine (at the engine's default of 200 us it spun ~15 %
  // of a core). A late start delays a step, it does not lengthen it (no overrun).
  config.spin_margin = std::chrono::microseconds(50);
  config.account_slow_steps = true;  // the end of a session says why each overrun was slow
  double duration = options_.until > 0.0 ? options_.until : sc.time_limit > 0.0 ? sc.time_limit + 1.0 : 1800.0;
  if (script_ && script_->quit_time() >= 0.0) duration = std::min(duration, script_->quit_time());
  steps_ = std::max<std::int64_t>(1, std::llround(duration / config.h));
  std::unique_ptr<engine::InputSource> input;
  if (script_) input = std::make_unique<ScriptInputSource>(*script_, map_, config.h);
  else input = std::make_unique<LiveInputSource>(devices_, map_, options_.trainee, config.h);
  sim_.reset();
  systems_ = std::make_unique<AttemptSystems>();
  AttemptSystems& a = *systems_;
  sim_ = tools::make_machine_simulation(content_, std::move(input), config);  // throws std::runtime_error
  engine::Simulation& sim = *sim_;
  tools::ScenarioJob job;
  job.scenario = content_.scenario_path;
  job.progress = false;
  job.hud = false;  // the window draws it
  a.scenario = tools::add_scenario_systems(sim, content_, job, steps_);
  const auto& plugin = this->plugin();
  // Commands end the step loop at the next step (pause, restart, quit).
  std::atomic<int>* command = &command_;
  sim.add_system({"play-commands", engine::Stage::kRecord, engine::Rate::every(1)}, [command](const engine::StepContext& ctx) {
    if (command->load(std::memory_order_relaxed) != 0) *ctx.stop = true;
  });
  auto snapshot = std::make_unique<SnapshotSystem>(plugin, *a.scenario->runtime, snapshots_, attempt_);
  a.snapshot = snapshot.get();
  sim.add_system({"play-snapshot", engine::Stage::kRecord, engine::Rate::hz(60.0)}, std::move(snapshot));
  if (options_.motion && map_.motion.present) {
    try {
      a.motion = std::make_unique<MotionLink>(map_.motion.host, map_.motion.port);
      sim.add_system({"motion-platform", engine::Stage::kRecord, engine::Rate::hz(map_.motion.rate)},
                     std::make_unique<MotionSystem>(plugin, body_index(content_.machine, "cabin"), map_.motion, *a.motion));
    } catch (const std::exception& e) {
      fmt::print(stderr, "hudsim play: note: no motion platform: {}\n", e.what());
    }
  }
  a.trace = &tools::add_trace(sim, steps_);
  sim.prepare(steps_);
  // The snapshot buffers get their room before the first step (the three slots alike).
  const int cap = plugin.machine().sand ? plugin.machine().sand->model().particle_cap : 1;
  for (auto& s : snapshots_.slots()) {
    s.particles.reserve(3 * static_cast<std::size_t>(std::max(1, cap)));
    s.signals.reserve(sim.bus().size());
  }
  a.snapshot->publish(0.0, sim.bus(), false);
}

void PlaySession::run_attempt() {
  attempt_started_ = results::utc_now();
  // The physics thread asks for real-time scheduling (SCHED_FIFO), so that drawing, the software
  // rasteriser's threads and other processes cannot preempt a step; without the permission it runs
  // at normal priority and says so.
  sched_param sp{};
  sp.sched_priority = 10;
  realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  // The memory is locked (start_attempt): a page fault in a step, or a page the kernel reclaimed,
  // costs tens of microseconds on a virtual machine and more when the kernel must find the page
  // (5-minute session: 28 overruns without the lock, 6 with it).
  engine::Simulation& sim = *sim_;
  AttemptSystems& a = *systems_;
  bool restarted = false;
  for (;;) {
    sim.step_loop();
    const auto c = static_cast<Command>(command_.load());
    if (c == Command::kPause && paused_.load()) {
      const double t = static_cast<double>(sim.step_count()) * sim.h();
      a.snapshot->publish(t, sim.bus(), true);
      while (paused_.load() && command_.load() == static_cast<int>(Command::kPause))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (command_.load() == static_cast<int>(Command::kPause)) command_.store(0);
      continue;  // resumed (or a restart / quit arrived while paused: the loop stops at once)
    }
    if (c == Command::kPause) {  // paused and resumed within one step
      command_.store(0);
      continue;
    }
    restarted = c == Command::kRestart;
    result_.quit = c == Command::kQuit;
    break;
  }
  const engine::RunResult r = sim.finish();
  result_.run = r;
  if (a.motion) result_.motion_sent = a.motion->sent(), result_.motion_dropped = a.motion->dropped();
  if (!restarted) {
    engine::Recording recording = sim.recording();
    recording.source = content_.scenario_path;
    tools::stamp_recording(recording, content_.files, a.trace);
    try {
      finish_attempt(sim, r);
      std::filesystem::create_directories(options_.report);
      engine::write_recording(recording, (std::filesystem::path(options_.report) / "controls.rec").string());
    } catch (const std::exception& e) {
      fmt::print(stderr, "hudsim play: error: the report cannot be written: {}\n", e.what());
      result_.exit_code = 2;
    }
  }
  // The last snapshot shows the end (the outcome banner, the final score).
  a.snapshot->publish(r.sim_time, sim.bus(), false);
  ended_.store(true, std::memory_order_release);
}

void PlaySession::finish_attempt(engine::Simulation& sim, const engine::RunResult& r) {
  AttemptSystems& a = *systems_;
  engine::ScenarioRuntime& rt = *a.scenario->runtime;
  const dsl::ScenarioDesc& sc = content_.scenario;
  if (!rt.ended()) rt.finish(r.sim_time, engine::Outcome::kGoalMissed);
  report::RunReport rep = tools::report_from_run(sim, content_, r, a.scenario->log, {});
  rep.driver = sim.input().describe();
  rep.seed = content_.machine.sensors.seed;
  tools::fill_scenario_report(*a.scenario, content_, sim, rep);
  if (!r.ok) {
    rep.outcome = "numerical_failure";
    rep.breakdown_message = r.message;
  }
  report::write_report(rep, options_.report);  // throws std::runtime_error
  std::string outcome(engine::outcome_name(rt.outcome()));
  if (rt.outcome() == engine::Outcome::kBreakdown && rt.breakdown() >= 0)
    outcome += fmt::format(" ({})", sc.breakdowns[static_cast<std::size_t>(rt.breakdown())].name);
  if (!r.ok) outcome = "numerical failure";
  const double rtf = r.timing.wall_s > 0 ? r.sim_time / r.timing.wall_s : 0.0;
  result_.outcome_line = fmt::format(
      "{} after {:.1f} s simulated ({:.2f}x real time), score {:.1f}{}, {} tasks completed, {} cycles, report in {}", outcome,
      r.sim_time, rtf, rt.score(), rt.passed() ? " (passed)" : "", rt.tasks_completed(), rt.cycles(), options_.report);
  result_.exit_code = !r.ok ? 3 : rt.outcome() == engine::Outcome::kSuccess ? 0 : 1;
  result_.report = std::move(rep);
  // The trainee's results: one row per finished attempt, in one transaction (as `hudsim run` stores).
  if (!options_.results.empty()) {
    try {
      results::ResultsDb db(options_.results, results::ResultsDb::Mode::kReadWrite);
      results::RunRecord rec = results::record_from_report(result_.report);
      rec.trainee = options_.trainee;
      rec.started_at = attempt_started_;
      rec.driver = options_.input_script.empty() ? "play" : "play --input-script " + options_.input_script;
      rec.report = options_.report;
      rec.recording = (std::filesystem::path(options_.report) / "controls.rec").string();
      rec.exit_code = result_.exit_code;
      if (result_.exit_code == 3) rec.status = "failed";
      result_.result_id = db.add(rec);
    } catch (const results::ResultsError& e) {
      fmt::print(stderr, "hudsim play: error: the attempt's result was not stored: {} (its summary is in {}/summary.json)\n",
                 e.what(), options_.report);
      result_.exit_code = 2;
    }
  }
}

}  // namespace hudsim::play
