// `hudsim run` and the main job: a scenario run headless (or paced in real time) with the scenario
// runtime, the HUD at its rate, a driver (the autopilot or a time-stamped controls file), and the
// run's outputs: the recording (with content hashes, build and a signal trace) and the report
// (summary.json, signals.csv, plots, report.html). `hudsim replay` adds the same systems.
//
// The systems of a scenario run, in order (engine/engine_scheduler.h):
//   input (every step) -> physics (every step) -> poses (60 Hz) -> scenario-ack (every step)
//   -> scenario (100 Hz) -> hud (10 Hz: renders the HUD frame) -> signal-log (10 Hz) -> trace (5 Hz)
//   -> progress
// The step time of the report is the loop integration (input to scenario); the HUD and recording
// systems are timed apart.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "engine/engine.h"
#include "engine/engine_autopilot.h"
#include "engine/engine_scenario.h"
#include "tools/hudsim_engine_job.h"
#include "tools/replay/replay_check.h"
#include "tools/report/run_report.h"

namespace hudsim::tools {

struct ScenarioJob {
  std::string scenario;              // default: content/scenarios/default.scenario
  std::string driver = "autopilot";  // "autopilot" or a controls file (CSV, engine/engine_input.h)
  std::string report;                // folder for the report; empty: none
  std::string frames;                // folder for scene + HUD frames (PNG at frame_rate); empty: none
  std::string video;                 // video of scene + HUD (MJPG in AVI at frame_rate); empty: none
  std::string camera = "cabin";      // the scene's camera for frames and video: cabin, chase, top
  double frame_rate = 10.0;          // Hz of simulated time, frames and video
  std::string frame_size = "1280x720";
  int msaa = 4;                      // samples per pixel of the scene (1: no multisampling)
  std::string record;                // recording file; empty: DIR/controls.rec when there is a report
  double until = 0.0;                // s: end the run here at the latest (0: the time limit + 1 s, or 30 min)
  std::int64_t seed = -1;            // the sensors' noise seed (-1: the machine's)
  bool realtime = false;
  bool progress = true;              // a progress bar on a terminal (never when stderr is not one)
  double hud_rate = 10.0;            // Hz
  double scenario_rate = 100.0;      // Hz
  bool log_signals = true;           // every signal at the HUD rate, for the report
  bool hud = true;                   // render the HUD on the simulation's thread (play draws it on its own)
  bool quiet = false;                // one line only (the main job)
  // Content changes before the load (a batch's sweeps): `PATH=VALUE` (dsl/dsl_override.h) and a
  // machine file in place of the scenario's.
  std::vector<std::string> sets;
  std::string machine;
  // The results database (tools/results/results_db.h): the run is stored when a trainee or a file
  // is given (or HUDSIM_RESULTS is set); empty results: the default path.
  std::string trainee;
  std::string results;
  std::string batch, run_key, params;  // a batch's run: its batch, id and swept values
};

// The autopilot's knowledge of a scenario: its world's pile and dump zone, its machine's reach.
engine::AutopilotConfig autopilot_config(const JobContent& content);

// The systems a scenario adds to a simulation of its machine (after load, before the run).
struct ScenarioSystems {
  std::unique_ptr<engine::ScenarioRuntime> runtime;
  engine::SignalLog* log = nullptr;  // every signal at the HUD rate (null without log_signals)
  double hud_ms = 0.0;               // total HUD render time
  std::int64_t hud_frames = 0;
  const class SceneRecorder* scene = nullptr;  // the scene view (null without frames or video)
  std::vector<std::string> unpublished;  // declared sensors nothing publishes (they read 0)
};
std::unique_ptr<ScenarioSystems> add_scenario_systems(engine::Simulation& sim, const JobContent& content,
                                                      const ScenarioJob& job, std::int64_t max_steps);

// The scenario's part of a run report: outcome, breakdown, score lines, timeline, sand, fuel, roll.
void fill_scenario_report(const ScenarioSystems& s, const JobContent& content, const engine::Simulation& sim,
                          report::RunReport& rep);

// The results database a job stores its run in (empty: none): --results, else the default path
// (results_db.h) when a trainee is named or HUDSIM_RESULTS is set.
std::string results_file(const ScenarioJob& job);

// Runs the job; returns the exit code: 0 success, 1 breakdown / goal missed / time limit, 2 bad
// input, 3 numerical failure.
int run_scenario_job(const ScenarioJob& job);

// `hudsim replay RECORDING [--report DIR]` with the scenario's systems (replay_check.h).
int replay_scenario_recording(const std::string& path, ReplayOptions options);

}  // namespace hudsim::tools
