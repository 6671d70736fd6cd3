// The machine's joint servos and its control map:
//   actuators { servo steer { joint = steer_left  range = -35..50 deg  rate = 40 deg/s ... } }
//   controls  { control steering { servo = steer  gain = -1 }
//               control loader_lift { valve = lift_valve  dead_zone = 5 % }
//               control throttle { vehicle = throttle } }
// The driver controls are the engine's (engine/engine_controls.h); their targets are named here only.
#include <fmt/format.h>

#include <unordered_set>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

constexpr Dim kTorsionStiffness = Dim::of(2, 1, -2, -1);  // N m/rad
constexpr Dim kTorsionDamping = Dim::of(2, 1, -1, -1);    // N m s/rad

const Section servo_section{
    "servo",
    "A position servo on a revolute tree joint (e.g. hydrostatic steering): command u in -1..1 maps to "
    "the target angle piecewise linearly (u = -1: the range's low end, 0: 0, +1: its high end).",
    {
        prop("joint", name(), "revolute tree joint it drives").required(),
        prop("range", range(dims::angle), "target at u = -1 .. target at u = +1 (0 at u = 0)").required(),
        prop("rate", number(dims::angular_velocity).at_least(1e-6), "how fast the target may move")
            .defaults("30 deg/s"),
        prop("stiffness", number(kTorsionStiffness).at_least(0.0), "servo stiffness K").defaults("2e4 N m/rad"),
        prop("damping", number(kTorsionDamping).at_least(0.0), "servo damping D").defaults("1000 N m s/rad"),
        prop("max_torque", number(dims::torque).at_least(0.0), "torque limit of K (target - q) - D qdot")
            .defaults("5000 N m"),
    }};

const Section actuators_section{
    "actuators",
    "Actuators that are not part of the hydraulics or the vehicle.",
    {block("servo", {label("name", name(), "servo name")}, servo_section, "a joint position servo").many()}};

const std::vector<std::string_view> kDriverControls = {"steering",    "throttle",      "brake",     "clutch",
                                                       "loader_lift", "loader_tilt",   "gear",      "parking_brake",
                                                       "diff_lock",   "four_wheel_drive"};
const std::vector<std::string_view> kVehicleInputs = {"steering",      "throttle",  "brake",           "clutch", "gear",
                                                      "parking_brake", "diff_lock", "four_wheel_drive"};

const Section control_section{
    "control",
    "Routes one driver control to one actuator input: a servo, a hydraulic valve's spool, or a vehicle input. "
    "input = gain * curve(dead_zone(control)), clamped to the input's range.",
    {
        prop("servo", name(), "the servo (actuators section) it commands"),
        prop("valve", name(), "the hydraulic valve whose spool reference it sets"),
        prop("vehicle", one_of(kVehicleInputs), "the vehicle input it sets"),
        prop("gain", number().between(-10.0, 10.0), "scale (negative inverts)").defaults("1"),
        prop("dead_zone", number().between(0.0, 0.9), "|control| below it reads 0").defaults("0"),
        prop("expo", number().between(0.0, 1.0), "curve: (1 - expo) u + expo u^3").defaults("0"),
    }};

const Section controls_section{
    "controls",
    "The control map: which driver control drives which actuator.",
    {block("control", {label("name", one_of(kDriverControls), "driver control")}, control_section,
           "one route")
         .many()}};


void lower_controls(Block& root, MachineDesc& m) {
  std::unordered_set<std::string> servo_names;
  for (Block s : root.child("actuators").all("servo")) {
    JointServoDesc d;
    d.name = s.label_text(0);
    d.joint = s.text("joint");
    const Interval r = s.range("range");
    d.lo = r.lo;
    d.hi = r.hi;
    if (!(d.lo <= 0.0 && d.hi >= 0.0 && d.hi > d.lo))
      s.error(s.where("range"), fmt::format("servo '{}': the range must contain 0 (the centred command)", d.name),
              "E025");
    d.rate = s.number("rate");
    d.stiffness = s.number("stiffness");
    d.damping = s.number("damping");
    d.max_torque = s.number("max_torque");
    d.where = source_ref(s);
    if (!servo_names.insert(d.name).second)
      s.error(s.key_range(), fmt::format("servo '{}' is declared twice", d.name), "E014");
    m.controls.servos.push_back(d);
  }
  for (Block c : root.child("controls").all("control")) {
    ControlRouteDesc d;
    d.control = c.label_text(0);
    int targets = 0;
    if (c.has("servo")) ++targets, d.target = ControlRouteDesc::Target::kServo, d.name = c.text("servo");
    if (c.has("valve")) ++targets, d.target = ControlRouteDesc::Target::kValve, d.name = c.text("valve");
    if (c.has("vehicle")) ++targets, d.target = ControlRouteDesc::Target::kVehicle, d.name = c.text("vehicle");
    if (targets != 1)
      c.error(c.range(), fmt::format("control '{}' needs exactly one target (servo, valve or vehicle), it has {}",
                                     d.control, targets), "E013")
          .help("e.g. `control loader_lift { valve = lift_valve }`");
    d.gain = c.number("gain");
    d.dead_zone = c.number("dead_zone");
    d.expo = c.number("expo");
    d.where = source_ref(c);
    if (d.target == ControlRouteDesc::Target::kServo) {
      const bool found = servo_names.count(d.name) > 0;
      if (!found && targets == 1)
        c.error(c.where("servo"), fmt::format("unknown servo '{}'", d.name), "E020")
            .help("declare it in `actuators { servo " + d.name + " { ... } }`");
    }
    for (const auto& other : m.controls.routes)
      if (other.control == d.control && other.target == d.target && other.name == d.name)
        c.error(c.key_range(), fmt::format("control '{}' is routed to '{}' twice", d.control, d.name), "E014");
    m.controls.routes.push_back(d);
  }
}

// Valve names are checked by the machine assembly (physics/machine), which sees the hydraulics.
const bool registered = register_schema<MachineDesc>(
    "controls", "Joint servos and the control map.",
    {block("actuators", {}, actuators_section, "joint servos (e.g. the steering)"),
     block("controls", {}, controls_section, "which driver control drives which actuator")},
    &lower_controls);

}  // namespace
}  // namespace hudsim::dsl
