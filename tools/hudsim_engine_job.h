// Shared by `hudsim` (the main job), `hudsim run` and `hudsim replay` (tools/scenario_job.h,
// tools/replay/replay_check.h): a scenario's content loaded once (machine, world, scenario, HUD and
// the hashes of every file read) and the simulation of its machine with the physics plugin.
#pragma once

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>

#include "dsl/dsl.h"
#include "tools/content_check.h"
#include "engine/engine.h"
#include "physics/plugin/physics_plugin.h"
#include "tools/replay/replay_check.h"

#ifndef HUDSIM_CONTENT_DIR
#define HUDSIM_CONTENT_DIR "content"
#endif

namespace hudsim::tools {

inline const std::string kDefaultScenario = HUDSIM_CONTENT_DIR "/scenarios/default.scenario";

// Fails early (before a long run) when an output file cannot be written.
inline void check_writable(const std::string& path) {
  if (path.empty()) return;
  std::ofstream f(path, std::ios::app);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
}

// The machine and world of a scenario file; throws TextError-like runtime_error with the diagnostics.
struct JobContent {
  dsl::MachineDesc machine;
  dsl::WorldDesc world;
  std::string scenario_name;
  std::string scenario_path;                // as given
  std::vector<engine::RecordedFile> files;  // every content file the load read, hashed (replay_check.h)
  dsl::ScenarioDesc scenario;               // its tasks, conditions, breakdowns, alarms, score
  dsl::HudLayout hud;
};
// Loads and checks a scenario (throws std::invalid_argument with the rendered diagnostics). The
// scenario sets the machine's starting fuel; `seed` (when >= 0) replaces the sensors' noise seed.
// `sets` are `PATH=VALUE` overrides (dsl/dsl_override.h) and `machine` a machine file loaded in
// place of the scenario's (a batch's axes).
inline JobContent load_job_content(const std::string& scenario, std::int64_t seed = -1,
                                   const std::vector<std::string>& sets = {}, const std::string& machine = {}) {
  dsl::Session session;
  dsl::ContentTree tree;
  for (const auto& text : sets) {
    dsl::ValueOverride o;
    if (dsl::parse_override(session, text, o)) session.overrides.push_back(std::move(o));
  }
  if (session.diags.has_errors()) throw std::invalid_argument(session.diags.render_text());
  session.machine_replacement = machine;
  // The one content check (tools/content_check.h): what hudlint refuses, every run refuses, with the
  // same diagnostics.
  const int index = dsl::load_and_check(session, scenario, tree, content_checks());
  if (index >= 0 && !session.diags.has_errors() && tree.scenario_file != index)
    session.diags.error("E020", session.loaded(index).ast.header_range,
                        fmt::format("expected a scenario file, got a {} file", session.loaded(index).ast.kind));
  if (index < 0 && !session.diags.has_errors())
    session.diags.error("E001", {}, fmt::format("cannot read file '{}'", scenario)).file = scenario;
  if (session.diags.has_errors()) throw std::invalid_argument(render_refusal(session, "hudsim", scenario));
  tree.machine.vehicle.fuel.initial_level = tree.scenario.fuel_start;
  if (seed >= 0) tree.machine.sensors.seed = static_cast<std::uint64_t>(seed);
  JobContent c{tree.machine, tree.world, tree.scenario.name, scenario, content_files(session, tree.machine, scenario),
               std::move(tree.scenario), std::move(tree.hud)};
  return c;
}

inline std::unique_ptr<engine::Simulation> make_machine_simulation(const JobContent& content,
                                                                   std::unique_ptr<engine::InputSource> source,
                                                                   engine::SimulationConfig config) {
  auto plugin = std::make_unique<physics::MachinePlugin>();
  auto sim = std::make_unique<engine::Simulation>(std::move(plugin), std::move(source), config);
  sim->load(content.machine, content.world);  // throws std::runtime_error naming the file
  return sim;
}

// `hudsim replay` is tools/replay/replay_check.h: replay_recording(path, options).

}  // namespace hudsim::tools
