// The controls kind (`hudsim 1 controls`): the trainee's devices mapped onto the machine's controls
// in `hudsim play`, and the motion platform's link.
//   controls "Keyboard and gamepad" {
//     key Left   { control = steering  value = -1  ramp = 0.6 s  release = 0.4 s }
//     key E      { control = gear_up }
//     gamepad {
//       axis leftx        { control = steering  dead_zone = 0.08  curve = 1.6 }
//       axis righttrigger { control = throttle  input = 0..1 }
//       button rightshoulder { control = gear_up }
//     }
//     joystick "Wheel" { axis 0 { control = steering }  axis 2 { control = throttle  invert = on } }
//     motion { host = "127.0.0.1"  port = 9750  rate = 100 Hz  roll_limit = 15 deg }
//   }
#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

std::vector<std::string_view> control_names() {
  std::vector<std::string_view> out;
  for (const auto& c : bindable_controls()) out.push_back(c.name);
  return out;
}
std::vector<std::string_view> span_names(std::span<const std::string_view> names) {
  return {names.begin(), names.end()};
}

const Section press_section{
    "press",
    "A key or button: while held, an axis control moves toward `value` (over `ramp`) and back to rest when "
    "released (over `release`); a flag is on while held (or flips on each press with `toggle`); gear_up, "
    "gear_down and alarm_ack fire once per press; gear_select selects `value`.",
    {
        prop("control", one_of(control_names()), "the control it drives").required(),
        prop("value", number(), "the control's value while held (axes, gear_select)").defaults("1"),
        prop("ramp", number(dims::time).between(0.0, 10.0), "time from rest to full deflection (0: at once)")
            .defaults("0 s"),
        prop("release", number(dims::time).between(0.0, 10.0), "time back to rest from full deflection (0: at once)")
            .defaults("0 s"),
        prop("stay", boolean(), "axes: the value stays where it is when released (a hand throttle)").defaults("off"),
        prop("toggle", boolean(), "flags: each press flips the flag").defaults("off"),
    }};

const Section axis_section{
    "axis",
    "An analog axis: raw values r in -1..1 (triggers 0..1) are inverted if asked, mapped from `input` onto the "
    "control's span, cut by the dead zone around the rest value and shaped by |s|^curve.",
    {
        prop("control", one_of(control_names()), "the control it drives (an axis control)").required(),
        prop("input", range(), "the raw values mapped onto the control's span (triggers: 0..1)").defaults("-1..1"),
        prop("dead_zone", number().between(0.0, 0.9), "fraction of the span around rest that reads as rest")
            .defaults("0"),
        prop("curve", number().between(0.2, 5.0), "response exponent (1: linear; > 1: finer near rest)").defaults("1"),
        prop("invert", boolean(), "r -> -r before anything else").defaults("off"),
    }};

const Section gamepad_section{
    "gamepad",
    "A game controller SDL knows (Xbox, PlayStation and most gamepads), by SDL's standard axis and button names.",
    {
        block("axis", {label("name", one_of(span_names(pad_axis_names())), "SDL's axis name")}, axis_section,
              "an analog stick or trigger")
            .many(),
        block("button", {label("name", one_of(span_names(pad_button_names())), "SDL's button name")}, press_section,
              "a button")
            .many(),
    }};

const Section joystick_section{
    "joystick",
    "A raw joystick (a steering wheel with pedals, a flight stick, any device without a game-controller mapping): "
    "its axes and buttons by index.",
    {
        block("axis", {label("index", integer().between(0, 63), "axis index (0-based)")}, axis_section, "an axis")
            .many(),
        block("button", {label("index", integer().between(0, 127), "button index (0-based)")}, press_section,
              "a button")
            .many(),
    }};

