// Compiles a dsl::HydraulicsDesc into the immutable HydraulicsModel, checking it on the way.
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>

#include "physics/hydraulics/hydraulic_circuit.h"

namespace hudsim::physics::hydraulics {
namespace {

std::string where(const dsl::HydraulicsSource& w) {
  if (w.file.empty()) return {};
  return fmt::format("{}:{}:{}: ", w.file, w.line, w.column);
}

[[noreturn]] void fail(const dsl::HydraulicsSource& w, const std::string& what) {
  throw HydraulicsError(where(w) + "error: hydraulics: " + what);
}

void require_positive(const dsl::HydraulicsSource& w, std::string_view entry, std::string_view field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(w, fmt::format("{}: {} must be positive, got {}", entry, field, v));
}
void require_non_negative(const dsl::HydraulicsSource& w, std::string_view entry, std::string_view field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(w, fmt::format("{}: {} must not be negative, got {}", entry, field, v));
}

}  // namespace

HydraulicsModel compile_hydraulics(const dsl::HydraulicsDesc& desc, const BodyResolver& body_of,
                                   const ComResolver& com_of) {
  HydraulicsModel m;
  const auto& fl = desc.fluid;
  const dsl::HydraulicsSource none;
  require_positive(none, "fluid", "bulk_modulus", fl.bulk_modulus);
  require_non_negative(none, "fluid", "air_fraction", fl.air_fraction);
  require_positive(none, "fluid", "transition_pressure", fl.transition_pressure);
  m.cavitation_pressure = fl.cavitation_pressure;
  m.transition_pressure = fl.transition_pressure;

  std::unordered_map<std::string, int> node_of;
  auto add_node = [&](const std::string& name, const dsl::HydraulicsSource& w) {
    if (name.empty()) fail(w, "a node has no name");
    if (!node_of.emplace(name, static_cast<int>(m.node_name.size())).second)
      fail(w, fmt::format("node '{}' is defined twice", name));
    m.node_name.push_back(name);
  };
  for (const auto& v : desc.volumes) {
    add_node(v.name, v.where);
    require_non_negative(v.where, "volume '" + v.name + "'", "volume", v.volume);
    m.node_fixed_pressure.push_back(0.0);
    m.volume_base.push_back(v.volume);
    m.volume_initial_pressure.push_back(std::max(v.initial_pressure, fl.cavitation_pressure));
    BulkModulusLaw law;
    law.oil = v.bulk_modulus > 0.0 ? v.bulk_modulus : fl.bulk_modulus;
    law.wall = fl.wall_bulk_modulus;
    law.air_fraction = fl.air_fraction;
    law.polytropic = fl.polytropic_index;
    law.p_atm = fl.atmospheric_pressure;
    m.volume_bulk.push_back(law);
  }
  m.volume_count = desc.volumes.size();
  for (const auto& f : desc.fixed_nodes) {
    add_node(f.name, f.where);
    m.node_fixed_pressure.push_back(f.pressure);
  }

  auto node = [&](const std::string& entry, std::string_view port, const std::string& name,
                  const dsl::HydraulicsSource& w) {
    if (name.empty()) fail(w, fmt::format("{}: port '{}' is not connected", entry, port));
    auto it = node_of.find(name);
    if (it == node_of.end()) fail(w, fmt::format("{}: port '{}' opens into unknown node '{}'", entry, port, name));
    return it->second;
  };
  auto volume = [&](const std::string& entry, std::string_view port, const std::string& name,
                    const dsl::HydraulicsSource& w) {
    const int i = node(entry, port, name, w);
    if (static_cast<std::size_t>(i) >= m.volume_count)
      fail(w, fmt::format("{}: port '{}' must open into a volume, '{}' is a fixed-pressure node", entry, port, name));
    return i;
  };

  std::vector<int> users(m.node_name.size(), 0);
  for (const auto& p : desc.pumps) {
    const std::string e = "pump '" + p.name + "'";
    HydraulicsModel::Pump k;
    k.name = p.name;
    k.inlet = node(e, "inlet", p.inlet, p.where);
    k.outlet = node(e, "outlet", p.outlet, p.where);
    require_positive(p.where, e, "displacement", p.displacement);
    require_positive(p.where, e, "volumetric_efficiency", p.volumetric_efficiency);
    require_positive(p.where, e, "hydromechanical_efficiency", p.hydromechanical_efficiency);
    if (!p.driven_by_engine) require_non_negative(p.where, e, "constant_speed", p.constant_speed);
    k.displacement = p.displacement;
    k.eta_v = p.volumetric_efficiency;
    k.eta_hm = p.hydromechanical_efficiency;
    k.driven_by_engine = p.driven_by_engine;
    k.gear_ratio = p.gear_ratio;
    k.constant_speed = p.constant_speed;
    ++users[k.inlet];
    ++users[k.outlet];
    m.pump.push_back(k);
  }
  using Branch = HydraulicsModel::Branch;
  auto add_branch = [&](Branch b) {
    ++users[b.from];
    ++users[b.to];
    m.branch.push_back(std::move(b));
  };
  for (const auto& r : desc.relief_valves) {
    const std::string e = "relief valve '" + r.name + "'";
    Branch b;
    b.kind = BranchKind::kRelief;
    b.name = r.name;
    b.from = node(e, "inlet", r.inlet, r.where);
    b.to = node(e, "outlet", r.outlet, r.where);
    require_positive(r.where, e, "cracking_pressure", r.cracking_pressure);
    require_positive(r.where, e, "rated_flow", r.rated_flow);
    if (!(r.full_flow_pressure > r.cracking_pressure))
      fail(r.where, fmt::format("{}: full_flow_pressure ({} Pa) must exceed cracking_pressure ({} Pa)", e,
                                r.full_flow_pressure, r.cracking_pressure));
    b.crack = r.cracking_pressure;
    b.laminar = r.rated_flow / (r.full_flow_pressure - r.cracking_pressure);
    add_branch(b);
  }
  for (const auto& c : desc.check_valves) {
    const std::string e = "check valve '" + c.name + "'";
    Branch b;
    b.kind = BranchKind::kCheck;
    b.name = c.name;
    b.from = node(e, "inlet", c.inlet, c.where);
    b.to = node(e, "outlet", c.outlet, c.where);
    require_positive(c.where, e, "flow_constant", c.flow_constant);
    require_non_negative(c.where, e, "cracking_pressure", c.cracking_pressure);
    require_positive(c.where, e, "opening_pressure", c.opening_pressure);
    b.cv = c.flow_constant;
    b.crack = c.cracking_pressure;
    b.open_range = c.opening_pressure;
    add_branch(b);
  }
  for (const auto& o : desc.orifices) {
    const std::string e = "orifice '" + o.name + "'";
    Branch b;
    b.kind = BranchKind::kOrifice;
    b.name = o.name;
    b.from = node(e, "a", o.a, o.where);
    b.to = node(e, "b", o.b, o.where);
    require_non_negative(o.where, e, "flow_constant", o.flow_constant);
    require_non_negative(o.where, e, "laminar_conductance", o.laminar_conductance);
    if (o.flow_constant <= 0.0 && o.laminar_conductance <= 0.0)
      fail(o.where, e + ": needs a positive flow_constant or laminar_conductance");
    b.cv = o.flow_constant;
    b.laminar = o.laminar_conductance;
    add_branch(b);
  }
  for (const auto& d : desc.directional_valves) {
    const std::string e = "directional valve '" + d.name + "'";
    HydraulicsModel::Valve v;
    v.name = d.name;
    require_positive(d.where, e, "flow_constant", d.flow_constant);
    require_positive(d.where, e, "time_constant", d.time_constant);
    require_non_negative(d.where, e, "underlap", d.underlap);
    require_non_negative(d.where, e, "leakage", d.leakage);
    v.tau = d.time_constant;
    v.underlap = d.underlap;
    v.leakage = d.leakage;
    v.open_centre = d.open_centre;
    v.open_centre_closing = d.open_centre_closing;
    if (v.open_centre) require_positive(d.where, e, "open_centre_closing", d.open_centre_closing);
    v.input = d.input;
    v.gain = d.input_gain;
    v.channel = d.channel;
    if (d.input == dsl::HydraulicDirectionalValveDesc::Input::kChannel &&
        (d.channel < 0 || d.channel >= ActuatorInputs::kMaxChannels))
      throw HydraulicsError("valve '" + d.name + "': input channel " + std::to_string(d.channel) + " out of range");
    v.initial_spool = std::clamp(d.initial_spool, -1.0, 1.0);
    v.first_branch = static_cast<int>(m.branch.size());
    const int p = node(e, "P", d.p, d.where), t = node(e, "T", d.t, d.where);
    const int a = node(e, "A", d.a, d.where), bb = node(e, "B", d.b, d.where);
    const int edges[4][2] = {{p, a}, {bb, t}, {p, bb}, {a, t}};
    const char* edge_names[4] = {"p_to_a", "b_to_t", "p_to_b", "a_to_t"};
    for (int k = 0; k < 4; ++k) {
      Branch b;
      b.kind = BranchKind::kValveEdge;
      b.name = d.name + "." + edge_names[k];
      b.from = edges[k][0];
      b.to = edges[k][1];
      b.cv = d.flow_constant;
      b.valve = static_cast<int>(m.valve.size());
      b.edge = k;
      add_branch(b);
    }
    if (v.open_centre) {
      Branch b;
      b.kind = BranchKind::kValveEdge;
      b.name = d.name + ".p_to_bypass";
      b.from = p;
      b.to = d.bypass.empty() ? t : node(e, "bypass", d.bypass, d.where);
      b.cv = d.open_centre_flow_constant > 0.0 ? d.open_centre_flow_constant : d.flow_constant;
      b.valve = static_cast<int>(m.valve.size());
      b.edge = 4;
      add_branch(b);
    }
    m.valve.push_back(v);
  }
  for (const auto& c : desc.cylinders) {
    const std::string e = "cylinder '" + c.name + "'";
    HydraulicsModel::Cylinder k;
    k.name = c.name;
    require_positive(c.where, e, "bore", c.bore);
    require_positive(c.where, e, "rod", c.rod);
    if (!(c.rod < c.bore)) fail(c.where, fmt::format("{}: rod diameter {} m must be smaller than the bore {} m", e, c.rod, c.bore));
    require_positive(c.where, e, "stroke", c.stroke);
    require_positive(c.where, e, "closed_length", c.closed_length);
    require_non_negative(c.where, e, "dead_volume_a", c.dead_volume_a);
    require_non_negative(c.where, e, "dead_volume_b", c.dead_volume_b);
    require_non_negative(c.where, e, "coulomb_friction", c.coulomb_friction);
    require_non_negative(c.where, e, "static_friction", c.static_friction);
    require_positive(c.where, e, "stribeck_velocity", c.stribeck_velocity);
    require_positive(c.where, e, "tanh_velocity", c.tanh_velocity);
    require_non_negative(c.where, e, "viscous_friction", c.viscous_friction);
    k.body_a = body_of(c.body_a);
    k.body_b = body_of(c.body_b);
    if (!k.body_a.valid()) fail(c.where, fmt::format("{}: unknown body '{}'", e, c.body_a));
    if (!k.body_b.valid()) fail(c.where, fmt::format("{}: unknown body '{}'", e, c.body_b));
    if (k.body_a == k.body_b) fail(c.where, fmt::format("{}: both ends on the same body '{}'", e, c.body_a));
    k.p_AcmA_A = Vec3(c.point_a[0], c.point_a[1], c.point_a[2]);
    k.p_BcmB_B = Vec3(c.point_b[0], c.point_b[1], c.point_b[2]);
    if (com_of) {
      k.p_AcmA_A -= com_of(k.body_a);
      k.p_BcmB_B -= com_of(k.body_b);
    }
    k.node_a = volume(e, "port_a", c.port_a, c.where);
    k.node_b = volume(e, "port_b", c.port_b, c.where);
    if (k.node_a == k.node_b) fail(c.where, fmt::format("{}: both chambers open into volume '{}'", e, c.port_a));
    k.area_a = std::numbers::pi * 0.25 * c.bore * c.bore;
    k.area_b = std::numbers::pi * 0.25 * (c.bore * c.bore - c.rod * c.rod);
    k.stroke = c.stroke;
    k.closed_length = c.closed_length;
    k.dead_a = c.dead_volume_a;
    k.dead_b = c.dead_volume_b;
    k.friction = SealFriction{c.coulomb_friction, std::max(c.static_friction, c.coulomb_friction),
                              c.stribeck_velocity, c.tanh_velocity, c.viscous_friction};
    k.cushion_length = std::clamp(c.cushion_length, 0.0, 0.5 * c.stroke);
    k.cushion_damping = c.cushion_damping;
    k.stop_stiffness = c.end_stop_stiffness;
    k.stop_damping = c.end_stop_damping;
    ++users[k.node_a];
    ++users[k.node_b];
    if (c.leakage_conductance > 0.0) {
      Branch b;
      b.kind = BranchKind::kLeak;
      b.name = c.name + ".leakage";
      b.from = k.node_a;
      b.to = k.node_b;
      b.laminar = c.leakage_conductance;
      m.branch.push_back(b);
    }
    m.cylinder.push_back(k);
  }

  // Every volume needs a component and a positive smallest volume.
  for (std::size_t i = 0; i < m.volume_count; ++i) {
    const auto& w = desc.volumes[i].where;
    if (users[i] == 0) fail(w, fmt::format("volume '{}' has no component opening into it", m.node_name[i]));
    double v_min = m.volume_base[i];
    for (const auto& c : m.cylinder) {
      if (c.node_a == static_cast<int>(i)) v_min += c.dead_a;
      if (c.node_b == static_cast<int>(i)) v_min += c.dead_b;
    }
    if (!(v_min > 0.0))
      fail(w, fmt::format("volume '{}': its smallest volume (hose plus dead volumes) must be positive", m.node_name[i]));
  }
  return m;
}

}  // namespace hudsim::physics::hydraulics
