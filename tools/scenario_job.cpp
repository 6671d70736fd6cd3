#include "tools/scenario_job.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "hud/hud.h"
#include "physics/plugin/physics_plugin.h"
#include "tools/hudsim_engine_job.h"
#include "tools/scenario_hud.h"

namespace hudsim::tools {

ScenarioContent load_scenario_content(const std::string& path, std::optional<std::uint64_t> seed) {
  ScenarioContent c;
  dsl::Session session;
  if (!dsl::load_scenario(session, path, c.tree)) throw std::invalid_argument(session.diags.render_text());
  for (int i = 0; i < session.loaded_count(); ++i) c.files.push_back(session.loaded(i).canonical);
  c.hashed = content_files(session, c.tree.machine, path);
  // The scenario sets the machine's starting fuel.
  c.tree.machine.vehicle.fuel.initial_level = c.tree.scenario.fuel_start;
  if (seed) c.tree.machine.sensors.seed = *seed;
  return c;
}

engine::AutopilotConfig autopilot_config(const ScenarioContent& content) {
  engine::AutopilotConfig cfg;
  const dsl::WorldDesc& w = content.tree.world;
  if (!w.sand.empty()) {
    const auto& p = w.sand.front();
    cfg.pile_x = p.x;
    cfg.pile_y = p.y;
    cfg.pile_size_x = p.size_x;
    cfg.pile_size_y = p.size_y;
  }
  for (const auto& z : w.zones)
    if (z.name == "dump" || &z == &w.zones.front()) {
      cfg.zone_x = z.x;
      cfg.zone_y = z.y;
    }
  // The reach: from the position sensor's body to the bucket's edge, measured on the machine at rest
  // (what a driver knows of his machine). The machine is built once for it.
  physics::MachinePlugin probe;
  probe.load(content.tree.machine, content.tree.world);
  std::vector<engine::Pose> poses;
  probe.poses(poses);
  const auto& bodies = content.tree.machine.mechanism.bodies;
  auto find = [&](const char* name) -> const engine::Pose* {
    for (std::size_t i = 0; i < bodies.size() && i < poses.size(); ++i)
      if (bodies[i].name == name) return &poses[i];
    return nullptr;
  };
  const engine::Pose* cabin = find("cabin");
  const engine::Pose* bucket = find("bucket");
  if (cabin && bucket)
    cfg.reach = std::hypot(bucket->position[0] - cabin->position[0], bucket->position[1] - cabin->position[1]) + 0.6;
  return cfg;
}

namespace {

// Renders the HUD as the scenario shows it, at the HUD rate; optionally writes every frame.
class HudSystem final : public engine::System {
 public:
  HudSystem(const dsl::HudLayout& layout, const engine::SignalBus& bus, const engine::ScenarioRuntime& rt,
            std::string frames, double* ms, std::int64_t* count)
      : model_(layout), renderer_(model_), rt_(rt), frames_(std::move(frames)), ms_(ms), count_(count) {
    for (const auto& name : model_.signals()) {
      auto id = bus.find(name);
      ids_.push_back(id ? *id : engine::SignalId{});
    }
    values_.resize(ids_.size());
    highlight_.resize(model_.gauge_count());
    if (!frames_.empty()) std::filesystem::create_directories(frames_);
    for (const auto& b : rt.scenario().breakdowns)
      if (!b.image.empty()) renderer_.preload_image(b.image);
    for (const auto& a : rt.scenario().alarms)
      if (!a.image.empty()) renderer_.preload_image(a.image);
  }
  void update(const engine::StepContext& ctx) override {
    const auto began = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < ids_.size(); ++i) values_[i] = ids_[i].valid() ? ctx.bus->get(ids_[i]) : 0.0;
    const double t = static_cast<double>(ctx.step + 1) * ctx.h;
    hud::FrameInput in;
    in.values = values_;
    in.time = t;
    fill_frame(rt_, model_.gauge_count(), t, highlight_, in);
    const cv::Mat& layer = renderer_.render(in, {1280, 720});
    *ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    ++*count_;
    if (!frames_.empty()) {
      const std::string name = (std::filesystem::path(frames_) / fmt::format("hud_{:08.3f}s.png", t)).string();
      if (!cv::imwrite(name, hud::unpremultiply(layer))) throw std::runtime_error(fmt::format("cannot write '{}'", name));
    }
  }

