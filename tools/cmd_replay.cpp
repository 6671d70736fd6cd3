// `hudsim replay RECORDING [--report DIR]`: checks what the recording depends on (content files,
// program version, build), replays the recorded controls, and reports how far each signal drifted
// and whether the final state hash is bit-identical.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"
#include "tools/scenario_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("replay", "Replay a recording (hudsim run --record FILE): say what differs from the "
                                           "recorded run (content files, program, build), how far each signal drifted, "
                                           "and whether the final state hash is bit-identical (exit 0) or not (exit 1)");
  auto path = std::make_shared<std::string>();
  auto options = std::make_shared<hudsim::tools::ReplayOptions>();
  sub->add_option("RECORDING", *path, "Recording file")->required()->check(CLI::ExistingFile);
  sub->add_option("--report", options->report_dir, "Write the run report (summary.json, signals.csv, plots, report.html) to DIR");
  return [sub, path, options]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    try {
      return hudsim::tools::replay_scenario_recording(*path, *options);
    } catch (const hudsim::engine::TextError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return 2;
    } catch (const std::exception& e) {  // the recorded scenario cannot be loaded or assembled
      fmt::print(stderr, "hudsim replay: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
