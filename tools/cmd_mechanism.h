// Shared by the machine commands (cmd_simulate.cpp, cmd_model_info.cpp, the engine job): loads a
// machine file (and a world file) and assembles the whole machine, with the DSL's diagnostics on
// bad input. Every section of the machine file is part of the assembly; none is dropped.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dsl/dsl.h"
#include "physics/physics.h"

namespace hudsim::tools {

// Returns the description, or prints the diagnostics and returns nothing.
inline std::optional<dsl::MachineDesc> load_machine_desc(const std::string& path) {
  dsl::Session session;
  dsl::MachineDesc desc;
  if (!dsl::load_machine(session, path, desc)) {
    std::fputs(session.diags.render_text().c_str(), stderr);
    return std::nullopt;
  }
  if (desc.mechanism.empty()) {
    std::fprintf(stderr, "%s: error: the machine has no mechanism (bodies and joints)\n", path.c_str());
    return std::nullopt;
  }
  return desc;
}

// An empty path is the default world: flat rigid ground at z = 0, g = 9.81 m/s^2.
inline std::optional<dsl::WorldDesc> load_world_desc(const std::string& path) {
  dsl::WorldDesc world;
  if (path.empty()) return world;
  dsl::Session session;
  if (!dsl::load_world(session, path, world)) {
    std::fputs(session.diags.render_text().c_str(), stderr);
    return std::nullopt;
  }
  return world;
}

inline std::unique_ptr<physics::Machine> assemble(const dsl::MachineDesc& d, const dsl::WorldDesc& w) {
  try {
    return physics::assemble_machine(d, w);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hudsim: error: %s\n", e.what());
    return nullptr;
  }
}

}  // namespace hudsim::tools