const Section motion_section{
    "motion",
    "The 2-DOF motion platform: roll and pitch set-points from a classical washout of the cabin's motion "
    "(onset cues: the cabin's roll and pitch, high-passed; tilt coordination: the low-passed specific force as "
    "a tilt asin(f/g), rate-limited), limited in rate and angle, sent as UDP datagrams.",
    {
        prop("host", text(), "IPv4 address of the platform's controller").defaults("\"127.0.0.1\""),
        prop("port", integer().between(1, 65535), "UDP port").defaults("9750"),
        prop("rate", number(dims::frequency).between(1.0, 1000.0), "datagrams a second").defaults("100 Hz"),
        prop("onset_cutoff", number(dims::frequency).between(0.01, 10.0),
             "corner of the critically damped second-order high-pass of roll and pitch")
            .defaults("0.3 Hz"),
        prop("tilt_cutoff", number(dims::frequency).between(0.01, 10.0),
             "corner of the critically damped second-order low-pass of the specific force")
            .defaults("0.5 Hz"),
        prop("onset_gain", number().between(0.0, 2.0), "scale of the onset cues").defaults("1"),
        prop("tilt_gain", number().between(0.0, 2.0), "scale of the tilt coordination").defaults("1"),
        prop("tilt_rate_limit", number(dims::angular_velocity).between(0.0, 1.0),
             "largest rate of the tilt coordination (below the vestibular threshold: about 3 deg/s)")
            .defaults("3 deg/s"),
        prop("rate_limit", number(dims::angular_velocity).between(0.0, 5.0), "the platform's largest angular rate")
            .defaults("20 deg/s"),
        prop("roll_limit", number(dims::angle).between(0.0, 0.8), "the platform's largest roll").defaults("15 deg"),
        prop("pitch_limit", number(dims::angle).between(0.0, 0.8), "the platform's largest pitch").defaults("15 deg"),
    }};

// Keys play keeps for itself (tools/play/play_window.cpp).
constexpr std::string_view kReservedKeys[] = {"Escape", "P", "R", "C", "F1", "F2", "F3", "Return"};

void fill_where(const Block& b, InputBindingDesc& d) {
  const SourceRef ref = source_ref(b);
  d.line = ref.line;
  d.column = ref.column;
}

void lower_press(const Block& b, InputBindingDesc& d) {
  fill_where(b, d);
  d.control = b.text("control");
  d.value = b.number("value");
  const double ramp = b.number("ramp"), release = b.number("release");
  d.rate = ramp > 0 ? 1.0 / ramp : 0.0;
  d.return_rate = release > 0 ? 1.0 / release : 0.0;
  d.returns = !b.boolean("stay");
  d.toggle = b.boolean("toggle");
  const BindableControl* c = find_bindable_control(d.control);
  if (!c) return;  // the schema reported it
  using K = BindableControl::Kind;
  if ((c->kind == K::axis || c->kind == K::gear) && !(d.value >= c->lo && d.value <= c->hi))
    b.error(b.where("value"), fmt::format("{} takes values in {:g}..{:g}, not {:g}", d.control, c->lo, c->hi, d.value));
  if (c->kind == K::gear && d.value != std::floor(d.value))
    b.error(b.where("value"), fmt::format("gear_select takes a whole gear number, not {:g}", d.value));
  if (d.toggle && c->kind != K::flag)
    b.error(b.where("toggle"), fmt::format("`toggle` is for flags (parking_brake, diff_lock, four_wheel_drive), not {}",
                                           d.control));
  if (c->kind != K::axis && (b.has("ramp") || b.has("release") || b.has("stay")))
    b.error(b.range(), fmt::format("`ramp`, `release` and `stay` are for axis controls, not {}", d.control));
}

void lower_axis(const Block& b, InputBindingDesc& d) {
  fill_where(b, d);
  d.control = b.text("control");
  const Interval in = b.range("input");
  d.input_lo = in.lo, d.input_hi = in.hi;
  d.dead_zone = b.number("dead_zone");
  d.curve = b.number("curve");
  d.invert = b.boolean("invert");
  if (in.lo == in.hi) b.error(b.where("input"), "the input range is empty (its ends are equal)");
  if (std::fabs(in.lo) > 1.0 || std::fabs(in.hi) > 1.0)
    b.error(b.where("input"), fmt::format("raw axis values lie in -1..1; the input range {:g}..{:g} reaches beyond",
                                          in.lo, in.hi));
  const BindableControl* c = find_bindable_control(d.control);
  if (c && c->kind != BindableControl::Kind::axis)
    b.error(b.where("control"), fmt::format("an axis drives an axis control (steering, throttle, brake, clutch, "
                                            "loader_lift, loader_tilt), not {}", d.control))
        .help("bind a button to it instead");
}

