// The machine's vehicle section: engine, fuel, clutch, gearbox, axles and wheels (tires), lowered
// into VehicleDesc (dsl/desc_vehicle.h). Besides the framework's type, unit and bound checks, the
// lowering checks what a table cannot express: table axes strictly increasing, a gear list with
// exactly one neutral in the order reverse < neutral < forward, wheels and axles that exist.
//
//   vehicle {
//     chassis = frame
//     engine {
//       inertia = 1.5 kg m^2   idle = 800 rpm   rev_limit = 2350 rpm
//       torque 800 rpm, 380 N m          // full-load curve, one row per speed
//       torque 1400 rpm, 550 N m
//     }
//     fuel {
//       tank = 180 L   level = 100 %
//       bsfc_torques = [0 N m, 100 N m, 300 N m, 550 N m]
//       bsfc 800 rpm, 600 g/kWh, 300 g/kWh, 240 g/kWh, 235 g/kWh
//     }
//     cooling { thermal_mass = 180 kJ/K  ambient = 303.15 K  radiator = 1500 W/K }   // optional
//     clutch { capacity = 1000 N m }
//     gearbox { ratios = [-12, 0, 15, 9, 5.5, 3, 1.7]  shift_time = 0.25 s }
//     wheel rear_left { body = frame  at = (-1, 0.925, -0.2) m  radius = 0.8 m ... }
//     axle rear { left = rear_left  right = rear_right  drive = always  final_drive = 10 }
//   }
#include <fmt/format.h>

#include <unordered_set>

#include <cmath>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

constexpr Dim kPerLength = Dim::of(-1, 0, 0, 0);            // 1/m (LuGre sigma0)
constexpr Dim kTimePerLength = Dim::of(-1, 0, 1, 0);        // s/m (LuGre sigma1, sigma2)
constexpr Dim kViscousTorque = Dim::of(2, 1, -1, -1);       // N m s/rad
constexpr Dim kQuadraticTorque = Dim::of(2, 1, 0, -2);      // N m s^2/rad^2
constexpr Dim kBsfc = Dim::of(-2, 0, 2, 0);                 // kg/J (g/kWh)
constexpr Dim kMassFlow = Dim::of(0, 1, -1, 0);             // kg/s (kg/h)

const Section engine_section{
    "engine",
    "Engine: full-load torque curve, throttle map, idle governor, rev limiter, inertia and friction.",
    {
        entry("torque", {label("speed", number(dims::angular_velocity), "engine speed"),
                         label("torque", number(dims::torque), "full-load torque at that speed")},
              "one row of the full-load torque curve (speeds strictly increasing)")
            .many(),
        entry("throttle", {label("pedal", number().between(0.0, 1.0), "pedal position"),
                           label("command", number().between(0.0, 1.0), "fuel command")},
              "one row of the throttle map (pedals strictly increasing); none: command = pedal")
            .many(),
        prop("inertia", number(dims::inertia).at_least(1e-6), "crank, flywheel and pressure plate").defaults("1.5 kg m^2"),
        prop("friction", number(dims::torque).at_least(0.0), "Coulomb part of the motoring friction").defaults("20 N m"),
        prop("friction_viscous", number(kViscousTorque).at_least(0.0), "viscous motoring friction")
            .defaults("0.12 N m s/rad"),
        prop("friction_quadratic", number(kQuadraticTorque).at_least(0.0), "quadratic motoring friction")
            .defaults("0 N m s^2/rad^2"),
        prop("idle", number(dims::angular_velocity).at_least(0.0), "speed the idle governor holds").defaults("800 rpm"),
        prop("governor_band", number(dims::angular_velocity).at_least(1e-3),
             "speed below idle at which the governor gives full fuel (proportional droop)")
            .defaults("47.75 rpm"),
        prop("rev_limit", number(dims::angular_velocity).at_least(0.0), "fuel is cut completely at this speed")
            .defaults("2350 rpm"),
        prop("rev_limit_band", number(dims::angular_velocity).at_least(1e-3), "the cut ramps in over this band")
            .defaults("50 rpm"),
        prop("stall", number(dims::angular_velocity).at_least(0.0), "a running engine below it stops").defaults("300 rpm"),
        prop("start", number(dims::angular_velocity).at_least(0.0), "a cranked engine fires above it").defaults("400 rpm"),
        prop("starter_torque", number(dims::torque).at_least(0.0), "starter torque while cranking").defaults("150 N m"),
    }};

