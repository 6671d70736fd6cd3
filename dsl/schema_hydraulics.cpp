// The machine's hydraulic circuit (paper Sect. II-B): volumes and fixed-pressure nodes, and the
// components whose ports open into them. Lowered into dsl::HydraulicsDesc (dsl/desc_hydraulics.h).
//
//   hydraulics {
//     fluid { bulk_modulus = 1.5e9 Pa  air = 0.5 % }
//     tank tank
//     volume pump_line { volume = 0.3 L }
//     pump main { inlet = tank  outlet = pump_line  displacement = 30 mL  drive = engine }
//     relief main_relief { inlet = pump_line  outlet = tank  cracking = 190 bar  full_flow_pressure = 200 bar  rated_flow = 60 L/min }
//     valve lift { P = pump_line  T = tank  A = lift_a  B = lift_b  rated_flow = 60 L/min  rated_drop = 35 bar  input = loader_lift }
//     cylinder lift_left { base = frame  base_at = (0.5, 0.4, 0.9) m  eye = link3  eye_at = (0.2, 0, 0) m
//                          port_a = lift_a  port_b = lift_b  bore = 70 mm  rod = 40 mm  stroke = 650 mm  closed_length = 1.1 m }
//   }
// Valve, orifice and check-valve flow constants are written as the catalogue's rated point:
// Cv = rated_flow / sqrt(rated_drop) (Eq 11 with U = 1).
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

constexpr Dim kConductance = Dim::of(4, -1, 1, 0);  // m^3/(s Pa)

const Section fluid_section{
    "fluid",
    "Oil and entrained air; the effective bulk modulus is 1/B = 1/B_oil + 1/B_wall + X(p)/(n p_abs).",
    {
        prop("bulk_modulus", number(dims::pressure).at_least(0.0), "bulk modulus of the oil").defaults("1.5e9 Pa"),
        prop("wall_bulk_modulus", number(dims::pressure).at_least(0.0), "hose/wall compliance as a modulus; 0 = rigid")
            .defaults("0 Pa"),
        prop("air", number().between(0.0, 0.5), "entrained air volume fraction at atmospheric pressure").defaults("0 %"),
        prop("polytropic", number().between(1.0, 1.67), "air compression exponent").defaults("1.4"),
        prop("atmosphere", number(dims::pressure).at_least(0.0), "absolute atmospheric pressure").defaults("101325 Pa"),
        prop("cavitation", number(dims::pressure), "pressure floor of every volume (gauge)").defaults("-0.95 bar"),
        prop("transition", number(dims::pressure).at_least(0.0),
             "laminar regularisation of the square-root law below this pressure drop")
            .defaults("0.2 bar"),
    }};

const Section volume_section{
    "volume",
    "A control volume with a pressure state (Eq 10): a hose or line; cylinder chambers add theirs.",
    {
        prop("volume", number(dims::volume), "hose / line volume").required(),
        prop("pressure", number(dims::pressure), "initial gauge pressure").defaults("0 bar"),
        prop("bulk_modulus", number(dims::pressure).at_least(0.0), "own oil bulk modulus; 0 = the fluid's")
            .defaults("0 Pa"),
    }};

const Section fixed_section{
    "fixed",
    "A node at a fixed gauge pressure.",
    {prop("pressure", number(dims::pressure), "gauge pressure").defaults("0 bar")}};

const Section source_section{
    "source",
    "A constant-pressure source (for tests and test benches).",
    {prop("pressure", number(dims::pressure), "gauge pressure").required()}};

const Section pump_section{
    "pump",
    "Fixed-displacement pump: Q = D n eta_v; its torque D dp / (2 pi eta_hm) loads the engine.",
    {
        prop("inlet", name(), "node the pump draws from").required(),
        prop("outlet", name(), "node the pump delivers into").required(),
        prop("displacement", number(dims::volume), "displacement per revolution").required(),
        prop("volumetric_efficiency", number().between(0.01, 1.0), "volumetric efficiency").defaults("95 %"),
        prop("mechanical_efficiency", number().between(0.01, 1.0), "hydromechanical efficiency").defaults("90 %"),
        prop("drive", one_of({"engine", "constant"}), "driven by the engine, or at a constant speed")
            .defaults("engine"),
        prop("ratio", number().at_least(0.0), "pump speed / engine speed").defaults("1"),
        prop("speed", number(dims::angular_velocity).at_least(0.0), "speed when drive = constant").defaults("0 rpm"),
    }};

