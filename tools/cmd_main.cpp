// The main job: `hudsim` with no arguments runs the default scenario (the sand-moving task) headless
// with the autopilot, writes its report to a default folder and prints where and the outcome.
#include <fmt/format.h>
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/scenario_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  app.footer(
      "With no subcommand, hudsim runs the main job: the default scenario (move 1.5 t of sand) headless with the "
      "autopilot; it writes the run's report to ./hudsim-report and prints the outcome in one line.");
  CLI::App* root = &app;
  return [root]() -> std::optional<int> {
    if (!root->get_subcommands().empty()) return std::nullopt;  // a subcommand runs instead
    try {
      hudsim::tools::ScenarioJob job;
      job.report = "hudsim-report";
      job.quiet = true;
      return hudsim::tools::run_scenario_job(job);
    } catch (const std::exception& e) {
      fmt::print(stderr, "hudsim: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