const Section fuel_section{
    "fuel",
    "Fuel tank and consumption: a brake-specific map (bsfc rows) or a fuel-rate map (rate rows).",
    {
        prop("tank", number(dims::volume).at_least(1e-9), "tank capacity").defaults("180 L"),
        prop("density", number(dims::density).at_least(1.0), "fuel density").defaults("835 kg/m^3"),
        prop("level", number().between(0.0, 1.0), "fuel at the start, share of the tank").defaults("100 %"),
        prop("bsfc_torques", list_of(number(dims::torque)), "torque axis of the bsfc rows (strictly increasing)"),
        entry("bsfc", {label("speed", number(dims::angular_velocity), "engine speed"),
                       label("values", list_of(number(kBsfc).at_least(0.0)), "consumption at each bsfc torque")},
              "one row of the brake-specific fuel consumption map (speeds strictly increasing)")
            .many(),
        prop("rate_commands", list_of(number().between(0.0, 1.0)), "fuel-command axis of the rate rows"),
        entry("rate", {label("speed", number(dims::angular_velocity), "engine speed"),
                       label("values", list_of(number(kMassFlow).at_least(0.0)), "fuel mass flow at each command")},
              "one row of the fuel-rate map (speeds strictly increasing)")
            .many(),
    }};

const Section cooling_section{
    "cooling",
    "Engine coolant temperature (signal engine.coolant_temperature): thermal mass heated by the part "
    "of the fuel power not turned into brake work, cooled through a thermostat and an engine-driven "
    "radiator fan. Temperatures are absolute (K): 95 C is 368.15 K.",
    {
        prop("thermal_mass", number(dims::heat_capacity).at_least(1.0), "coolant plus the engine block taking part")
            .defaults("180 kJ/K"),
        prop("ambient", number(dims::temperature).at_least(1.0), "ambient air temperature").defaults("293.15 K"),
        prop("initial", number(dims::temperature).at_least(1.0), "coolant temperature at the start").defaults("293.15 K"),
        prop("heating_value", number(dims::specific_energy).at_least(1.0), "lower heating value of the fuel")
            .defaults("42.6 MJ/kg"),
        prop("coolant_share", number().between(0.0, 1.0),
             "share of the loss (fuel power - brake power) into the coolant; the rest leaves with the exhaust")
            .defaults("0.3"),
        prop("thermostat_open", number(dims::temperature).at_least(1.0), "the thermostat starts to open")
            .defaults("355.15 K"),
        prop("thermostat_full", number(dims::temperature).at_least(1.0), "the thermostat is fully open")
            .defaults("368.15 K"),
        prop("thermostat_leak", number().between(0.0, 1.0), "opening below thermostat_open (bypass)").defaults("5 %"),
        prop("radiator", number(dims::thermal_conductance).at_least(0.0),
             "radiator conductance, thermostat open, fan at fan_speed")
            .defaults("1500 W/K"),
        prop("fan_speed", number(dims::angular_velocity).at_least(1e-3), "engine speed at which `radiator` holds")
            .defaults("2200 rpm"),
        prop("ram_share", number().between(0.0, 1.0), "share of `radiator` with the fan at rest").defaults("20 %"),
        prop("hull", number(dims::thermal_conductance).at_least(0.0), "block and hoses to the ambient air")
            .defaults("20 W/K"),
        prop("radiator_scale", number().between(0.0, 1.0), "1 clean radiator, 0 blocked (an overheating breakdown)")
            .defaults("1"),
    }};

const Section clutch_section{
    "clutch",
    "Dry clutch between engine and gearbox: friction capacity with the pedal released.",
    {
        prop("capacity", number(dims::torque).at_least(0.0), "friction torque capacity").defaults("1000 N m"),
        prop("inertia", number(dims::inertia).at_least(1e-6), "clutch disc and gearbox input shaft")
            .defaults("0.08 kg m^2"),
    }};

