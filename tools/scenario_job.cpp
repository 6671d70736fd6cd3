#include "tools/scenario_job.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "hud/hud.h"
#include "physics/plugin/physics_plugin.h"
#include "tools/results/results_db.h"
#include "tools/scenario_hud.h"
#include "tools/scene_view.h"

namespace hudsim::tools {

engine::AutopilotConfig autopilot_config(const JobContent& content) {
  engine::AutopilotConfig cfg;
  const dsl::WorldDesc& w = content.world;
  if (!w.sand.piles.empty()) {
    const auto& p = w.sand.piles.front();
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
  probe.load(content.machine, content.world);
  std::vector<engine::Pose> poses;
  probe.poses(poses);
  const auto& bodies = content.machine.mechanism.bodies;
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

// Renders the HUD as the scenario shows it, at the HUD rate, at `size` (the HUD area of the view).
class HudSystem final : public engine::System {
 public:
  HudSystem(const dsl::HudLayout& layout, const engine::SignalBus& bus, const engine::ScenarioRuntime& rt,
            cv::Size size, double* ms, std::int64_t* count)
      : model_(layout), renderer_(model_), conditions_(model_), rt_(rt), size_(size), ms_(ms), count_(count) {
    for (const auto& name : model_.signals()) {
      auto id = bus.find(name);
      ids_.push_back(id ? *id : engine::SignalId{});
    }
    values_.resize(ids_.size());
    highlight_.resize(model_.gauge_count());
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
    conditions_.update(values_, t);
    in.when = conditions_.holds();
    fill_frame(rt_, model_.gauge_count(), t, highlight_, in);
    layer_ = &renderer_.render(in, size_);
    *ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    ++*count_;
  }
  // The last HUD layer (premultiplied BGRA); empty before the first frame.
  const cv::Mat& layer() const { return layer_ ? *layer_ : empty_; }

 private:
  hud::HudModel model_;
  hud::HudRenderer renderer_;
  hud::GaugeConditions conditions_;
  const engine::ScenarioRuntime& rt_;
  cv::Size size_;
  const cv::Mat* layer_ = nullptr;
  cv::Mat empty_;
  double* ms_;
  std::int64_t* count_;
  std::vector<engine::SignalId> ids_;
  std::vector<double> values_;
  std::vector<hud::Highlight> highlight_;
};

// The scene view at the frame rate: scene + the HUD's last layer, written as PNGs and / or a video.
class SceneSystem final : public engine::System {
 public:
  SceneSystem(std::unique_ptr<SceneRecorder> recorder, const HudSystem* hud)
      : recorder_(std::move(recorder)), hud_(hud) {}
  void update(const engine::StepContext& ctx) override {
    const double t = static_cast<double>(ctx.step + 1) * ctx.h;
    recorder_->capture(t, last_ < 0 ? 0.0 : t - last_, hud_ ? hud_->layer() : empty_);
    last_ = t;
  }
  const SceneRecorder& recorder() const { return *recorder_; }

 private:
  std::unique_ptr<SceneRecorder> recorder_;
  const HudSystem* hud_;
  cv::Mat empty_;
  double last_ = -1.0;
};

// A progress bar on stderr, redrawn about twice a second of wall time (with the frames written).
class ProgressSystem final : public engine::System {
 public:
  ProgressSystem(const engine::ScenarioRuntime& rt, double total, const SceneRecorder* scene)
      : rt_(rt), total_(total), scene_(scene) {}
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
    if (scene_) std::fprintf(stderr, "  frames %lld", static_cast<long long>(scene_->frames()));
    std::fflush(stderr);
    drawn_ = true;
  }
  ~ProgressSystem() override {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 100, "");
  }

 private:
  const engine::ScenarioRuntime& rt_;
  double total_;
  const SceneRecorder* scene_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

}  // namespace

std::unique_ptr<ScenarioSystems> add_scenario_systems(engine::Simulation& sim, const JobContent& content,
                                                      const ScenarioJob& job, std::int64_t max_steps) {
  auto s = std::make_unique<ScenarioSystems>();
  // Sensors the machine declares without a measurement and nothing publishes read 0 (and say so).
  for (const auto& d : content.machine.sensors.sensors)
    if (d.measure.kind == dsl::MeasureKind::kNone && !sim.bus().find(d.name)) {
      sim.bus().add({d.name, "1", d.doc});
      s->unpublished.push_back(d.name);
    }
  s->runtime = std::make_unique<engine::ScenarioRuntime>(content.scenario, content.world, content.hud, sim.bus());
  engine::ScenarioRuntime* rt = s->runtime.get();
  const engine::Controls* controls = &sim.controls();
  sim.add_system({"scenario-ack", engine::Stage::kScenario, engine::Rate::every(1)},
                 [rt, controls](const engine::StepContext&) { rt->note_controls(*controls); });
  struct Forward final : engine::System {
    engine::ScenarioRuntime* rt;
    explicit Forward(engine::ScenarioRuntime* r) : rt(r) {}
    void update(const engine::StepContext& ctx) override { rt->update(ctx); }
  };
  sim.add_system({"scenario", engine::Stage::kScenario, engine::Rate::hz(job.scenario_rate)}, std::make_unique<Forward>(rt));
  // The scene view (frames, video): made first, so that a missing GL context fails before the run.
  std::unique_ptr<SceneRecorder> recorder;
  cv::Size hud_size{1280, 720};
  if (!job.frames.empty() || !job.video.empty()) {
    const auto* plugin = dynamic_cast<const physics::MachinePlugin*>(&sim.plugin());
    if (!plugin) throw SceneUnavailable("the scene view needs the machine plugin");
    SceneOutputOptions o;
    o.frames = job.frames;
    o.video = job.video;
    o.camera = job.camera;
    o.rate = job.frame_rate;
    o.size = parse_frame_size(job.frame_size, "--frame-size");
    o.render.samples = job.msaa;
    recorder = std::make_unique<SceneRecorder>(content, *plugin, o);  // throws SceneUnavailable
    hud_size = recorder->hud_area().size();
  }
  HudSystem* hud = nullptr;
  if (!content.hud.empty() && job.hud) {
    // With the scene view, the HUD is drawn at least as often as the frames, at the HUD area's size.
    const double rate = recorder ? std::max(job.hud_rate, job.frame_rate) : job.hud_rate;
    auto h = std::make_unique<HudSystem>(content.hud, sim.bus(), *rt, hud_size, &s->hud_ms, &s->hud_frames);
    hud = h.get();
    sim.add_system({"hud", engine::Stage::kHud, engine::Rate::hz(rate)}, std::move(h));
  }
  if (recorder) {
    s->scene = recorder.get();
    sim.add_system({"scene", engine::Stage::kHud, engine::Rate::hz(job.frame_rate)},
                   std::make_unique<SceneSystem>(std::move(recorder), hud));
  }
  if (job.log_signals) {
    auto log = std::make_unique<engine::SignalLog>(sim.bus(), std::vector<std::string>{});
    const auto rate = engine::Rate::hz(job.hud_rate);
    log->reserve(static_cast<std::size_t>(max_steps / rate.period(sim.h()) + 2));
    s->log = log.get();
    sim.add_system({"signal-log", engine::Stage::kRecord, rate}, std::move(log));
  }
  if (job.progress && isatty(STDERR_FILENO))
    sim.add_system({"progress", engine::Stage::kRecord, engine::Rate::every(64)},
                   std::make_unique<ProgressSystem>(*rt, static_cast<double>(max_steps) * sim.h(), s->scene));
  return s;
}

namespace {
double bus_value(const engine::SignalBus& bus, const char* name) {
  const auto id = bus.find(name);
  return id ? bus.get(*id) : report::kUnset;
}
std::string per_text(const dsl::ScoreTermDesc& d) {
  using P = dsl::ScoreTermDesc::Per;
  const std::string cap = d.max > 0 ? fmt::format(", at most {:.4g}", d.max) : "";
  switch (d.per) {
    case P::occurrence: return fmt::format("{:.4g} points each time: {}{}", d.points, d.when.text, cap);
    case P::second: return fmt::format("{:.4g} points a second while: {}{}", d.points, d.when.text, cap);
    case P::end: return fmt::format("{:.4g} points if at the end: {}{}", d.points, d.when.text, cap);
  }
  return {};
}
}  // namespace

void fill_scenario_report(const ScenarioSystems& s, const JobContent& content, const engine::Simulation& sim,
                          report::RunReport& rep) {
  const engine::ScenarioRuntime& rt = *s.runtime;
  const dsl::ScenarioDesc& sc = content.scenario;
  rep.scenario_name = sc.name;
  rep.outcome = std::string(engine::outcome_name(rt.outcome()));
  if (rt.breakdown() >= 0) {
    const auto& b = sc.breakdowns[static_cast<std::size_t>(rt.breakdown())];
    rep.breakdown = b.name;
    rep.breakdown_message = b.detail.empty() ? b.message : b.message + ": " + b.detail;
  }
  rep.score = rt.score();
  rep.pass_mark = sc.scoring.present ? sc.scoring.pass : report::kUnset;
  rep.passed = rt.passed();
  if (sc.scoring.present) {
    rep.score_lines.push_back({"initial", "initial", "the score at the start", 0, 0.0, sc.scoring.initial});
    const auto terms = rt.score_terms();
    for (std::size_t i = 0; i < sc.scoring.terms.size(); ++i) {
      const auto& d = sc.scoring.terms[i];
      const auto& t = terms[i];
      using K = dsl::ScoreTermDesc::Kind;
      if (d.kind == K::metric) {
        const char* of = d.of == dsl::ScoreTermDesc::Of::increase   ? "increase of "
                         : d.of == dsl::ScoreTermDesc::Of::decrease ? "decrease of "
                                                                    : "";
        rep.score_lines.push_back({d.name, "metric", fmt::format("{:.4g} points per {} of the {}{}", d.points,
                                                                 d.every_text, of, d.signal),
                                   0, 0.0, t.points});
      } else {
        rep.score_lines.push_back({d.name, d.kind == K::penalty ? "penalty" : "bonus", per_text(d),
                                   d.per == dsl::ScoreTermDesc::Per::occurrence ? t.count : 0, t.seconds, t.points});
      }
    }
  }
  for (const auto& span : rt.timeline()) {
    const auto& task = sc.tasks[static_cast<std::size_t>(span.task)];
    rep.timeline.push_back({task.name, task.title, span.start, span.end >= 0 ? span.end : rt.end_time(), span.completed,
                            span.cycle});
  }
  rep.tasks_completed = rt.tasks_completed();
  rep.cycles = rt.cycles();
  const engine::SignalBus& bus = sim.bus();
  rep.sand_delivered_kg = bus_value(bus, "sand.moved");
  rep.sand_spilled_kg = bus_value(bus, "sand.spilled");
  rep.sand_in_bucket_kg = bus_value(bus, "sand.in_bucket");
  rep.sand_in_field_kg = bus_value(bus, "sand.in_field");
  rep.sand_initial_kg = bus_value(bus, "sand.initial");
  rep.sand_in_flight_kg = bus_value(bus, "sand.in_particles");
  // Fuel used and the largest roll, from the report's signals (at the HUD rate).
  const std::size_t n = rep.signal_names.size();
  const std::size_t rows = n ? rep.values.size() / n : 0;
  for (std::size_t c = 0; c < n && rows > 0; ++c) {
    if (rep.signal_names[c] == "vehicle.fuel.level") rep.fuel_used_pct = 100.0 * (rep.values[c] - rep.values[(rows - 1) * n + c]);
    if (rep.signal_names[c] == "cabin.roll") {
      double m = 0.0;
      for (std::size_t r = 0; r < rows; ++r) m = std::max(m, std::fabs(rep.values[r * n + c]));
      rep.max_roll_deg = m * 180.0 / 3.14159265358979323846;
    }
  }
}

std::string results_file(const ScenarioJob& job) {
  if (!job.results.empty()) return job.results;
  if (job.trainee.empty() && !std::getenv("HUDSIM_RESULTS")) return {};  // an anonymous run is not stored
  const std::string path = results::default_results_path();
  if (path.empty()) throw results::ResultsError("no place for the results database: set HUDSIM_RESULTS or HOME, or give --results FILE");
  return path;
}

namespace {
// Stores the run; a database that cannot take it is said (the report, when asked for, is written).
bool store_result(results::ResultsDb& db, const report::RunReport& rep, const ScenarioJob& job, const std::string& started_at,
                  int exit_code) {
  results::RunRecord rec = results::record_from_report(rep);
  rec.trainee = job.trainee.empty() ? "anonymous" : job.trainee;
  rec.started_at = started_at;
  rec.recording = job.record;
  rec.report = job.report;
  rec.batch = job.batch;
  rec.run_key = job.run_key;
  rec.params = job.params;
  rec.exit_code = exit_code;
  if (exit_code == 3) rec.status = "failed";  // a numerical failure: run again after a fix
  try {
    db.add(rec);
    return true;
  } catch (const results::ResultsError& e) {
    fmt::print(stderr, "hudsim: error: the run's result was not stored: {}{}\n", e.what(),
               job.report.empty() ? "" : fmt::format(" (its summary is in {}/summary.json)", job.report));
    return false;
  }
}
}  // namespace

int run_scenario_job(const ScenarioJob& job_in) {
  ScenarioJob job = job_in;
  if (job.scenario.empty()) job.scenario = kDefaultScenario;
  if (!job.report.empty()) std::filesystem::create_directories(job.report);
  if (job.record.empty() && !job.report.empty()) job.record = (std::filesystem::path(job.report) / "controls.rec").string();
  check_writable(job.record);
  if (!job.frames.empty() || !job.video.empty()) camera_from_name(job.camera);  // before the content loads
  // The results database: opened before the run, so that a file that is not one fails early (exit 2).
  std::unique_ptr<results::ResultsDb> db;
  const std::string results_path = results_file(job);
  if (!results_path.empty()) db = std::make_unique<results::ResultsDb>(results_path, results::ResultsDb::Mode::kReadWrite);
  const std::string started_at = results::utc_now();
  const JobContent content = load_job_content(job.scenario, job.seed, job.sets, job.machine);  // throws std::invalid_argument
  const dsl::ScenarioDesc& sc = content.scenario;

  std::unique_ptr<engine::InputSource> input;
  if (job.driver == "autopilot") input = std::make_unique<engine::Autopilot>(autopilot_config(content));
  else input = std::make_unique<engine::InputFileSource>(engine::load_input_table(job.driver));  // throws TextError

  engine::SimulationConfig config;
  config.mode = job.realtime ? engine::ClockMode::kRealTime : engine::ClockMode::kHeadless;
  config.h = content.machine.mechanism.step;
  const double duration = job.until > 0.0 ? job.until : sc.time_limit > 0.0 ? sc.time_limit + 1.0 : 1800.0;
  const auto steps = static_cast<std::int64_t>(std::llround(duration / config.h));
  auto simp = make_machine_simulation(content, std::move(input), config);  // throws std::runtime_error
  engine::Simulation& sim = *simp;
  auto systems = add_scenario_systems(sim, content, job, steps);
  TraceRecorder* trace = job.record.empty() ? nullptr : &add_trace(sim, steps);
  engine::ScenarioRuntime& rt = *systems->runtime;
  const engine::RunResult r = sim.run_steps(steps);
  engine::Recording recording = sim.recording();  // its hash is the state at the last step
  recording.source = job.scenario;
  recording.seed = job.seed;
  stamp_recording(recording, content.files, trace);  // content hashes, program, build, trace
  if (!rt.ended()) rt.finish(r.sim_time, engine::Outcome::kGoalMissed);

  const double wall = r.timing.wall_s;
  const double rtf = wall > 0 ? r.sim_time / wall : 0.0;
  std::string outcome(engine::outcome_name(rt.outcome()));
  if (rt.outcome() == engine::Outcome::kBreakdown && rt.breakdown() >= 0)
    outcome += fmt::format(" ({})", sc.breakdowns[static_cast<std::size_t>(rt.breakdown())].name);
  if (!r.ok) outcome = "numerical failure";

  if (!job.record.empty()) engine::write_recording(recording, job.record);
  bool stored = true;
  if (!job.report.empty() || db) {
    report::RunReport rep = report_from_run(sim, content, r, systems->log, {});
    rep.driver = sim.input().describe();
    rep.seed = job.seed >= 0 ? static_cast<std::uint64_t>(job.seed) : content.machine.sensors.seed;
    fill_scenario_report(*systems, content, sim, rep);
    if (!r.ok) {
      rep.outcome = "numerical_failure";
      rep.breakdown_message = r.message;
    }
    if (!job.report.empty()) report::write_report(rep, job.report);  // throws std::runtime_error
    if (db) stored = store_result(*db, rep, job, started_at, r.ok ? (rt.outcome() == engine::Outcome::kSuccess ? 0 : 1) : 3);
  }
  for (const auto& n : systems->unpublished)
    fmt::print(stderr, "hudsim: note: the machine declares the sensor '{}' but nothing publishes it: it reads 0\n", n);
  if (!job.quiet) {
    fmt::print("hudsim: scenario '{}' ({}) on the machine '{}', driven by {}\n", sc.name, job.scenario,
               content.machine.name, sim.input().describe());
    for (const auto& span : rt.timeline())
      fmt::print("  {:8.2f} - {:8.2f} s  {:<10} {}{}\n", span.start, span.end >= 0 ? span.end : rt.end_time(),
                 sc.tasks[static_cast<std::size_t>(span.task)].name, sc.tasks[static_cast<std::size_t>(span.task)].title,
                 span.completed ? "" : "  (not completed)");
    fmt::print("{}", r.timing.format());
    fmt::print("HUD: {} frames at {:.4g} Hz, {:.3f} ms a frame\n", systems->hud_frames,
               sim.scheduler().effective_rate("hud"),
               systems->hud_frames ? systems->hud_ms / static_cast<double>(systems->hud_frames) : 0.0);
    if (const SceneRecorder* sc = systems->scene)
      fmt::print("scene: {} frames ({} camera, {}x{}, {}), {:.2f} ms a frame (scene, HUD composite; "
                 "writing apart), {} triangles\n",
                 sc->frames(), job.camera, sc->last_frame().cols, sc->last_frame().rows, sc->gl_renderer(),
                 sc->ms_per_frame(), sc->renderer().triangle_count());
    fmt::print("state hash: 0x{:016x}\n", r.state_hash);
  }
  const std::string where = job.report.empty() ? std::string() : fmt::format(", report in {}", job.report);
  fmt::print("hudsim: {} after {:.1f} s simulated ({:.1f}x real time), score {:.1f}{}, {} tasks completed, {} cycles{}\n",
             outcome, r.sim_time, rtf, rt.score(), rt.passed() ? " (passed)" : "", rt.tasks_completed(), rt.cycles(),
             where);
  if (!r.ok) {
    fmt::print(stderr, "hudsim: the run failed at {}\n", r.message);
    return 3;
  }
  if (!stored) return 2;
  return rt.outcome() == engine::Outcome::kSuccess ? 0 : 1;
}

int replay_scenario_recording(const std::string& path, ReplayOptions options) {
  // The replay adds what the run had: the scenario runtime, its HUD (the signal log is the report's).
  auto holder = std::make_shared<std::unique_ptr<ScenarioSystems>>();
  options.setup = [holder](engine::Simulation& sim, const JobContent& content) {
    ScenarioJob job;
    job.progress = false;
    job.log_signals = false;
    *holder = add_scenario_systems(sim, content, job, 0);
  };
  options.fill_report = [holder](const engine::Simulation& sim, const JobContent& content, const engine::RunResult& r,
                                 report::RunReport& rep) {
    ScenarioSystems& s = **holder;
    if (!s.runtime->ended()) s.runtime->finish(r.sim_time, engine::Outcome::kGoalMissed);
    const std::string replay_outcome = rep.outcome;
    fill_scenario_report(s, content, sim, rep);
    rep.replay_notes.insert(rep.replay_notes.begin(), fmt::format("the replayed run: {}", rep.outcome));
    rep.outcome = replay_outcome;
  };
  return replay_recording(path, options);
}

}  // namespace hudsim::tools
