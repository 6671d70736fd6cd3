// The main job: `hudsim` with no arguments. Until the scenario runtime exists, it runs the machine
// and world of the default scenario (the tractor in the sand yard) headless with the scripted drive
// content/inputs/tractor_drive.csv, and says so plainly.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  app.footer(
      "With no subcommand, hudsim runs the main job: the tractor of the default scenario in its world for 35 s, "
      "headless, with the scripted drive (drive off, lift, tilt, turn, lower and dump, stop); it prints what the "
      "machine did, the timing summary and the state hash.");
  CLI::App* root = &app;
  return [root]() -> std::optional<int> {
    if (!root->get_subcommands().empty()) return std::nullopt;  // a subcommand runs instead
    try {
      return hudsim::tools::run_engine_job(hudsim::tools::EngineJob{});
    } catch (const std::exception& e) {
      fmt::print(stderr, "hudsim: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