const Section gearbox_section{
    "gearbox",
    "Gearbox: ratios (input/output speed) listed reverse (negative), neutral (0), forward (positive).",
    {
        prop("ratios", list_of(number()), "e.g. [-12, 0, 15, 9, 5.5, 3, 1.7]: gears -1, 0, 1..5").required(),
        prop("shift_time", number(dims::time).at_least(0.0), "torque interruption per shift").defaults("0.25 s"),
        prop("output_inertia", number(dims::inertia).at_least(1e-6), "output, transfer and propeller shafts")
            .defaults("0.5 kg m^2"),
    }};

const Section wheel_section{
    "wheel",
    "A wheel with a lumped LuGre tire (paper Eqs 20-22) touching the ground as discs across its width.",
    {
        prop("body", name(), "the body carrying the wheel (axle, steering pivot)").required(),
        prop("at", vec(3, dims::length), "wheel centre in the carrier's body frame (as every point of a machine file)").required(),
        prop("axis", vec(3), "spin axis in the carrier's frame, pointing to the vehicle's left").defaults("(0, 1, 0)"),
        prop("radius", number(dims::length).at_least(0.01), "unloaded radius").required(),
        prop("width", number(dims::length).at_least(0.0), "tread width").required(),
        prop("discs", integer().between(1, 32), "discs across the width").defaults("5"),
        prop("inertia", number(dims::inertia).at_least(1e-6), "spin inertia").required(),
        prop("stiffness", number(dims::stiffness).at_least(1.0), "vertical penalty stiffness of the tire")
            .defaults("400000 N/m"),
        prop("damping", number(dims::damping).at_least(0.0), "vertical penalty damping").defaults("8000 N s/m"),
        prop("rolling_resistance", number().between(0.0, 1.0), "coefficient f: torque f F_n r").defaults("0.03"),
        prop("brake", number(dims::torque).at_least(0.0), "service brake torque at full pedal").defaults("0 N m"),
        prop("parking", number(dims::torque).at_least(0.0), "parking brake torque").defaults("0 N m"),
        prop("sigma0", number(kPerLength).at_least(1e-9), "LuGre bristle stiffness (per unit normal force)")
            .defaults("40 m^-1"),
        prop("sigma1", number(kTimePerLength).at_least(0.0), "LuGre bristle damping").defaults("4.9487 s/m"),
        prop("sigma2", number(kTimePerLength).at_least(0.0), "LuGre viscous friction").defaults("0.0018 s/m"),
        prop("mu_c", number().between(1e-6, 3.0), "normalised Coulomb friction").defaults("0.5"),
        prop("mu_s", number().between(1e-6, 3.0), "normalised static friction (>= mu_c)").defaults("0.9"),
        prop("v_s", number(dims::velocity).at_least(1e-6), "Stribeck velocity").defaults("12.5 m/s"),
        prop("contact_length", number(dims::length).at_least(1e-6), "contact patch length L").defaults("0.25 m"),
        prop("kappa", number(kPerLength).at_least(0.0),
             "patch term kappa R |omega| z of Canudas-de-Wit & Tsiotras 1999; default 2 / contact_length"),
        prop("lateral_stiffness", number().at_least(1e-6), "lateral sigma0 as a share of sigma0").defaults("1"),
    }};

const Section axle_section{
    "axle",
    "An axle: two wheels joined by a differential (open, or locked by the driver's diff lock).",
    {
        prop("left", name(), "left wheel").required(),
        prop("right", name(), "right wheel").required(),
        prop("drive", one_of({"always", "four_wheel_drive", "never"}), "when the axle is driven").defaults("always"),
        prop("final_drive", number().at_least(0.0), "gearbox output speed / axle speed").defaults("10"),
        prop("lockable", boolean(), "the diff lock acts on this axle").defaults("on"),
    }};