const Section relief_section{
    "relief",
    "Pressure-relief valve: Q = rated_flow (dp - cracking) / (full_flow_pressure - cracking) above cracking.",
    {
        prop("inlet", name(), "protected node").required(),
        prop("outlet", name(), "node it relieves into (tank)").required(),
        prop("cracking", number(dims::pressure), "cracking pressure").required(),
        prop("full_flow_pressure", number(dims::pressure), "pressure at the rated flow").required(),
        prop("rated_flow", number(dims::flow), "rated flow").required(),
    }};

const Section check_section{
    "check",
    "Check valve inlet -> outlet, opening linearly above cracking over `opening`.",
    {
        prop("inlet", name(), "inlet node").required(),
        prop("outlet", name(), "outlet node").required(),
        prop("rated_flow", number(dims::flow), "flow at rated_drop, fully open").required(),
        prop("rated_drop", number(dims::pressure), "pressure drop at rated_flow").required(),
        prop("cracking", number(dims::pressure).at_least(0.0), "cracking pressure").defaults("0.5 bar"),
        prop("opening", number(dims::pressure), "pressure rise from cracked to fully open").defaults("0.5 bar"),
    }};

const Section orifice_section{
    "orifice",
    "Orifice / throttle between two nodes: Q = Cv sgn(dp) sqrt|dp| + G dp.",
    {
        prop("a", name(), "one node").required(),
        prop("b", name(), "the other node").required(),
        prop("rated_flow", number(dims::flow).at_least(0.0), "flow at rated_drop (turbulent part)").defaults("0 L/min"),
        prop("rated_drop", number(dims::pressure), "pressure drop at rated_flow").defaults("1 bar"),
        prop("laminar", number(kConductance).at_least(0.0), "laminar conductance G (leakage)").defaults("0 L/min/bar"),
    }};

const Section valve_section{
    "valve",
    "Proportional 4/3 directional valve: Eq 11 on P->A, B->T (U > 0), P->B, A->T (U < 0); spool Eq 12.",
    {
        prop("P", name(), "supply node").required(),
        prop("T", name(), "return node").required(),
        prop("A", name(), "work port A (piston side)").required(),
        prop("B", name(), "work port B (rod side)").required(),
        prop("rated_flow", number(dims::flow), "flow of one metering edge at U = 1 and rated_drop").required(),
        prop("rated_drop", number(dims::pressure), "pressure drop at rated_flow").required(),
        prop("time_constant", number(dims::time), "spool time constant tau").defaults("30 ms"),
        prop("underlap", number().between(0.0, 0.5), "spool underlap (relative travel)").defaults("0"),
        prop("leakage", number().between(0.0, 0.1), "relative opening always present on every edge").defaults("0"),
        prop("centre", one_of({"closed", "open"}), "closed or open centre").defaults("closed"),
        prop("bypass", name(), "where the open-centre passage leads (default T)"),
        prop("centre_rated_flow", number(dims::flow), "open-centre passage flow at centre_rated_drop").defaults("0 L/min"),
        prop("centre_rated_drop", number(dims::pressure), "open-centre pressure drop at centre_rated_flow")
            .defaults("5 bar"),
        prop("centre_closing", number().between(0.01, 1.0), "|U| at which the centre passage is closed")
            .defaults("30 %"),
        prop("input", one_of({"none", "loader_lift", "loader_tilt"}), "driver input giving U_ref").defaults("none"),
        prop("gain", number().between(-1.0, 1.0), "U_ref = gain * input").defaults("1"),
        prop("spool", number().between(-1.0, 1.0), "initial spool position (held when input = none)").defaults("0"),
    }};

