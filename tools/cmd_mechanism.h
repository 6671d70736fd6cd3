// Shared by the mechanism commands (cmd_simulate.cpp, cmd_model_info.cpp): loads a machine file's
// mechanism into a physics model, with the DSL's diagnostics on bad input.
#pragma once

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "dsl/dsl.h"
#include "physics/physics.h"

namespace hudsim::tools {

// Returns the description, or prints the diagnostics and returns nothing.
inline std::optional<dsl::MachineDesc> load_mechanism_desc(const std::string& path) {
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

inline std::optional<physics::Model> build_mechanism(const std::string& path, const dsl::MechanismDesc& d) {
  try {
    return physics::build_model(d);
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    if (msg.find(".machine:") != std::string::npos) std::fprintf(stderr, "%s: error: %s\n", "hudsim", msg.c_str());
    else std::fprintf(stderr, "%s: error: %s\n", path.c_str(), msg.c_str());
    return std::nullopt;
  }
}

}  // namespace hudsim::tools
