// Shared by `hudsim` (the main job, cmd_main.cpp), `hudsim run` (cmd_run.cpp) and `hudsim replay`
// (cmd_replay.cpp): runs the engine with the physics plugin on the machine and world of a scenario
// (default: content/scenarios/default.scenario, the tractor in the sand yard), driven by an input
// file (default: the scripted drive content/inputs/tractor_drive.csv), and prints what it did, the
// timing summary and the state hash. The scenario's tasks do not run yet (the scenario runtime).
#pragma once

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>

#include "dsl/dsl.h"
#include "engine/engine.h"
#include "physics/plugin/physics_plugin.h"
#include "tools/replay/replay_check.h"

#ifndef HUDSIM_CONTENT_DIR
#define HUDSIM_CONTENT_DIR "content"
#endif

namespace hudsim::tools {

inline const std::string kDefaultScenario = HUDSIM_CONTENT_DIR "/scenarios/default.scenario";
inline const std::string kDefaultDrive = HUDSIM_CONTENT_DIR "/inputs/tractor_drive.csv";

struct EngineJob {
  double duration = 35.0;  // s: the scripted drive's length
  bool realtime = false;
  std::string scenario = kDefaultScenario;  // its machine and world are run
  std::string input = kDefaultDrive;        // input file
  std::string record;  // recording to write; empty: none
  std::string signals;        // CSV of all signals to write; empty: none
  double signal_rate = 100.0;  // Hz
};

inline std::string format_seconds(double s) { return fmt::format("{:.6g} s", s); }

inline void print_final_signals(const engine::SignalBus& bus) {
  std::string line;
  for (std::size_t i = 0; i < bus.size(); ++i) {
    engine::SignalId id{static_cast<std::uint32_t>(i)};
    const auto& unit = bus.info(id).unit;
    line += fmt::format("{}{} = {:.6g}{}{}", line.empty() ? "" : ", ", bus.info(id).name, bus.get(id),
                        unit == "1" ? "" : " ", unit == "1" ? "" : unit);
  }
  fmt::print("final signals: {}\n", line);
}

// Fails early (before a long run) when an output file cannot be written.
inline void check_writable(const std::string& path) {
  if (path.empty()) return;
  std::ofstream f(path, std::ios::app);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
}

// The machine and world of a scenario file; throws TextError-like runtime_error with the diagnostics.
struct JobContent {
  dsl::MachineDesc machine;
  dsl::WorldDesc world;
  std::string scenario_name;
  std::string scenario_path;                // as given
  std::vector<engine::RecordedFile> files;  // every content file the load read, hashed (replay_check.h)
  dsl::ScenarioDesc scenario;               // its tasks, conditions, breakdowns, alarms, score
  dsl::HudLayout hud;
};
// Loads and checks a scenario (throws std::invalid_argument with the rendered diagnostics). The
// scenario sets the machine's starting fuel; `seed` (when >= 0) replaces the sensors' noise seed.
inline JobContent load_job_content(const std::string& scenario, std::int64_t seed = -1) {
  dsl::Session session;
  dsl::ContentTree tree;
  if (!dsl::load_scenario(session, scenario, tree)) throw std::invalid_argument(session.diags.render_text());
  tree.machine.vehicle.fuel.initial_level = tree.scenario.fuel_start;
  if (seed >= 0) tree.machine.sensors.seed = static_cast<std::uint64_t>(seed);
  JobContent c{tree.machine, tree.world, tree.scenario.name, scenario, content_files(session, tree.machine, scenario)};
  c.scenario = std::move(tree.scenario);
  c.hud = std::move(tree.hud);
  return c;
}

inline std::unique_ptr<engine::Simulation> make_machine_simulation(const JobContent& content,
                                                                   std::unique_ptr<engine::InputSource> source,
                                                                   engine::SimulationConfig config) {
  auto plugin = std::make_unique<physics::MachinePlugin>();
  auto sim = std::make_unique<engine::Simulation>(std::move(plugin), std::move(source), config);
  sim->load(content.machine, content.world);  // throws std::runtime_error naming the file
  return sim;
}

// The signals the run summary follows (those the machine publishes).
inline const std::vector<std::string>& summary_signals() {
  static const std::vector<std::string> names = {
      "gear", "vehicle.speed", "engine.speed", "vehicle.heading", "bucket.height", "bucket.tilt", "cabin.roll",
      "fuel.level", "hydraulics.pressure",
      // element signals where the machine has no such sensor
      "vehicle.gear", "vehicle.engine.speed", "joint.boom.position", "joint.bucket_pin.position",
      "hydraulics.pump_line.pressure", "servo.steer.target"};
  return names;
}

// Returns the exit code: 0 ran to the end, 1 the run failed (plugin step failed), 2 bad input.
inline int run_engine_job(const EngineJob& job) {
  check_writable(job.record);
  check_writable(job.signals);
  const JobContent content = load_job_content(job.scenario);  // throws std::invalid_argument
  std::unique_ptr<engine::InputSource> source;
  if (job.input.empty()) source = std::make_unique<engine::ScriptedDriver>();
  else source = std::make_unique<engine::InputFileSource>(engine::load_input_table(job.input));  // throws TextError

  engine::SimulationConfig config;
  config.mode = job.realtime ? engine::ClockMode::kRealTime : engine::ClockMode::kHeadless;
  config.h = content.machine.mechanism.step;
  auto simp = make_machine_simulation(content, std::move(source), config);
  engine::Simulation& sim = *simp;
  // The recording's signal trace, so a replay can say how far each signal drifted.
  TraceRecorder* trace = job.record.empty() ? nullptr : &add_trace(sim, std::llround(job.duration / config.h));
  engine::SignalLog* log = nullptr;
  if (!job.signals.empty()) {
    auto owned = std::make_unique<engine::SignalLog>(sim.bus(), std::vector<std::string>{});
    const auto rate = engine::Rate::hz(job.signal_rate);
    owned->reserve(static_cast<std::size_t>(std::llround(job.duration / config.h) / rate.period(config.h) + 2));
    log = owned.get();
    sim.add_system({"signal-log", engine::Stage::kRecord, rate}, std::move(owned));
  }
  // What it did: the machine's main signals every 2.5 s.
  std::vector<std::string> followed;
  for (const auto& n : summary_signals())
    if (sim.bus().find(n) && followed.size() < 9) followed.push_back(n);
  auto summary_owned = std::make_unique<engine::SignalLog>(sim.bus(), followed);
  const auto summary_rate = engine::Rate::hz(0.4);
  summary_owned->reserve(static_cast<std::size_t>(std::llround(job.duration / config.h) / summary_rate.period(config.h) + 2));
  engine::SignalLog* summary = summary_owned.get();
  sim.add_system({"summary", engine::Stage::kRecord, summary_rate}, std::move(summary_owned));
  const engine::RunResult r = sim.run(job.duration);

  fmt::print("hudsim: ran the machine '{}' ({}) in the world '{}' of the scenario '{}' for {} ({} steps of h = {:.4g} ms), "
             "{}, driven by {}. The scenario's tasks do not run yet (the scenario runtime is a later issue).\n",
             content.machine.name, content.machine.source_file, content.world.name, content.scenario_name,
             format_seconds(r.sim_time), r.steps, config.h * 1e3,
             job.realtime ? "paced in real time" : "headless (as fast as possible)", sim.input().describe());
  // Values in the sensors' display units (rpm, km/h, deg, ...), element signals in SI.
  std::vector<double> factor;
  std::string header = fmt::format("{:>7}", "t (s)");
  for (const auto& n : followed) {
    const dsl::SensorDesc* d = content.machine.sensors.find(n);
    factor.push_back(d && d->unit_factor != 0.0 ? d->unit_factor : 1.0);
    header += fmt::format(" {:>16}", d && !d->unit.empty() ? n + " (" + d->unit + ")" : n);
  }
  fmt::print("what it did (every {:.4g} s):\n{}\n", 1.0 / sim.scheduler().effective_rate("summary"), header);
  for (std::size_t row = 0; row < summary->rows(); ++row) {
    std::string line = fmt::format("{:7.2f}", summary->time(row));
    for (std::size_t c = 0; c < followed.size(); ++c) line += fmt::format(" {:16.4g}", summary->value(row, c) / factor[c]);
    fmt::print("{}\n", line);
  }
  std::string systems;
  for (const char* name : {"input", "physics", "poses", "signal-log"}) {
    if (!log && std::string_view(name) == "signal-log") continue;
    const auto k = sim.scheduler().period(name);
    systems += fmt::format("{}{} ({})", systems.empty() ? "" : ", ", name,
                           k == 1 ? std::string("every step")
                                  : fmt::format("every {} steps, {:.4g} Hz", k, sim.scheduler().effective_rate(name)));
  }
  fmt::print("systems in order: {}\n", systems);
  fmt::print("{}", r.timing.format());
  fmt::print("state hash: 0x{:016x}\n", r.state_hash);
  if (!job.record.empty()) {
    engine::Recording rec = sim.recording();
    rec.source = job.scenario;
    stamp_recording(rec, content.files, trace);  // content hashes, program, build, trace
    engine::write_recording(rec, job.record);
    fmt::print("controls recorded to {} ({} changes); check it with: hudsim replay {}\n", job.record,
               sim.recorder().changes().size(), job.record);
  }
  if (log) {
    log->write_csv(job.signals);
    fmt::print("signals written to {} ({} rows at {:.4g} Hz)\n", job.signals, log->rows(),
               sim.scheduler().effective_rate("signal-log"));
  }
  if (!r.ok) {
    fmt::print(stderr, "hudsim: the run failed at {}\n", r.message);
    return 1;
  }
  return 0;
}

// `hudsim replay` is tools/replay/replay_check.h: replay_recording(path, options).

}  // namespace hudsim::tools