 private:
  hud::HudModel model_;
  hud::HudRenderer renderer_;
  const engine::ScenarioRuntime& rt_;
  std::string frames_;
  double* ms_;
  std::int64_t* count_;
  std::vector<engine::SignalId> ids_;
  std::vector<double> values_;
  std::vector<hud::Highlight> highlight_;
};

// A progress bar on stderr, redrawn about twice a second of wall time.
class ProgressSystem final : public engine::System {
 public:
  ProgressSystem(const engine::ScenarioRuntime& rt, double total) : rt_(rt), total_(total) {}
  void update(const engine::StepContext& ctx) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(400)) return;
    last_ = now;
    const double t = static_cast<double>(ctx.step + 1) * ctx.h;
    const double share = total_ > 0 ? std::min(1.0, t / total_) : 0.0;
    const int width = 30, done = static_cast<int>(share * width);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < done ? '#' : '-';
    bar[width] = '\0';
    const std::string& title = rt_.title();
    std::fprintf(stderr, "\r[%s] %5.1f s  task %-34.34s score %7.1f", bar, t, title.c_str(), rt_.score());
    std::fflush(stderr);
    drawn_ = true;
  }
  ~ProgressSystem() override {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 100, "");
  }

 private:
  const engine::ScenarioRuntime& rt_;
  double total_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

}  // namespace

ScenarioSim make_scenario_sim(const ScenarioContent& content, std::unique_ptr<engine::InputSource> input,
                              const ScenarioJob& job, std::int64_t max_steps) {
  const dsl::ContentTree& tree = content.tree;
  engine::SimulationConfig config;
  config.mode = job.realtime ? engine::ClockMode::kRealTime : engine::ClockMode::kHeadless;
  config.h = tree.machine.mechanism.step;
  ScenarioSim s;
  s.autopilot = dynamic_cast<const engine::Autopilot*>(input.get());
  s.sim = std::make_unique<engine::Simulation>(std::make_unique<physics::MachinePlugin>(), std::move(input), config);
  engine::Simulation& sim = *s.sim;
  sim.load(tree.machine, tree.world);  // throws std::runtime_error naming the file
  // Sensors the machine declares without a measurement and nothing publishes read 0 (and say so).
  for (const auto& d : tree.machine.sensors.sensors)
    if (d.measure.kind == dsl::MeasureKind::kNone && !sim.bus().find(d.name)) {
      sim.bus().add({d.name, d.unit_factor != 0.0 ? "1" : "1", d.doc});
      s.unpublished.push_back(d.name);
    }
  s.runtime = std::make_unique<engine::ScenarioRuntime>(tree.scenario, tree.world, tree.hud, sim.bus());
  engine::ScenarioRuntime* rt = s.runtime.get();
  const engine::Controls* controls = &sim.controls();
  sim.add_system({"scenario-ack", engine::Stage::kScenario, engine::Rate::every(1)},
                 [rt, controls](const engine::StepContext&) { rt->note_controls(*controls); });
  struct Forward final : engine::System {
    engine::ScenarioRuntime* rt;
    explicit Forward(engine::ScenarioRuntime* r) : rt(r) {}
    void update(const engine::StepContext& ctx) override { rt->update(ctx); }
  };
  sim.add_system({"scenario", engine::Stage::kScenario, engine::Rate::hz(job.scenario_rate)}, std::make_unique<Forward>(rt));
  if (!tree.hud.empty())
    sim.add_system({"hud", engine::Stage::kHud, engine::Rate::hz(job.hud_rate)},
                   std::make_unique<HudSystem>(tree.hud, sim.bus(), *rt, job.frames, &s.hud_ms, &s.hud_frames));
  auto log = std::make_unique<engine::SignalLog>(sim.bus(), std::vector<std::string>{});
  const auto rate = engine::Rate::hz(job.hud_rate);
  log->reserve(static_cast<std::size_t>(max_steps / rate.period(config.h) + 2));
  s.log = log.get();
  sim.add_system({"signal-log", engine::Stage::kRecord, rate}, std::move(log));
  if (job.progress && isatty(STDERR_FILENO))
    sim.add_system({"progress", engine::Stage::kRecord, engine::Rate::every(64)},
                   std::make_unique<ProgressSystem>(*rt, static_cast<double>(max_steps) * config.h));
  return s;
}

