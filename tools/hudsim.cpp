// hudsim: run a scenario headless, simulate a mechanism, print model information, benchmark.
// Each subcommand lives in tools/cmd_<name>.cpp and registers itself (tools/hudsim_commands.h).
#include <cstdio>
#include <exception>

#include "tools/hudsim_commands.h"
#include "tools/last_resort.h"

namespace {
int run(int argc, char** argv) {
  CLI::App app{"hudsim: real-time multibody tractor simulator with a data-driven heads-up display"};
  app.require_subcommand(0, 1);
  std::vector<hudsim::tools::CommandRun> runs;
  for (auto& setup : hudsim::tools::command_setups()) runs.push_back(setup(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (auto& run : runs)
      if (auto code = run()) return *code;
    if (app.get_subcommands().empty()) {
      // The main job (no arguments): handled by the command registered under the name "" (cmd_main.cpp).
      std::fprintf(stderr, "hudsim: no default job is available in this build\n");
      return 2;
    }
  } catch (const std::bad_alloc&) {
    throw;  // reported by the last-resort handler (with a hint)
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hudsim: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return hudsim::tools::run_guarded("hudsim", [&] { return run(argc, argv); });
}
