// The physics side of `hudsim play`: one attempt of a scenario on its own thread, stepping the
// machine at h paced to wall-clock time (engine::ClockMode::kRealTime), with the scenario runtime,
// the signal log and the motion platform; the HUD and the scene are drawn by the window's thread
// from the snapshots this thread publishes (play_snapshot.h). The two threads share only:
//   TripleBuffer<DeviceState>   window -> physics: the devices' state (lock-free, never waits)
//   TripleBuffer<PlaySnapshot>  physics -> window: poses, sand, signals, HUD state (never waits)
//   atomics                     commands (pause, restart, quit), the attempt's end
// The physics thread never waits on the window: a slow frame only means older snapshots are skipped.
//
// At the end of an attempt (goal, breakdown, time limit, the script's quit or Escape) it writes the
// same report folder as `hudsim run --report` (summary.json, signals.csv, plots, report.html,
// controls.rec) through the same code, and hands the window a PlayResult. PlayResult::report is the
// one hook for a results database: every finished attempt passes through finish_attempt().
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "dsl/desc_input_map.h"
#include "tools/hudsim_engine_job.h"
#include "tools/play/play_input_map.h"
#include "tools/play/play_input_script.h"
#include "tools/play/play_snapshot.h"
#include "tools/play/play_triple_buffer.h"
#include "tools/report/run_report.h"

namespace hudsim::play {

struct PlayOptions {
  std::string scenario;              // default: content/scenarios/default.scenario
  std::string trainee = "trainee";
  std::string controls;              // the controls file (default: content/controls/default.controls)
  std::string input_script;          // empty: the live devices
  std::string report = "play-report";  // the report folder of each finished attempt
  std::string camera = "cabin";
  std::string frame_size = "1280x720";  // the window's and the scene's size
  int msaa = 0;  // samples per pixel; 0: 4 on a GPU, 1 on a software rasteriser (play_window.cpp)
  double until = 0.0;                // s of simulated time at the latest (0: the scenario's time limit + 1 s)
  double fps = 30.0;                 // the drawing thread's frame cap
  bool fullscreen = false;
  bool sound = true;
  bool motion = true;                // send the motion platform's datagrams (when the controls file has a motion block)
  std::string screenshot;            // PNG of the last frame of an attempt (and FILE_end.png of its end screen)
  std::string results;               // the results database each finished attempt is stored in (empty: none)
};

struct PlayResult {
  report::RunReport report;          // as `hudsim run --report` writes it (the results-database hook)
  engine::RunResult run;
  int exit_code = 1;                 // as `hudsim run`: 0 success, 1 breakdown / goal missed / time limit, 3 numerical failure
  std::string outcome_line;          // "success after 312.4 s simulated, score 87.5 (passed), ..."
  std::uint64_t motion_sent = 0, motion_dropped = 0;
  bool quit = false;                 // ended by Escape / the script's quit (not by the scenario)
  std::int64_t result_id = 0;        // its row in the results database (0: not stored)
};

enum class Command : int { kNone = 0, kPause = 1, kRestart = 2, kQuit = 3 };

class PlaySession {
 public:
  PlaySession(const tools::JobContent& content, const dsl::InputMapDesc& map, const PlayOptions& options,
              const InputScript* script);
  ~PlaySession();

  // Builds the next attempt's simulation on the calling thread (content errors throw here), then
  // starts its step loop on the physics thread. Ends the previous attempt first (a restart).
  void start_attempt();
  // The index of a signal in PlaySnapshot::signals (valid after the first start_attempt()).
  std::optional<std::size_t> signal_index(const std::string& name) const;
  // The first attempt's machine plugin (for the scene's meshes, read before its thread runs).
  const physics::MachinePlugin& plugin() const;
  // Pause toggles; restart and quit end the attempt (restart: without a report).
  void command(Command c);
  bool paused() const { return paused_.load(); }
  // The attempt ended by itself (goal, breakdown, limit, quit): result() is ready. Then join().
  bool ended() const { return ended_.load(std::memory_order_acquire); }
  void join();
  const PlayResult& result() const { return result_; }
  std::uint64_t attempt() const { return attempt_; }
  // The process's memory is locked in RAM (start_attempt locks it before the first attempt's build).
  bool memory_locked() const { return memory_locked_; }
  // The last attempt's physics thread ran with real-time scheduling (SCHED_FIFO).
  bool realtime() const { return realtime_.load(); }

  TripleBuffer<PlaySnapshot>& snapshots() { return snapshots_; }
  TripleBuffer<DeviceState>& devices() { return devices_; }
  const tools::JobContent& content() const { return content_; }
  const dsl::InputMapDesc& input_map() const { return map_; }
  double h() const { return content_.machine.mechanism.step; }

 private:
  void build_attempt();
  void run_attempt();
  void finish_attempt(engine::Simulation& sim, const engine::RunResult& r);

  const tools::JobContent& content_;
  const dsl::InputMapDesc& map_;
  PlayOptions options_;
  const InputScript* script_;
  TripleBuffer<PlaySnapshot> snapshots_;
  TripleBuffer<DeviceState> devices_;
  std::unique_ptr<engine::Simulation> sim_;
  std::unique_ptr<struct AttemptSystems> systems_;
  std::int64_t steps_ = 0;
  std::thread thread_;
  std::atomic<int> command_{0};
  std::atomic<bool> paused_{false}, ended_{false}, realtime_{false};
  bool memory_locked_ = false;  // mlockall(MCL_CURRENT | MCL_FUTURE) succeeded (once a session)
  std::uint64_t attempt_ = 0;
  std::string attempt_started_;  // UTC, for the results database
  PlayResult result_;
};

}  // namespace hudsim::play
