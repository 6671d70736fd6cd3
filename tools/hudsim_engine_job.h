// Shared by `hudsim` (the main job, cmd_main.cpp), `hudsim run` (cmd_run.cpp) and `hudsim replay`
// (cmd_replay.cpp): runs the engine on what it can run today (the engine's test plugin) and prints
// plainly what ran, the timing summary and the state hash.
#pragma once

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>

#include "dsl/dsl_desc.h"
#include "engine/engine.h"

namespace hudsim::tools {

struct EngineJob {
  double duration = engine::ScriptedDriver::kDuration;  // s
  bool realtime = false;
  std::string input;   // input file; empty: the built-in driver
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

// Returns the exit code: 0 ran to the end, 1 the run failed (plugin step failed), 2 bad input.
inline int run_engine_job(const EngineJob& job) {
  check_writable(job.record);
  check_writable(job.signals);
  std::unique_ptr<engine::InputSource> source;
  if (job.input.empty()) source = std::make_unique<engine::ScriptedDriver>();
  else source = std::make_unique<engine::InputFileSource>(engine::load_input_table(job.input));  // throws TextError

  engine::SimulationConfig config;
  config.mode = job.realtime ? engine::ClockMode::kRealTime : engine::ClockMode::kHeadless;
  engine::Simulation sim(std::make_unique<engine::EngineTestCart>(), std::move(source), config);
  sim.load(dsl::MachineDesc{}, dsl::WorldDesc{});
  engine::SignalLog* log = nullptr;
  if (!job.signals.empty()) {
    auto owned = std::make_unique<engine::SignalLog>(sim.bus(), std::vector<std::string>{});
    const auto rate = engine::Rate::hz(job.signal_rate);
    owned->reserve(static_cast<std::size_t>(std::llround(job.duration / config.h) / rate.period(config.h) + 2));
    log = owned.get();
    sim.add_system({"signal-log", engine::Stage::kRecord, rate}, std::move(owned));
  }
  const engine::RunResult r = sim.run(job.duration);

  fmt::print("hudsim: no scenario runtime yet: ran the engine's test plugin ({}: a point-mass cart on a level track, "
             "not the tractor) for {} ({} steps of h = {} ms), {}, driven by {}.\n",
             sim.plugin().name(), format_seconds(r.sim_time), r.steps, config.h * 1e3,
             job.realtime ? "paced in real time" : "headless (as fast as possible)", sim.input().describe());
  std::string systems;
  for (const char* name : {"input", "physics", "poses", "signal-log"}) {
    if (!log && std::string_view(name) == "signal-log") continue;
    const auto k = sim.scheduler().period(name);
    systems += fmt::format("{}{} ({})", systems.empty() ? "" : ", ", name,
                           k == 1 ? std::string("every step")
                                  : fmt::format("every {} steps, {:.4g} Hz", k, sim.scheduler().effective_rate(name)));
  }
  fmt::print("systems in order: {}\n", systems);
  print_final_signals(sim.bus());
  fmt::print("{}", r.timing.format());
  fmt::print("state hash: 0x{:016x}\n", r.state_hash);
  if (!job.record.empty()) {
    engine::write_recording(sim.recording(), job.record);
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

// Replays a recording headless and compares the final state hash. 0 match, 1 mismatch, 2 bad input.
inline int replay_recording(const std::string& path) {
  engine::Recording rec = engine::load_recording(path);  // throws TextError
  if (rec.plugin != engine::EngineTestCart::kName) {
    fmt::print(stderr, "{}: error: recorded with the plugin '{}'; this build can replay only '{}'\n", path, rec.plugin,
               engine::EngineTestCart::kName);
    return 2;
  }
  engine::SimulationConfig config;
  config.h = rec.h;
  const std::size_t changes = rec.changes.size();
  engine::Simulation sim(std::make_unique<engine::EngineTestCart>(),
                         std::make_unique<engine::ReplaySource>(std::move(rec.changes), fmt::format("'{}'", path)),
                         config);
  sim.load(dsl::MachineDesc{}, dsl::WorldDesc{});
  const engine::RunResult r = sim.run_steps(rec.steps);
  fmt::print("hudsim replay: replayed {} ({} control changes, recorded from {}) on the engine's test plugin ({}) "
             "for {} steps of h = {} ms, headless.\n",
             path, changes, rec.source, sim.plugin().name(), r.steps, rec.h * 1e3);
  fmt::print("{}", r.timing.format());
  if (!r.ok) {
    fmt::print(stderr, "hudsim replay: the run failed at {}\n", r.message);
    return 1;
  }
  if (r.state_hash != rec.state_hash) {
    fmt::print("replay MISMATCH: final state hash 0x{:016x}, the recording says 0x{:016x}\n", r.state_hash,
               rec.state_hash);
    return 1;
  }
  fmt::print("replay OK: final state hash 0x{:016x} matches the recording (bit-identical)\n", r.state_hash);
  return 0;
}

}  // namespace hudsim::tools
