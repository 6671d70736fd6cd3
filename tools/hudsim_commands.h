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
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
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

// A command-line number in [lo, hi] (or (lo, hi] when lo_open), with a message a user can read.
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
  const std::string range = (lo_open ? "(" : "[") + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v))
          return "'" + text + "' is not a number";
        if (v < lo || (lo_open && v == lo) || v > hi) return "'" + text + "' is outside " + range;
        return {};
      },
      "NUMBER in " + range);
}

}  // namespace hudsim::tools