int run_scenario_job(const ScenarioJob& job_in) {
  ScenarioJob job = job_in;
  if (job.scenario.empty()) job.scenario = kDefaultScenario;
  if (!job.report.empty()) std::filesystem::create_directories(job.report);
  if (job.record.empty() && !job.report.empty()) job.record = (std::filesystem::path(job.report) / "controls.rec").string();
  check_writable(job.record);
  const ScenarioContent content = load_scenario_content(job.scenario, job.seed);  // throws std::invalid_argument
  const dsl::ScenarioDesc& sc = content.tree.scenario;

  std::unique_ptr<engine::InputSource> input;
  if (job.driver == "autopilot") input = std::make_unique<engine::Autopilot>(autopilot_config(content));
  else input = std::make_unique<engine::InputFileSource>(engine::load_input_table(job.driver));  // throws TextError

  const double h = content.tree.machine.mechanism.step;
  const double duration = job.until > 0.0 ? job.until : sc.time_limit > 0.0 ? sc.time_limit + 1.0 : 1800.0;
  const auto steps = static_cast<std::int64_t>(std::llround(duration / h));
  ScenarioSim s = make_scenario_sim(content, std::move(input), job, steps);
  engine::Simulation& sim = *s.sim;
  engine::ScenarioRuntime& rt = *s.runtime;
  TraceRecorder& trace = add_trace(sim, steps);  // the recording's signal trace (replay_check.h)
  const engine::RunResult r = sim.run_steps(steps);
  engine::Recording recording = sim.recording();  // its hash is the state at the last step
  recording.source = job.scenario;
  stamp_recording(recording, content.hashed, &trace);  // content hashes, program, build, trace
  if (!r.ok) rt.finish(r.sim_time, engine::Outcome::kGoalMissed);
  else if (!rt.ended()) rt.finish(r.sim_time, engine::Outcome::kGoalMissed);

  const double wall = r.timing.wall_s;
  const double rtf = wall > 0 ? r.sim_time / wall : 0.0;
  std::string outcome(engine::outcome_name(rt.outcome()));
  if (rt.outcome() == engine::Outcome::kBreakdown && rt.breakdown() >= 0)
    outcome += fmt::format(" ({})", sc.breakdowns[static_cast<std::size_t>(rt.breakdown())].name);
  if (!r.ok) outcome = "numerical failure";

  if (!job.record.empty()) engine::write_recording(recording, job.record);
  if (!job.report.empty()) s.log->write_csv((std::filesystem::path(job.report) / "signals.csv").string());
  for (const auto& n : s.unpublished)
    fmt::print(stderr, "hudsim: note: the machine declares the sensor '{}' but nothing publishes it: it reads 0\n", n);
  if (!job.quiet) {
    fmt::print("hudsim: scenario '{}' ({}) on the machine '{}', driven by {}\n", sc.name, job.scenario,
               content.tree.machine.name, sim.input().describe());
    for (const auto& span : rt.timeline())
      fmt::print("  {:8.2f} - {:8.2f} s  {:<10} {}{}\n", span.start, span.end,
                 sc.tasks[static_cast<std::size_t>(span.task)].name, sc.tasks[static_cast<std::size_t>(span.task)].title,
                 span.completed ? "" : "  (not completed)");
    fmt::print("{}", r.timing.format());
    fmt::print("HUD: {} frames at {:.4g} Hz, {:.3f} ms a frame\n", s.hud_frames, sim.scheduler().effective_rate("hud"),
               s.hud_frames ? s.hud_ms / static_cast<double>(s.hud_frames) : 0.0);
    fmt::print("state hash: 0x{:016x}\n", r.state_hash);
  }
  fmt::print("hudsim: {} after {:.1f} s simulated ({:.1f}x real time), score {:.1f}{}, {} tasks completed, {} cycles\n",
             outcome, r.sim_time, rtf, rt.score(), rt.passed() ? " (passed)" : "", rt.tasks_completed(), rt.cycles());
  if (!r.ok) {
    fmt::print(stderr, "hudsim: the run failed at {}\n", r.message);
    return 3;
  }
  return rt.outcome() == engine::Outcome::kSuccess ? 0 : 1;
}