const Section vehicle_section{
    "vehicle",
    "Power transmission (paper Fig. 5b) and tires: engine, fuel, clutch, gearbox, axles, wheels.",
    {
        prop("chassis", name(), "body holding the engine and gearbox housings").required(),
        prop("crank_axis", vec(3), "engine and gearbox shaft axis in the chassis frame").defaults("(1, 0, 0)"),
        block("engine", {}, engine_section, "the engine").required(),
        block("fuel", {}, fuel_section, "tank and consumption map").required(),
        block("cooling", {}, cooling_section, "coolant temperature model").optional_block(),
        block("clutch", {}, clutch_section, "the clutch").optional_block(),
        block("gearbox", {}, gearbox_section, "the gearbox").required(),
        block("wheel", {label("name", name(), "wheel name")}, wheel_section, "a wheel and its tire").many(),
        block("axle", {label("name", name(), "axle name")}, axle_section, "an axle with its differential").many(),
    }};

std::array<double, 3> vec3(const std::vector<double>& v) {
  return v.size() == 3 ? std::array<double, 3>{v[0], v[1], v[2]} : std::array<double, 3>{0, 0, 0};
}

// Rows' first column must increase strictly; reports at the offending row.
bool check_increasing(const std::vector<Block>& rows, const std::vector<double>& x, const char* what, const char* column) {
  for (size_t i = 1; i < x.size() && i < rows.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      rows[i].error(rows[i].range(), fmt::format("{}: the {} column is not strictly increasing", what, column))
          .note(fmt::format("row {} does not exceed row {}", i + 1, i));
      return false;
    }
  }
  return true;
}

std::vector<double> list_numbers(const Block& b, std::string_view key) {
  std::vector<double> out;
  const Expr* x = b.expr(key);
  if (!x) return out;
  if (x->kind == ExprKind::List) {
    for (const auto& e : x->args) out.push_back(e.number);
  } else {
    out.push_back(x->number);
  }
  return out;
}

void lower_map(Block& fuel, const char* axis_key, const char* row_key, Table2Desc& out, const char* what) {
  std::vector<Block> rows = fuel.all(row_key);
  const std::vector<double> axis = list_numbers(fuel, axis_key);
  if (rows.empty()) return;
  out.y = axis;
  if (out.y.empty()) {
    fuel.error(fuel.range(), fmt::format("{} rows need `{}`", what, axis_key));
    return;
  }
  for (size_t i = 1; i < out.y.size(); ++i)
    if (!(out.y[i] > out.y[i - 1])) {
      fuel.error(fuel.where(axis_key), fmt::format("{}: `{}` is not strictly increasing", what, axis_key));
      return;
    }
  if (out.y.size() < 2) fuel.error(fuel.where(axis_key), fmt::format("{}: `{}` needs at least 2 values", what, axis_key));
  for (Block& r : rows) {
    out.x.push_back(r.label_number(0));
    if (r.label_count() - 1 != out.y.size()) {
      r.error(r.range(), fmt::format("{}: this row has {} values, `{}` has {}", what, r.label_count() - 1, axis_key,
                                     out.y.size()));
    }
    for (size_t j = 1; j < r.label_count(); ++j) out.v.push_back(r.label_number(j));
  }
  if (rows.size() < 2) fuel.error(rows[0].range(), fmt::format("{}: a map needs at least 2 rows", what));
  check_increasing(rows, out.x, what, "speed");
}

