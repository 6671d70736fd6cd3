// Subcommands of `hudsim` register themselves from their own file (tools/cmd_<name>.cpp), so each
// command is one file and adding one touches nothing else.
//
//   static const bool registered = hudsim::tools::register_command([](CLI::App& app) {
//     auto* sub = app.add_subcommand("simulate", "Simulate a mechanism file");
//     auto opts = std::make_shared<Options>();
//     sub->add_option("MODEL", opts->model)->required();
//     return [sub, opts]() -> std::optional<int> {
//       if (!sub->parsed()) return std::nullopt;  // not this command
//       return run_simulate(*opts);               // exit code
//     };
//   });
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <vector>

namespace hudsim::tools {

// Returns the exit code when its subcommand was chosen, nothing otherwise.
using CommandRun = std::function<std::optional<int>()>;
using CommandSetup = std::function<CommandRun(CLI::App&)>;

inline std::vector<CommandSetup>& command_setups() {
  static std::vector<CommandSetup> setups;
  return setups;
}
inline bool register_command(CommandSetup setup) {
  command_setups().push_back(std::move(setup));
  return true;
}

}  // namespace hudsim::tools
