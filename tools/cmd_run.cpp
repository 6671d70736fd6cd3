// `hudsim run [SCENARIO]`: runs a scenario (its tasks, breakdowns, goal, score and HUD) headless as
// fast as possible or paced in real time, driven by the autopilot or a controls file.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"
#include "tools/scenario_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("run", "Run a scenario (default: the sand-moving task) headless with the autopilot "
                                        "or a controls file; print its outcome, score and timing");
  auto job = std::make_shared<hudsim::tools::ScenarioJob>();
  sub->add_option("SCENARIO", job->scenario, "Scenario file (default: content/scenarios/default.scenario)")
      ->check(CLI::ExistingFile);
  sub->add_option("--driver", job->driver,
                  "'autopilot' (the built-in expert driver) or a time-stamped controls file (CSV 't,<control>,...'; "
                  "see engine/engine_input.h)")
      ->capture_default_str();
  sub->add_option("--report", job->report, "Write the run's report (summary, signals, recording, plots) to this folder");
  sub->add_option("--frames", job->frames, "Write the scene + HUD frames (PNG, at --frame-rate) to this folder");
  sub->add_option("--video", job->video, "Write the scene + HUD frames as a video (MJPG in .avi) to this file");
  sub->add_option("--camera", job->camera, "Camera of the frames and the video: cabin, chase or top")->capture_default_str();
  sub->add_option("--frame-rate", job->frame_rate, "Frames per simulated second of --frames and --video")
      ->check(hudsim::tools::number_in(0.1, 240.0))
      ->capture_default_str();
  sub->add_option("--frame-size", job->frame_size, "Size WxH of the frames and the video")->capture_default_str();
  sub->add_option("--msaa", job->msaa, "Samples per pixel of the scene: 1 (none), 2, 4 or 8")
      ->check(CLI::IsMember({1, 2, 4, 8}))
      ->capture_default_str();
  sub->add_option("--until,--duration", job->until, "End the run at this simulated time in s at the latest "
                                                    "(default: the scenario's time limit)")
      ->check(hudsim::tools::number_in(1e-3, 86400.0));
  sub->add_option("--seed", job->seed, "Seed of the sensors' noise (default: the machine's)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 62));
  sub->add_flag("--realtime", job->realtime, "Pace every step to real time (default: as fast as possible)");
  sub->add_option("--record", job->record, "Write the controls of every step to this recording file");
  sub->add_flag("--quiet", job->quiet, "Print only the outcome line");
  sub->add_option("--set", job->sets, "Change a content value before the run: PATH=VALUE, e.g. "
                                      "'scenario.fuel.start=30 %' or machine.vehicle.fuel.tank=120L (repeatable)");
  sub->add_option("--machine", job->machine, "Run this machine file in place of the scenario's")->check(CLI::ExistingFile);
  sub->add_option("--trainee", job->trainee, "Store the run under this trainee in the results database");
  sub->add_option("--results", job->results, "The results database (SQLite; default: $HUDSIM_RESULTS or "
                                              "~/.local/share/hudsim/results.db, used when --trainee is given)");
  // Set by `hudsim batch` for its runs (stored with the result).
  sub->add_option("--batch", job->batch, "")->group("");
  sub->add_option("--run-key", job->run_key, "")->group("");
  sub->add_option("--params", job->params, "")->group("");
  return [sub, job]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    try {
      return hudsim::tools::run_scenario_job(*job);
    } catch (const hudsim::engine::TextError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return 2;
    } catch (const hudsim::engine::SignalBindError& e) {
      fmt::print(stderr, "hudsim: error: {}\n", e.what());
      return 2;
    } catch (const std::invalid_argument& e) {  // content diagnostics
      fmt::print(stderr, "{}", e.what());
      return 2;
    } catch (const std::runtime_error& e) {  // the machine cannot be assembled
      fmt::print(stderr, "hudsim: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
