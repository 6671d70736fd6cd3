// hudsim model-info MACHINE [--world FILE] [--json]: what the assembly of a machine file holds:
// bodies, joints (between bodies; a floating base is the chassis's six free coordinates, counted
// apart), cut joints, coordinates, constraint equations and degrees of freedom (nv - numerical rank
// of the constraint Jacobian at the assembled initial state), and the hydraulic, driveline, tire,
// contact, servo, control-map and sensor components.
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <memory>

#include "tools/cmd_mechanism.h"
#include "tools/report/report_json.h"
#include "tools/hudsim_commands.h"

namespace hudsim::tools {
namespace {

struct Options {
  std::string model, world;
  bool json = false;
};

// A JSON string literal: escaped, invalid UTF-8 replaced (names come from content and files).
std::string js(const std::string& s) { return report::json_string(s); }
// A JSON number: 6 significant digits, null when not finite (JSON has no inf or NaN).
std::string jn(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("null"); }

template <class List, class F>
std::string json_list(const List& list, F item) {
  std::string out = "[";
  bool first = true;
  for (const auto& x : list) {
    out += (first ? "" : ", ") + item(x);
    first = false;
  }
  return out + "]";
}

struct Info {
  int bodies = 0, tree_joints = 0, floating_bases = 0, joints = 0, cuts = 0, rank = 0, dof = 0;
};

int run_model_info(const Options& o) {
  auto input = load_machine_input(o.model, o.world, "hudsim model-info");
  if (!input) return 2;
  auto machine = assemble(*input, input->machine(), input->world(), "hudsim model-info");
  if (!machine) return 2;
  const physics::Machine& mc = *machine;
  const physics::Model& m = mc.model;
  physics::State s = mc.state;
  physics::Workspace ws = physics::make_workspace(m);
  Info in;
  in.bodies = m.body_count() - 1;
  in.tree_joints = static_cast<int>(m.joints.size());
  for (const auto& j : m.joints)
    if (j.type == physics::JointType::kFloating && j.parent == 0) ++in.floating_bases;
  in.cuts = static_cast<int>(m.cuts.size());
  in.joints = in.tree_joints - in.floating_bases + in.cuts;
  in.rank = physics::constraint_rank(m, s, ws);
  in.dof = m.nv - in.rank;
  const dsl::HydraulicsDesc& h = input->machine().hydraulics;
  const dsl::VehicleDesc& v = input->machine().vehicle;
  const auto names = [](const auto& list) { return json_list(list, [](const auto& x) { return js(x.name); }); };

  if (o.json) {
    std::string j = "{\n";
    j += "  \"name\": " + js(mc.name) + ",\n";
    j += fmt::format("  \"bodies\": {},\n  \"joints\": {},\n  \"tree_joints\": {},\n  \"floating_bases\": {},\n"
                     "  \"cut_joints\": {},\n",
                     in.bodies, in.joints, in.tree_joints, in.floating_bases, in.cuts);
    j += fmt::format("  \"position_coordinates\": {},\n  \"velocities\": {},\n  \"constraints\": {},\n"
                     "  \"dynamic_constraints\": {},\n  \"constraint_rank\": {},\n  \"dof\": {},\n",
                     m.nq, m.nv, m.constraint_count(), m.dynamic_row_count(), in.rank, in.dof);
    j += fmt::format("  \"element_states\": {},\n  \"mass\": {},\n", m.nx, jn(m.total_mass()));
    std::vector<std::string> body_names;
    for (int b = 1; b < m.body_count(); ++b) body_names.push_back(m.bodies[b].name);
    j += "  \"body_list\": " + json_list(body_names, js) + ",\n";
    j += "  \"joint_list\": " + json_list(m.joints, [&](const physics::Joint& jt) {
           return fmt::format("{{\"name\": {}, \"type\": \"{}\", \"parent\": {}, \"child\": {}}}", js(jt.name),
                              physics::joint_type_name(jt.type), js(m.bodies[jt.parent].name), js(m.bodies[jt.child].name));
         }) + ",\n";
    j += "  \"cut_joint_list\": " + json_list(m.cuts, [&](const physics::CutJoint& c) {
           return fmt::format("{{\"name\": {}, \"type\": \"{}\", \"equations\": {}}}", js(c.name),
                              physics::joint_type_name(c.type), c.row_count);
         }) + ",\n";
    j += "  \"coordinates\": " + json_list(m.coordinate_names(), js) + ",\n";
    j += fmt::format("  \"hydraulics\": {{\"volumes\": {}, \"pumps\": {}, \"relief_valves\": {}, \"valves\": {}, "
                     "\"cylinders\": {}}},\n",
                     names(h.volumes), names(h.pumps), names(h.relief_valves), names(h.directional_valves),
                     names(h.cylinders));
    std::vector<int> gears;
    for (const auto& g : v.gearbox.gears) gears.push_back(g.number);
    j += fmt::format("  \"driveline\": {{\"engine\": {}, \"gears\": {}, \"axles\": {}, \"fuel_tank_L\": {}}},\n",
                     v.empty() ? "false" : "true",
                     json_list(gears, [](int g) { return std::to_string(g); }), names(v.axles),
                     jn(v.fuel.tank_capacity * 1e3));
    j += "  \"tires\": " + json_list(v.wheels, [](const dsl::WheelDesc& w) {
           return fmt::format("{{\"name\": {}, \"body\": {}, \"radius\": {}, \"width\": {}, \"discs\": {}}}",
                              js(w.name), js(w.body), jn(w.radius), jn(w.width), w.discs);
         }) + ",\n";
    const int boxes = mc.contact ? static_cast<int>(mc.contact->model().boxes.size()) : 0;
    const int points = mc.contact ? static_cast<int>(mc.contact->model().points.size()) : 0;
    j += fmt::format("  \"contact\": {{\"boxes\": {}, \"force_points\": {}, \"visual_meshes\": {}}},\n", boxes, points,
                     mc.visuals.size());
    j += "  \"servos\": " + names(input->machine().controls.servos) + ",\n";
    j += "  \"controls\": " + json_list(mc.controls.routes(), [](const auto& r) { return js(r.describe); }) + ",\n";
    std::vector<std::size_t> sensor_ids;
    for (std::size_t i = 0; mc.sensors && i < mc.sensors->size(); ++i) sensor_ids.push_back(i);
    j += "  \"sensors\": " + json_list(sensor_ids, [&](std::size_t i) {
           const dsl::SensorDesc& x = input->machine().sensors.sensors[i];
           return fmt::format("{{\"name\": {}, \"unit\": {}, \"measured\": {}, \"placeholder\": {}, \"describe\": {}}}",
                              js(x.name), js(x.unit), mc.sensors->measured(i) ? "true" : "false",
                              mc.sensors->placeholder(i) ? "true" : "false", js(mc.sensors->describe(i)));
         }) + ",\n";
    j += "  \"element_signals\": " + json_list(mc.signals, [](const physics::ElementSignal& x) { return js(x.name); }) + "\n";
    j += "}\n";
    std::fputs(j.c_str(), stdout);
    return 0;
  }
  std::printf("machine %s (%s)\n", mc.name.c_str(), o.model.c_str());
  std::printf("mass %.6g kg\n", m.total_mass());
  std::printf("bodies (%d):", in.bodies);
  for (int b = 1; b < m.body_count(); ++b) std::printf(" %s", m.bodies[b].name.c_str());
  std::printf("\njoints: %d between bodies (%d tree joints, %d floating base, %d cut)\n", in.joints, in.tree_joints,
              in.floating_bases, in.cuts);
  for (const auto& jt : m.joints)
    std::printf("  %-20s %-11s %s -> %s\n", jt.name.c_str(), physics::joint_type_name(jt.type),
                m.bodies[jt.parent].name.c_str(), m.bodies[jt.child].name.c_str());
  std::printf("cut joints (%zu):\n", m.cuts.size());
  for (const auto& c : m.cuts)
    std::printf("  %-20s %-11s %s -- %s, %d equations\n", c.name.c_str(), physics::joint_type_name(c.type),
                m.bodies[c.body_a].name.c_str(), m.bodies[c.body_b].name.c_str(), c.row_count);
  std::printf("coordinates: %d position, %d velocity; element states: %d\n", m.nq, m.nv, m.nx);
  std::printf("constraint equations: %d (rank %d)", m.constraint_count(), in.rank);
  if (m.dynamic_row_count() < m.constraint_count())
    std::printf(", %d in the equations of motion (the others stay constant in a planar loop)", m.dynamic_row_count());
  std::printf("\ndegrees of freedom: %d\n", in.dof);
  if (!h.empty())
    std::printf("hydraulics: %zu volumes, %zu pumps, %zu relief valves, %zu valves, %zu cylinders\n", h.volumes.size(),
                h.pumps.size(), h.relief_valves.size(), h.directional_valves.size(), h.cylinders.size());
  if (!v.empty()) {
    std::printf("driveline: engine, clutch, gearbox with %zu gears, %zu axles; fuel tank %.6g L\n",
                v.gearbox.gears.size(), v.axles.size(), v.fuel.tank_capacity * 1e3);
    for (const auto& w : v.wheels)
      std::printf("  tire %-12s on %-12s radius %.3g m, width %.3g m, %d discs\n", w.name.c_str(), w.body.c_str(),
                  w.radius, w.width, w.discs);
  }
  if (mc.contact)
    std::printf("contact: %zu boxes, %zu force points\n", mc.contact->model().boxes.size(),
                mc.contact->model().points.size());
  if (!mc.visuals.empty()) std::printf("visual meshes: %zu\n", mc.visuals.size());
  for (const auto& s2 : input->machine().controls.servos) std::printf("servo %s on joint %s\n", s2.name.c_str(), s2.joint.c_str());
  for (const auto& r : mc.controls.routes()) std::printf("control %s\n", r.describe.c_str());
  if (mc.sensors && mc.sensors->size()) {
    std::printf("sensors (%zu):\n", mc.sensors->size());
    for (std::size_t i = 0; i < mc.sensors->size(); ++i)
      std::printf("  %-20s %s%s\n", mc.sensors->name(i).c_str(), mc.sensors->describe(i).c_str(),
                  mc.sensors->placeholder(i) ? "  [PLACEHOLDER]" : "");
  }
  return 0;
}

const bool registered = register_command([](CLI::App& app) {
  auto* sub = app.add_subcommand("model-info", "Print what the assembly of a machine file holds: bodies, joints, "
                                               "coordinates, constraints, DOF and components");
  auto opts = std::make_shared<Options>();
  sub->add_option("MODEL", opts->model, "machine file")->required();
  sub->add_option("--world", opts->world, "world file (default: flat rigid ground at z = 0)")->check(CLI::ExistingFile);
  sub->add_flag("--json", opts->json, "machine-readable output");
  return [sub, opts]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run_model_info(*opts);
  };
});

}  // namespace
}  // namespace hudsim::tools
