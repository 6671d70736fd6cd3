// `hudsim replay RECORDING`: replays recorded controls and checks the final state hash.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"
#include "tools/scenario_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("replay", "Replay a recording (hudsim run --record FILE) and check that the final "
                                           "state hash is bit-identical");
  auto path = std::make_shared<std::string>();
  sub->add_option("RECORDING", *path, "Recording file")->required()->check(CLI::ExistingFile);
  return [sub, path]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    try {
      return hudsim::tools::replay_scenario_recording(*path);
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