const Section cylinder_section{
    "cylinder",
    "Double-acting cylinder between two body points; force Eq 13 with Stribeck-Tustin seal friction.",
    {
        prop("base", name(), "body carrying the barrel (cap end)").required(),
        prop("base_at", vec(3, dims::length), "barrel pin in the base body's frame").required(),
        prop("eye", name(), "body carrying the rod eye").required(),
        prop("eye_at", vec(3, dims::length), "rod-eye pin in the eye body's frame").required(),
        prop("port_a", name(), "volume the piston-side chamber opens into").required(),
        prop("port_b", name(), "volume the rod-side chamber opens into").required(),
        prop("bore", number(dims::length), "piston diameter").required(),
        prop("rod", number(dims::length), "rod diameter").required(),
        prop("stroke", number(dims::length), "stroke").required(),
        prop("closed_length", number(dims::length), "pin-to-pin length fully retracted").required(),
        prop("dead_volume_a", number(dims::volume).at_least(0.0), "piston-side dead volume").defaults("0.05 L"),
        prop("dead_volume_b", number(dims::volume).at_least(0.0), "rod-side dead volume").defaults("0.05 L"),
        prop("coulomb_friction", number(dims::force).at_least(0.0), "Coulomb seal friction").defaults("0 N"),
        prop("static_friction", number(dims::force).at_least(0.0), "static (breakaway) seal friction").defaults("0 N"),
        prop("stribeck_velocity", number(dims::velocity), "Stribeck velocity").defaults("10 mm/s"),
        prop("viscous_friction", number(dims::damping).at_least(0.0), "viscous seal friction").defaults("0 N s/m"),
        prop("cushion_length", number(dims::length).at_least(0.0), "cushion length at each end").defaults("20 mm"),
        prop("cushion_damping", number(dims::damping).at_least(0.0), "cushion damping at the very end")
            .defaults("200000 N s/m"),
        prop("stop_stiffness", number(dims::stiffness).at_least(0.0), "end-stop stiffness beyond the stroke")
            .defaults("5e7 N/m"),
        prop("stop_damping", number(dims::damping).at_least(0.0), "end-stop damping").defaults("200000 N s/m"),
        prop("leakage", number(kConductance).at_least(0.0), "internal leakage A <-> B").defaults("0 L/min/bar"),
    }};

const Section hydraulics_section{
    "hydraulics",
    "The hydraulic circuit: nodes (volumes, tanks, sources) and the components whose ports open into them.",
    {
        block("fluid", {}, fluid_section, "oil properties"),
        block("volume", {label("name", name(), "volume name")}, volume_section, "a control volume").many(),
        block("tank", {label("name", name(), "tank name")}, fixed_section, "a tank (fixed pressure, default 0)")
            .many()
            .optional_block(),
        block("source", {label("name", name(), "source name")}, source_section, "a constant-pressure source").many(),
        block("pump", {label("name", name(), "pump name")}, pump_section, "a fixed-displacement pump").many(),
        block("relief", {label("name", name(), "valve name")}, relief_section, "a pressure-relief valve").many(),
        block("check", {label("name", name(), "valve name")}, check_section, "a check valve").many(),
        block("orifice", {label("name", name(), "orifice name")}, orifice_section, "an orifice / throttle").many(),
        block("valve", {label("name", name(), "valve name")}, valve_section, "a 4/3 directional valve").many(),
        block("cylinder", {label("name", name(), "cylinder name")}, cylinder_section, "a double-acting cylinder")
            .many(),
    }};

HydraulicsSource where_of(const Block& b, SourceRange r) {
  HydraulicsSource w;
  const SourceFile& f = b.session().sources.file(r.file);
  w.file = f.path;
  f.line_col(r.begin, w.line, w.column);
  return w;
}

// Cv = Q_N / sqrt(dp_N), reporting a non-positive rated drop.
double flow_constant(Block& b, const char* flow_key, const char* drop_key) {
  const double q = b.number(flow_key), dp = b.number(drop_key);
  if (!(dp > 0.0)) {
    b.error(b.where(drop_key), fmt::format("{} must be positive", drop_key), "E025");
    return 0.0;
  }
  return q / std::sqrt(dp);
}