void lower_device(const Block& dev, std::vector<InputBindingDesc>& out, bool pad) {
  for (const Block& a : dev.all("axis")) {
    InputBindingDesc d;
    d.source = pad ? InputBindingDesc::Source::pad_axis : InputBindingDesc::Source::joy_axis;
    d.input = a.label_text(0);
    if (pad) {
      const auto names = pad_axis_names();
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == d.input) d.code = static_cast<int>(i);
    } else {
      d.code = static_cast<int>(a.label_number(0));
      d.input = fmt::format("axis {}", d.code);
    }
    lower_axis(a, d);
    out.push_back(d);
  }
  for (const Block& bt : dev.all("button")) {
    InputBindingDesc d;
    d.source = pad ? InputBindingDesc::Source::pad_button : InputBindingDesc::Source::joy_button;
    d.input = bt.label_text(0);
    if (pad) {
      const auto names = pad_button_names();
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == d.input) d.code = static_cast<int>(i);
    } else {
      d.code = static_cast<int>(bt.label_number(0));
      d.input = fmt::format("button {}", d.code);
    }
    lower_press(bt, d);
    out.push_back(d);
  }
}

void lower_motion(const Block& m, MotionDesc& d) {
  d.present = true;
  d.host = m.text("host");
  d.port = m.integer("port");
  d.rate = m.number("rate");
  d.onset_cutoff = m.number("onset_cutoff");
  d.tilt_cutoff = m.number("tilt_cutoff");
  d.onset_gain = m.number("onset_gain");
  d.tilt_gain = m.number("tilt_gain");
  d.tilt_rate_limit = m.number("tilt_rate_limit");
  d.rate_limit = m.number("rate_limit");
  d.roll_limit = m.number("roll_limit");
  d.pitch_limit = m.number("pitch_limit");
  unsigned a = 0, b = 0, c = 0, e = 0;
  char tail = 0;
  if (std::sscanf(d.host.c_str(), "%u.%u.%u.%u%c", &a, &b, &c, &e, &tail) != 4 || a > 255 || b > 255 || c > 255 || e > 255)
    m.error(m.where("host"), fmt::format("'{}' is not an IPv4 address (four numbers 0..255 with dots)", d.host));
}

void lower_input_map(Block& root, InputMapDesc& d) {
  d.name = root.label_text(0);
  d.source_file = root.session().sources.file(root.file()).path;
  for (const Block& k : root.all("key")) {
    InputBindingDesc b;
    b.source = InputBindingDesc::Source::key;
    b.input = k.label_text(0);
    bool known = false;
    for (const auto& kn : key_names())
      if (kn.name == b.input) {
        b.code = kn.usage;
        known = true;
      }
    lower_press(k, b);
    if (!known) {
      std::vector<std::string_view> names;
      for (const auto& kn : key_names()) names.push_back(kn.name);
      auto& diag = k.error(k.label(0) ? k.label(0)->range : k.key_range(), fmt::format("unknown key '{}'", b.input), "E012");
      if (auto near = nearest(b.input, names); !near.empty()) diag.help(fmt::format("did you mean '{}'?", near));
      std::string list;
      for (auto n : names) list += (list.empty() ? "" : ", ") + std::string(n);
      diag.note("the keys: " + list);
      continue;
    }
    for (auto r : kReservedKeys)
      if (r == b.input)
        k.error(k.range(), fmt::format("key '{}' is play's own (Escape quits, P pauses, R restarts, C and F1-F3 "
                                       "switch the camera, Return starts)", b.input));
    d.keys.push_back(b);
  }
  if (Block pad = root.child("gamepad"); pad.present()) lower_device(pad, d.gamepad, true);
  for (const Block& j : root.all("joystick")) {
    JoystickMapDesc jm;
    jm.match = j.label_text(0);
    lower_device(j, jm.bindings, false);
    d.joysticks.push_back(std::move(jm));
  }
  if (Block m = root.child("motion"); m.present()) lower_motion(m, d.motion);
}

const bool registered = register_schema<InputMapDesc>(
    "controls", "The trainee's devices mapped onto the machine's controls, and the motion platform.",
    {
        block("key", {label("key", name(), "the key's name (A..Z, Digit0..Digit9, Left, Right, Up, Down, Space, "
                                           "LeftShift, F4..F12, Keypad0..Keypad9, ...)")},
              press_section, "a keyboard key, by its position (its scancode)")
            .many(),
        block("gamepad", {}, gamepad_section, "the game controller's axes and buttons"),
        block("joystick", {label("match", text(), "a part of the device's name (\"\": any joystick)")},
              joystick_section, "a raw joystick's axes and buttons")
            .many(),
        block("motion", {}, motion_section, "the motion platform (none without this block)"),
    },
    &lower_input_map);

}  // namespace
}  // namespace hudsim::dsl