void lower_vehicle(Block& root, MachineDesc& m) {
  Block v = root.child("vehicle");
  if (!v.present()) return;
  VehicleDesc& d = m.vehicle;
  d = VehicleDesc{};
  d.chassis = v.text("chassis");
  d.where = source_ref(v);
  d.crank_axis = vec3(v.vector("crank_axis"));

  Block e = v.child("engine");
  std::vector<Block> torque = e.all("torque");
  for (Block& r : torque) {
    d.engine.full_load_torque.x.push_back(r.label_number(0));
    d.engine.full_load_torque.y.push_back(r.label_number(1));
  }
  if (torque.size() < 2) e.error(e.range(), "engine: the full-load torque curve needs at least 2 `torque` rows");
  check_increasing(torque, d.engine.full_load_torque.x, "engine full-load torque", "speed");
  std::vector<Block> throttle = e.all("throttle");
  for (Block& r : throttle) {
    d.engine.throttle_map.x.push_back(r.label_number(0));
    d.engine.throttle_map.y.push_back(r.label_number(1));
  }
  if (throttle.size() == 1) e.error(throttle[0].range(), "engine: a throttle map needs at least 2 rows");
  check_increasing(throttle, d.engine.throttle_map.x, "engine throttle map", "pedal");
  d.engine.inertia = e.number("inertia");
  d.engine.friction_static = e.number("friction");
  d.engine.friction_viscous = e.number("friction_viscous");
  d.engine.friction_quadratic = e.number("friction_quadratic");
  d.engine.idle_speed = e.number("idle");
  d.engine.idle_gain = 1.0 / e.number("governor_band");
  d.engine.rev_limit = e.number("rev_limit");
  d.engine.rev_limit_band = e.number("rev_limit_band");
  d.engine.stall_speed = e.number("stall");
  d.engine.start_speed = e.number("start");
  d.engine.starter_torque = e.number("starter_torque");
  if (!(d.engine.rev_limit > d.engine.idle_speed))
    e.error(e.where("rev_limit"), "engine: the rev limit must be above the idle speed");
  if (!(d.engine.stall_speed < d.engine.idle_speed && d.engine.start_speed >= d.engine.stall_speed))
    e.error(e.where("stall"), "engine: need stall < idle and start >= stall");

  Block f = v.child("fuel");
  d.fuel.tank_capacity = f.number("tank");
  d.fuel.density = f.number("density");
  d.fuel.initial_level = f.number("level");
  lower_map(f, "bsfc_torques", "bsfc", d.fuel.bsfc, "BSFC map");
  lower_map(f, "rate_commands", "rate", d.fuel.fuel_rate, "fuel-rate map");
  if (f.present() && d.fuel.bsfc.x.empty() == d.fuel.fuel_rate.x.empty())
    f.error(f.range(), "fuel: give exactly one map, `bsfc` rows or `rate` rows");

  Block k = v.child("cooling");
  CoolingDesc& cool = d.cooling;
  cool.thermal_mass = k.number("thermal_mass");
  cool.ambient_temperature = k.number("ambient");
  cool.initial_temperature = k.number("initial");
  cool.heating_value = k.number("heating_value");
  cool.coolant_share = k.number("coolant_share");
  cool.thermostat_open = k.number("thermostat_open");
  cool.thermostat_full = k.number("thermostat_full");
  cool.thermostat_leak = k.number("thermostat_leak");
  cool.radiator_conductance = k.number("radiator");
  cool.fan_speed = k.number("fan_speed");
  cool.ram_share = k.number("ram_share");
  cool.hull_conductance = k.number("hull");
  cool.radiator_scale = k.number("radiator_scale");
  if (!(cool.thermostat_full > cool.thermostat_open))
    k.error(k.where("thermostat_full"), "cooling: thermostat_full must be above thermostat_open");

  Block c = v.child("clutch");
  d.clutch.capacity = c.number("capacity");
  d.clutch.input_inertia = c.number("inertia");

  Block g = v.child("gearbox");
  d.gearbox.shift_time = g.number("shift_time");
  d.gearbox.output_inertia = g.number("output_inertia");
  const std::vector<double> ratios = list_numbers(g, "ratios");
  int neutrals = 0, reverse = 0, forward = 0;
  bool ordered = true;
  int stage = 0;  // 0 reverse, 1 neutral seen, 2 forward
  for (double r : ratios) {
    const int s = r < 0 ? 0 : (r == 0 ? 1 : 2);
    if (s < stage) ordered = false;
    stage = std::max(stage, s);
    if (s == 1) ++neutrals;
  }
  if (g.present() && neutrals == 0) {
    g.error(g.where("ratios"), "gearbox: the gear list has no neutral")
        .help("add a ratio 0 between the reverse (negative) and the forward (positive) ratios");
  } else if (neutrals > 1) {
    g.error(g.where("ratios"), "gearbox: the gear list has more than one neutral");
  } else if (!ordered) {
    g.error(g.where("ratios"), "gearbox: a negative ratio after neutral; list reverse (negative), neutral (0), forward (positive)")
        .note("a forward gear cannot have a negative ratio");
  }
  for (double r : ratios) reverse += r < 0 ? 1 : 0;
  for (double r : ratios) {
    GearDesc gd;
    gd.ratio = r;
    if (r < 0) gd.number = -(reverse--);
    else if (r > 0) gd.number = ++forward;
    gd.name = r == 0 ? std::string("N") : (r < 0 ? fmt::format("R{}", -gd.number) : fmt::format("{}", gd.number));
    d.gearbox.gears.push_back(gd);
  }

  std::unordered_set<std::string> wheel_names;
  for (Block w : v.all("wheel")) {
    WheelDesc wd;
    wd.name = w.label_text(0);
    wd.body = w.text("body");
    wd.where = source_ref(w);
    wd.center = vec3(w.vector("at"));
    wd.axis = vec3(w.vector("axis"));
    if (std::hypot(wd.axis[0], wd.axis[1], wd.axis[2]) == 0.0) w.error(w.where("axis"), "wheel: the spin axis is zero");
    wd.radius = w.number("radius");
    wd.width = w.number("width");
    wd.discs = w.integer("discs");
    wd.inertia = w.number("inertia");
    wd.vertical_stiffness = w.number("stiffness");
    wd.vertical_damping = w.number("damping");
    wd.rolling_resistance = w.number("rolling_resistance");
    wd.brake_torque = w.number("brake");
    wd.parking_torque = w.number("parking");
    wd.sigma0 = w.number("sigma0");
    wd.sigma1 = w.number("sigma1");
    wd.sigma2 = w.number("sigma2");
    wd.mu_c = w.number("mu_c");
    wd.mu_s = w.number("mu_s");
    wd.v_s = w.number("v_s");
    wd.contact_length = w.number("contact_length");
    wd.kappa = w.has("kappa") ? w.number("kappa") : -1.0;
    wd.lateral_stiffness_scale = w.number("lateral_stiffness");
    if (wd.mu_s < wd.mu_c) w.error(w.where("mu_s"), "wheel: mu_s must not be below mu_c");
    if (!wheel_names.insert(wd.name).second)
      w.error(w.label(0)->range, fmt::format("wheel '{}' declared twice", wd.name), "E027");
    d.wheels.push_back(wd);
  }
  for (Block a : v.all("axle")) {
    AxleDesc ad;
    ad.name = a.label_text(0);
    ad.left = a.text("left");
    ad.right = a.text("right");
    const std::string drive = a.text("drive");
    ad.drive = drive == "never" ? AxleDesc::Drive::never
               : drive == "four_wheel_drive" ? AxleDesc::Drive::four_wheel_drive
                                             : AxleDesc::Drive::always;
    ad.final_drive = a.number("final_drive");
    if (!(ad.final_drive > 0.0)) a.error(a.where("final_drive"), "axle: the final drive ratio must be positive");
    ad.lockable = a.boolean("lockable");
    for (const char* side : {"left", "right"}) {
      const std::string n = a.text(side);
      bool found = false;
      for (const auto& w : d.wheels) found = found || w.name == n;
      if (!found) a.error(a.where(side), fmt::format("axle '{}': no wheel named '{}'", ad.name, n));
    }
    if (ad.left == ad.right) a.error(a.where("right"), "axle: left and right are the same wheel");
    d.axles.push_back(ad);
  }
  if (d.wheels.empty()) v.error(v.range(), "vehicle: no wheels");
  if (d.wheels.size() > 8) v.error(v.range(), "vehicle: at most 8 wheels");
  if (d.axles.size() > 4) v.error(v.range(), "vehicle: at most 4 axles");
}

const bool registered = register_schema<MachineDesc>(
    "vehicle", "Power transmission and tires.",
    {block("vehicle", {}, vehicle_section, "engine, fuel, clutch, gearbox, axles and wheels")}, &lower_vehicle);

}  // namespace
}  // namespace hudsim::dsl