void require_positive(Block& b, const char* key, const std::string& what) {
  if (!(b.number(key) > 0.0))
    b.error(b.where(key), fmt::format("{}: {} must be positive", what, key), "E025");
}

void lower_hydraulics(Block& root, MachineDesc& m) {
  Block h = root.child("hydraulics");
  if (!h.present()) return;
  HydraulicsDesc& d = m.hydraulics;

  Block fl = h.child("fluid");
  d.fluid.bulk_modulus = fl.number("bulk_modulus");
  d.fluid.wall_bulk_modulus = fl.number("wall_bulk_modulus");
  d.fluid.air_fraction = fl.number("air");
  d.fluid.polytropic_index = fl.number("polytropic");
  d.fluid.atmospheric_pressure = fl.number("atmosphere");
  d.fluid.cavitation_pressure = fl.number("cavitation");
  d.fluid.transition_pressure = fl.number("transition");
  if (fl.present() && !(d.fluid.bulk_modulus > 0.0))
    fl.error(fl.where("bulk_modulus"), "fluid: bulk_modulus must be positive", "E025");

  // Nodes: name -> (is a volume, entry range, use count).
  struct NodeInfo {
    bool volume = false;
    SourceRange range;
    int uses = 0;
  };
  std::map<std::string, NodeInfo> nodes;
  auto add_node = [&](Block& b, bool volume) {
    const std::string n = b.label_text(0);
    auto [it, fresh] = nodes.emplace(n, NodeInfo{volume, b.label(0)->range, 0});
    if (!fresh) b.error(b.label(0)->range, fmt::format("hydraulic node '{}' is defined twice", n), "E027");
    return n;
  };
  for (Block v : h.all("volume")) {
    HydraulicVolumeDesc x;
    x.name = add_node(v, true);
    x.volume = v.number("volume");
    x.initial_pressure = v.number("pressure");
    x.bulk_modulus = v.number("bulk_modulus");
    x.where = where_of(v, v.range());
    if (!(x.volume >= 0.0))
      v.error(v.where("volume"), fmt::format("volume '{}': volume must not be negative", x.name), "E025");
    d.volumes.push_back(x);
  }
  for (Block t : h.all("tank")) {
    HydraulicFixedNodeDesc x;
    x.name = add_node(t, false);
    x.pressure = t.number("pressure");
    x.where = where_of(t, t.range());
    d.fixed_nodes.push_back(x);
  }
  for (Block s : h.all("source")) {
    HydraulicFixedNodeDesc x;
    x.name = add_node(s, false);
    x.kind = HydraulicFixedNodeDesc::Kind::kPressureSource;
    x.pressure = s.number("pressure");
    x.where = where_of(s, s.range());
    d.fixed_nodes.push_back(x);
  }

  // A port: must name a node (a volume where required); counts as a use of it.
  auto port = [&](Block& b, const char* key, bool volume_only) {
    const std::string n = b.text(key);
    if (!b.has(key)) return n;  // unconnected: E013 from the schema
    auto it = nodes.find(n);
    if (it == nodes.end()) {
      std::string known;
      for (const auto& [k, v] : nodes) known += (known.empty() ? "" : ", ") + k;
      b.error(b.where(key), fmt::format("{} '{}': port {} opens into unknown node '{}'", b.entry()->key,
                                        b.label_text(0), key, n))
          .help(known.empty() ? std::string("declare it with `volume NAME { volume = ... }` or `tank NAME`")
                              : "known nodes: " + known);
    } else if (volume_only && !it->second.volume) {
      b.error(b.where(key), fmt::format("{} '{}': port {} must open into a volume, '{}' is a tank or source",
                                        b.entry()->key, b.label_text(0), key, n));
    } else {
      ++it->second.uses;
    }
    return n;
  };

  for (Block p : h.all("pump")) {
    HydraulicPumpDesc x;
    x.name = p.label_text(0);
    x.inlet = port(p, "inlet", false);
    x.outlet = port(p, "outlet", false);
    x.displacement = p.number("displacement");
    require_positive(p, "displacement", "pump '" + x.name + "'");
    x.volumetric_efficiency = p.number("volumetric_efficiency");
    x.hydromechanical_efficiency = p.number("mechanical_efficiency");
    x.driven_by_engine = p.text("drive") == "engine";
    x.gear_ratio = p.number("ratio");
    x.constant_speed = p.number("speed");
    x.where = where_of(p, p.range());
    d.pumps.push_back(x);
  }
  for (Block r : h.all("relief")) {
    HydraulicReliefValveDesc x;
    x.name = r.label_text(0);
    x.inlet = port(r, "inlet", false);
    x.outlet = port(r, "outlet", false);
    x.cracking_pressure = r.number("cracking");
    x.full_flow_pressure = r.number("full_flow_pressure");
    x.rated_flow = r.number("rated_flow");
    require_positive(r, "cracking", "relief '" + x.name + "'");
    require_positive(r, "rated_flow", "relief '" + x.name + "'");
    if (!(x.full_flow_pressure > x.cracking_pressure))
      r.error(r.where("full_flow_pressure"),
              fmt::format("relief '{}': full_flow_pressure must exceed the cracking pressure", x.name), "E025");
    x.where = where_of(r, r.range());
    d.relief_valves.push_back(x);
  }
  for (Block c : h.all("check")) {
    HydraulicCheckValveDesc x;
    x.name = c.label_text(0);
    x.inlet = port(c, "inlet", false);
    x.outlet = port(c, "outlet", false);
    x.flow_constant = flow_constant(c, "rated_flow", "rated_drop");
    require_positive(c, "rated_flow", "check '" + x.name + "'");
    x.cracking_pressure = c.number("cracking");
    x.opening_pressure = c.number("opening");
    require_positive(c, "opening", "check '" + x.name + "'");
    x.where = where_of(c, c.range());
    d.check_valves.push_back(x);
  }
  for (Block o : h.all("orifice")) {
    HydraulicOrificeDesc x;
    x.name = o.label_text(0);
    x.a = port(o, "a", false);
    x.b = port(o, "b", false);
    x.flow_constant = flow_constant(o, "rated_flow", "rated_drop");
    x.laminar_conductance = o.number("laminar");
    if (!(x.flow_constant > 0.0) && !(x.laminar_conductance > 0.0))
      o.error(o.range(), fmt::format("orifice '{}' passes no flow: give rated_flow or laminar", x.name), "E025");
    x.where = where_of(o, o.range());
    d.orifices.push_back(x);
  }
  for (Block v : h.all("valve")) {
    HydraulicDirectionalValveDesc x;
    x.name = v.label_text(0);
    x.p = port(v, "P", false);
    x.t = port(v, "T", false);
    x.a = port(v, "A", false);
    x.b = port(v, "B", false);
    x.flow_constant = flow_constant(v, "rated_flow", "rated_drop");
    require_positive(v, "rated_flow", "valve '" + x.name + "'");
    x.time_constant = v.number("time_constant");
    require_positive(v, "time_constant", "valve '" + x.name + "'");
    x.underlap = v.number("underlap");
    x.leakage = v.number("leakage");
    x.open_centre = v.text("centre") == "open";
    if (v.has("bypass")) x.bypass = port(v, "bypass", false);
    if (v.number("centre_rated_flow") > 0.0)
      x.open_centre_flow_constant = flow_constant(v, "centre_rated_flow", "centre_rated_drop");
    else
      (void)v.number("centre_rated_drop");
    x.open_centre_closing = v.number("centre_closing");
    const std::string in = v.text("input");
    x.input = in == "loader_lift"   ? HydraulicDirectionalValveDesc::Input::kLoaderLift
              : in == "loader_tilt" ? HydraulicDirectionalValveDesc::Input::kLoaderTilt
                                    : HydraulicDirectionalValveDesc::Input::kNone;
    x.input_gain = v.number("gain");
    x.initial_spool = v.number("spool");
    if (!x.open_centre && v.has("bypass"))
      v.error(v.where("bypass"), fmt::format("valve '{}': bypass needs centre = open", x.name));
    x.where = where_of(v, v.range());
    d.directional_valves.push_back(x);
  }
  for (Block c : h.all("cylinder")) {
    HydraulicCylinderDesc x;
    x.name = c.label_text(0);
    const std::string what = "cylinder '" + x.name + "'";
    x.body_a = c.text("base");
    x.body_b = c.text("eye");
    auto pa = c.vector("base_at"), pb = c.vector("eye_at");
    if (pa.size() == 3) x.point_a = {pa[0], pa[1], pa[2]};
    if (pb.size() == 3) x.point_b = {pb[0], pb[1], pb[2]};
    x.port_a = port(c, "port_a", true);
    x.port_b = port(c, "port_b", true);
    x.bore = c.number("bore");
    x.rod = c.number("rod");
    x.stroke = c.number("stroke");
    x.closed_length = c.number("closed_length");
    for (const char* k : {"bore", "rod", "stroke", "closed_length"}) require_positive(c, k, what);
    if (x.bore > 0.0 && x.rod > 0.0 && !(x.rod < x.bore))
      c.error(c.where("rod"), fmt::format("{}: rod diameter {} mm is not smaller than the bore {} mm", what,
                                          x.rod * 1e3, x.bore * 1e3), "E025")
          .help("the rod-side area pi (bore^2 - rod^2) / 4 must be positive");
    if (x.stroke > 0.0 && x.closed_length > 0.0 && !(x.closed_length > x.stroke))
      c.error(c.where("closed_length"),
              fmt::format("{}: the closed length {} mm is not longer than the stroke {} mm", what, x.closed_length * 1e3,
                          x.stroke * 1e3),
              "E025")
          .help("fully retracted, the cylinder is its barrel, which holds the whole stroke: closed_length > stroke");
    if (x.body_a == x.body_b && c.has("base"))
      c.error(c.where("eye"), fmt::format("{}: base and eye are the same body '{}'", what, x.body_a));
    if (x.port_a == x.port_b && c.has("port_a"))
      c.error(c.where("port_b"), fmt::format("{}: both chambers open into '{}'", what, x.port_a));
    x.dead_volume_a = c.number("dead_volume_a");
    x.dead_volume_b = c.number("dead_volume_b");
    x.coulomb_friction = c.number("coulomb_friction");
    x.static_friction = c.number("static_friction");
    x.stribeck_velocity = c.number("stribeck_velocity");
    require_positive(c, "stribeck_velocity", what);
    x.viscous_friction = c.number("viscous_friction");
    x.cushion_length = c.number("cushion_length");
    x.cushion_damping = c.number("cushion_damping");
    x.end_stop_stiffness = c.number("stop_stiffness");
    x.end_stop_damping = c.number("stop_damping");
    x.leakage_conductance = c.number("leakage");
    x.where = where_of(c, c.range());
    d.cylinders.push_back(x);
  }

  // Every volume needs a component opening into it, and a positive smallest volume.
  for (const auto& v : d.volumes) {
    const NodeInfo& n = nodes[v.name];
    if (n.uses == 0)
      h.error(n.range, fmt::format("volume '{}' has no component opening into it", v.name))
          .help("connect a pump, valve, orifice or cylinder port to it, or remove it");
    double v_min = v.volume;
    for (const auto& c : d.cylinders) {
      if (c.port_a == v.name) v_min += c.dead_volume_a;
      if (c.port_b == v.name) v_min += c.dead_volume_b;
    }
    if (n.uses > 0 && !(v_min > 0.0))
      h.error(n.range, fmt::format("volume '{}': its smallest volume (hose plus dead volumes) must be positive",
                                   v.name), "E025");
  }
}

const bool registered = register_schema<MachineDesc>(
    "hydraulics", "The hydraulic circuit.",
    {block("hydraulics", {}, hydraulics_section, "volumes, pumps, valves and cylinders")}, &lower_hydraulics);

}  // namespace
}  // namespace hudsim::dsl
