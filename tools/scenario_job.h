// `hudsim run` and the main job: a scenario run headless (or paced in real time) with the scenario
// runtime, the HUD at its rate, a driver (the autopilot or a time-stamped controls file), and the
// run's outputs (recording, signals, report). Replay builds the same simulation.
//
// The systems of a scenario run, in order (engine/engine_scheduler.h):
//   input (every step) -> physics (every step) -> poses (60 Hz) -> scenario-ack (every step)
//   -> scenario (100 Hz) -> hud (10 Hz: renders the HUD frame) -> signal-log (10 Hz) -> progress
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "engine/engine.h"
#include "engine/engine_autopilot.h"
#include "engine/engine_scenario.h"
#include "tools/report/run_report.h"

namespace hudsim::tools {

struct ScenarioJob {
  std::string scenario;            // default: content/scenarios/default.scenario
  std::string driver = "autopilot";  // "autopilot" or a controls file (CSV, engine/engine_input.h)
  std::string report;              // folder for the report; empty: none
  std::string frames;              // folder for HUD frames (PNG at the HUD rate); empty: none
  std::string record;              // recording file; empty: DIR/controls.rec when there is a report
  double until = 0.0;              // s: end the run here at the latest (0: the scenario's time limit, or 30 min)
  std::optional<std::uint64_t> seed;  // the sensors' noise seed (default: the machine's)
  bool realtime = false;
  bool progress = true;            // a progress bar on a terminal (never when stderr is not one)
  double hud_rate = 10.0;          // Hz
  double scenario_rate = 100.0;    // Hz
  bool quiet = false;              // one line only (the main job)
};

// Everything a scenario run loaded: the content tree and the files it read.
struct ScenarioContent {
  dsl::ContentTree tree;
  std::vector<std::string> files;  // every content file loaded (canonical paths)
  std::vector<engine::RecordedFile> hashed;  // the same and the meshes, hashed, relative to the scenario (replay_check.h)
};
// Loads and checks a scenario; throws std::invalid_argument with the rendered diagnostics.
ScenarioContent load_scenario_content(const std::string& path, std::optional<std::uint64_t> seed);

// The autopilot's knowledge of a scenario: its world's pile and dump zone, its machine's reach.
engine::AutopilotConfig autopilot_config(const ScenarioContent& content);

// A simulation of the scenario's machine with the runtime and the HUD systems added.
struct ScenarioSim {
  std::unique_ptr<engine::Simulation> sim;
  std::unique_ptr<engine::ScenarioRuntime> runtime;
  engine::SignalLog* log = nullptr;  // every signal at the HUD rate
  const engine::Autopilot* autopilot = nullptr;
  double hud_ms = 0.0;               // total HUD render time
  std::int64_t hud_frames = 0;
  std::vector<std::string> unpublished;  // declared sensors nothing publishes (they read 0)
};
ScenarioSim make_scenario_sim(const ScenarioContent& content, std::unique_ptr<engine::InputSource> input,
                              const ScenarioJob& job, std::int64_t max_steps);

// Runs the job; returns the exit code: 0 success, 1 breakdown / goal missed / time limit, 2 bad
// input, 3 numerical failure.
int run_scenario_job(const ScenarioJob& job);

// Replays a recording of a scenario run headless (the same systems as the run): says first what
// differs from the recorded run (content files, program, build), then each signal's drift and the
// final state hash (tools/replay/replay_check.h); writes the report to options.report_dir.
// 0 bit-identical, 1 differs, 2 bad input.
struct ReplayOptions;
int replay_scenario_recording(const std::string& path, const ReplayOptions& options);

// The scenario part of a run report (tools/report/run_report.h): score, passed, tasks, cycles,
// breakdown and timeline from the runtime. The outcome word and the sand figures are the caller's.
void fill_scenario_report(const engine::ScenarioRuntime& rt, const dsl::ScenarioDesc& sc, report::RunReport& rep);

}  // namespace hudsim::tools
