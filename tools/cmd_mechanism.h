// Shared by the machine commands (cmd_simulate.cpp, cmd_model_info.cpp): loads a machine file (and
// a world file) through the one content check (tools/content_check.h) and assembles the whole
// machine. Every refusal, of the schema, the lints or the builders, is printed as hudlint prints
// it. Every section of the machine file is part of the assembly; none is dropped.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dsl/dsl.h"
#include "physics/physics.h"
#include "tools/content_check.h"

namespace hudsim::tools {

// The machine and world files of a command, loaded into one session (the assembly's findings are
// reported against their text).
struct MachineInput {
  dsl::Session session;
  dsl::ContentTree machine_tree, world_tree;
  dsl::MachineDesc& machine() { return machine_tree.machine; }
  dsl::WorldDesc& world() { return world_tree.world; }
};

// Returns the loaded input, or prints the diagnostics and returns nothing. An empty world path is
// the default world: flat rigid ground at z = 0, g = 9.81 m/s^2.
inline std::unique_ptr<MachineInput> load_machine_input(const std::string& machine, const std::string& world,
                                                        const char* program) {
  auto in = std::make_unique<MachineInput>();
  if (!load_checked(in->session, machine, in->machine_tree, program)) return nullptr;
  if (in->machine_tree.machine_file < 0) {
    std::fprintf(stderr, "%s: error: %s is not a machine file (its header names another kind)\n", program,
                 machine.c_str());
    return nullptr;
  }
  if (in->machine().mechanism.empty()) {
    std::fprintf(stderr, "%s: error: the machine has no mechanism (bodies and joints)\n", machine.c_str());
    return nullptr;
  }
  if (!world.empty()) {
    if (!load_checked(in->session, world, in->world_tree, program)) return nullptr;
    if (in->world_tree.world_file < 0 || in->world_tree.machine_file >= 0) {
      std::fprintf(stderr, "%s: error: %s is not a world file\n", program, world.c_str());
      return nullptr;
    }
  }
  return in;
}

// Assembles `d` in `w`; a refusal is reported through the input's session, as hudlint reports it.
inline std::unique_ptr<physics::Machine> assemble(MachineInput& in, const dsl::MachineDesc& d, const dsl::WorldDesc& w,
                                                  const char* program) {
  try {
    return physics::assemble_machine(d, w);
  } catch (const std::exception& e) {
    dsl::report_finding(in.session, finding_of(e));
    print_if_errors(in.session, program, d.source_file);
    return nullptr;
  }
}

}  // namespace hudsim::tools
