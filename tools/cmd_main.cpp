// The main job: `hudsim` with no arguments. Until the scenario runtime exists, it runs what the
// engine can run today (the engine's test plugin, driven by the built-in driver, headless) and
// says so plainly.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  app.footer(
      "With no subcommand, hudsim runs the main job: today the engine's test plugin (a point-mass cart, not the "
      "tractor) for 20 s, headless, with the built-in driver; it prints the timing summary and the state hash.");
  CLI::App* root = &app;
  return [root]() -> std::optional<int> {
    if (!root->get_subcommands().empty()) return std::nullopt;  // a subcommand runs instead
    return hudsim::tools::run_engine_job(hudsim::tools::EngineJob{});
  };
});

}  // namespace
