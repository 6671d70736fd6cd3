// hudsim model-info MODEL [--json]: bodies, joints, cut joints, coordinates, constraint equations
// and degrees of freedom (nv - numerical rank of the constraint Jacobian at the assembled initial state).
#include <cstdio>
#include <memory>

#include "tools/cmd_mechanism.h"
#include "tools/hudsim_commands.h"

namespace hudsim::tools {
namespace {

struct Options {
  std::string model;
  bool json = false;
};

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

int run_model_info(const Options& o) {
  auto desc = load_mechanism_desc(o.model);
  if (!desc) return 2;
  auto model = build_mechanism(o.model, desc->mechanism);
  if (!model) return 2;
  const physics::Model& m = *model;
  physics::State s = physics::make_state(m);
  physics::Workspace ws = physics::make_workspace(m);
  const physics::AssemblyResult asmb = physics::assemble(m, s, ws);
  if (!asmb.ok) {
    std::fprintf(stderr, "%s: error: %s\n", o.model.c_str(), asmb.message.c_str());
    return 2;
  }
  const int rank = physics::constraint_rank(m, s, ws);
  const int dof = m.nv - rank;
  if (o.json) {
    std::string j = "{\n  \"name\": " + json_string(m.name) + ",\n  \"bodies\": [";
    for (int b = 1; b < m.body_count(); ++b) j += (b > 1 ? ", " : "") + json_string(m.bodies[b].name);
    j += "],\n  \"joints\": [";
    for (std::size_t i = 0; i < m.joints.size(); ++i)
      j += (i ? ", " : "") + std::string("{\"name\": ") + json_string(m.joints[i].name) + ", \"type\": \"" +
           physics::joint_type_name(m.joints[i].type) + "\"}";
    j += "],\n  \"cut_joints\": [";
    for (std::size_t i = 0; i < m.cuts.size(); ++i)
      j += (i ? ", " : "") + std::string("{\"name\": ") + json_string(m.cuts[i].name) + ", \"type\": \"" +
           physics::joint_type_name(m.cuts[i].type) + "\", \"equations\": " + std::to_string(m.cuts[i].row_count) + "}";
    j += "],\n  \"coordinates\": [";
    const auto names = m.coordinate_names();
    for (std::size_t i = 0; i < names.size(); ++i) j += (i ? ", " : "") + json_string(names[i]);
    j += "],\n  \"velocities\": " + std::to_string(m.nv) + ",\n  \"constraints\": " +
         std::to_string(m.constraint_count()) + ",\n  \"dynamic_constraints\": " +
         std::to_string(m.dynamic_row_count()) + ",\n  \"constraint_rank\": " + std::to_string(rank) +
         ",\n  \"dof\": " + std::to_string(dof) + "\n}\n";
    std::fputs(j.c_str(), stdout);
    return 0;
  }
  std::printf("mechanism %s\n", m.name.c_str());
  std::printf("bodies (%d):", m.body_count() - 1);
  for (int b = 1; b < m.body_count(); ++b) std::printf(" %s", m.bodies[b].name.c_str());
  std::printf("\njoints (%zu):\n", m.joints.size());
  for (const auto& jt : m.joints)
    std::printf("  %-20s %-11s %s -> %s\n", jt.name.c_str(), physics::joint_type_name(jt.type),
                m.bodies[jt.parent].name.c_str(), m.bodies[jt.child].name.c_str());
  std::printf("cut joints (%zu):\n", m.cuts.size());
  for (const auto& c : m.cuts)
    std::printf("  %-20s %-11s %s -- %s, %d equations\n", c.name.c_str(), physics::joint_type_name(c.type),
                m.bodies[c.body_a].name.c_str(), m.bodies[c.body_b].name.c_str(), c.row_count);
  std::printf("coordinates: %d position, %d velocity\n", m.nq, m.nv);
  std::printf("constraint equations: %d (rank %d)", m.constraint_count(), rank);
  if (m.dynamic_row_count() < m.constraint_count())
    std::printf(", %d in the equations of motion (the others stay constant in a planar loop)", m.dynamic_row_count());
  std::printf("\n");
  std::printf("degrees of freedom: %d\n", dof);
  return 0;
}

const bool registered = register_command([](CLI::App& app) {
  auto* sub = app.add_subcommand("model-info", "Print bodies, joints, coordinates, constraints and DOF of a mechanism");
  auto opts = std::make_shared<Options>();
  sub->add_option("MODEL", opts->model, "machine file with a mechanism")->required();
  sub->add_flag("--json", opts->json, "machine-readable output");
  return [sub, opts]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run_model_info(*opts);
  };
});

}  // namespace
}  // namespace hudsim::tools