// The scenario part of a report: outcome, score, tasks (the runtime's own figures).
void fill_scenario_report(const engine::ScenarioRuntime& rt, const dsl::ScenarioDesc& sc, report::RunReport& rep) {
  rep.score = rt.score();
  rep.passed = rt.passed();
  rep.tasks_completed = rt.tasks_completed();
  rep.cycles = rt.cycles();
  if (rt.outcome() == engine::Outcome::kBreakdown && rt.breakdown() >= 0)
    rep.breakdown = sc.breakdowns[static_cast<std::size_t>(rt.breakdown())].name;
  for (const auto& span : rt.timeline()) {
    const auto& task = sc.tasks[static_cast<std::size_t>(span.task)];
    rep.timeline.push_back({task.name, task.title, span.start, span.end < 0 ? rep.sim_time_s : span.end, span.completed, span.cycle});
  }
}

int replay_scenario_recording(const std::string& path, const ReplayOptions& options) {
  engine::Recording rec = engine::load_recording(path);  // throws TextError
  const std::string plugin_name(physics::MachinePlugin{}.name());
  if (rec.plugin != plugin_name) {
    fmt::print(stderr, "{}: error: recorded with the plugin '{}'; this build replays '{}'\n", path, rec.plugin,
               plugin_name);
    return 2;
  }
  ReplayPlan plan = plan_replay(rec, path);  // prints what differs from the recorded run
  const ScenarioContent content = load_scenario_content(plan.scenario, std::nullopt);  // throws std::invalid_argument
  for (const auto& n : unrecorded_files(rec, content.hashed, plan.scenario)) {
    fmt::print("hudsim replay: {}\n", n);
    plan.notes.push_back(n);
  }
  ScenarioJob job;
  job.progress = false;
  const std::size_t changes = rec.changes.size();
  ScenarioSim s = make_scenario_sim(
      content, std::make_unique<engine::ReplaySource>(rec.changes, fmt::format("'{}'", path)), job, rec.steps);
  engine::Simulation& sim = *s.sim;
  if (sim.h() != rec.h) {
    fmt::print(stderr, "{}: error: recorded at h = {} s; the scenario's machine now steps at h = {} s\n", path, rec.h,
               sim.h());
    return 2;
  }
  TraceRecorder& trace = add_replay_trace(sim, rec);
  const engine::RunResult r = sim.run_steps(rec.steps);
  fmt::print("hudsim replay: replayed {} ({} control changes, recorded from {}) on the machine '{}' ({}) "
             "for {} steps of h = {:.4g} ms, headless.\n",
             path, changes, rec.source, content.tree.machine.name, sim.plugin().name(), r.steps, rec.h * 1e3);
  fmt::print("{}", r.timing.format());
  const DriftResult drift = replay_drift(rec, trace, content.tree.machine, sim.bus());
  const bool same = r.ok && r.state_hash == rec.state_hash && drift.identical();
  if (!r.ok) fmt::print(stderr, "hudsim replay: the run failed at {}\n", r.message);
  if (same)
    fmt::print("replay OK: final state hash 0x{:016x} matches the recording (bit-identical)\n", r.state_hash);
  else if (r.ok)
    fmt::print("replay MISMATCH: final state hash 0x{:016x}, the recording says 0x{:016x}{}\n", r.state_hash,
               rec.state_hash, plan.notes.empty() ? "" : " (see the differences named above)");
  if (!options.report_dir.empty()) {
    report::RunReport rep = report_from_parts(sim, content.tree.scenario.name, plan.scenario, content.tree.machine,
                                              content.tree.world, content.hashed, r, s.log, {});
    rep.driver = fmt::format("replay of {}", path);
    if (!s.runtime->ended()) s.runtime->finish(r.sim_time, engine::Outcome::kGoalMissed);  // as the run does
    fill_scenario_report(*s.runtime, content.tree.scenario, rep);
    add_replay_findings(rep, same, plan.notes, drift, r.state_hash, rec.state_hash);
    if (options.fill_report) options.fill_report(sim, r, rep);
    const auto files = report::write_report(rep, options.report_dir);  // throws std::runtime_error
    fmt::print("report written to {} ({} files)\n", options.report_dir, files.size());
  }
  return same ? 0 : 1;
}

}  // namespace hudsim::tools
