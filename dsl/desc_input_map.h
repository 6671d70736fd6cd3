// A controls file (`hudsim 1 controls`, dsl/schema_input_map.cpp): how the trainee's devices drive
// the machine's controls in `hudsim play` (keyboard keys, a game controller's axes and buttons, raw
// joysticks such as steering wheels with pedals), and where the motion platform's set-points go.
// Plain data; tools/play/play_input_map.h applies it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hudsim::dsl {

// One binding of a device input to a control (engine/engine_controls.h names them).
//   keys and buttons: while held, an axis control moves toward `value` at `rate` per second (0: at
//                     once) and back to its rest value at `return_rate` when released (0: it stays);
//                     a flag is on while held (or flips on each press with `toggle`); an edge control
//                     (gear_up, gear_down, alarm_ack) fires once per press; gear_select selects `value`.
//   axes:             the raw value r in -1..1 (triggers 0..1) is inverted if asked, mapped from `input`
//                     (lo..hi) onto the control's span, cut by the dead zone around the control's rest
//                     value and shaped by the response curve |s|^curve (sign kept).
struct InputBindingDesc {
  enum class Source { key, pad_axis, pad_button, joy_axis, joy_button };
  Source source = Source::key;
  int code = 0;            // key: USB HID usage (the SDL scancode); pad: SDL's axis / button index; joystick: index
  std::string input;       // the key / axis / button as written (messages)
  std::string control;     // control name
  double value = 1.0;      // keys and buttons: target value while held
  double rate = 0.0;       // 1/s, keys and buttons on axes: full deflections a second toward `value` (0: at once)
  double return_rate = 0.0;  // 1/s, keys and buttons on axes: full deflections a second back to rest (0: at once)
  bool returns = true;     // keys and buttons on axes: back to rest when released (off: the value stays)
  bool toggle = false;     // flags: each press flips it
  double input_lo = -1.0, input_hi = 1.0;  // axes: raw values mapped onto the control's span
  double dead_zone = 0.0;  // axes: fraction of the span around the rest value that reads as rest
  double curve = 1.0;      // axes: response exponent (1: linear)
  bool invert = false;     // axes: r -> -r first
  int line = 0, column = 0;  // where it is written
};

// A raw joystick (any device SDL has no game-controller mapping for, e.g. a steering wheel with
// pedals), chosen by a part of its name ("" matches any joystick).
struct JoystickMapDesc {
  std::string match;
  std::vector<InputBindingDesc> bindings;
};

// The 2-DOF motion platform: roll and pitch set-points by a classical washout of the cabin's motion
// (tools/play/play_washout.h), sent as UDP datagrams (tools/play/play_motion_link.h).
struct MotionDesc {
  bool present = false;
  std::string host = "127.0.0.1";
  int port = 9750;
  double rate = 100.0;            // Hz, datagrams (and filter updates) a second
  double onset_cutoff = 0.3;      // Hz: corner of the high-pass of the cabin's roll and pitch (onset cues)
  double tilt_cutoff = 0.5;       // Hz: corner of the low-pass of the specific force (tilt coordination)
  double onset_gain = 1.0;        // of the cabin's roll and pitch
  double tilt_gain = 1.0;         // of the tilt angle asin(f / g)
  double tilt_rate_limit = 0.052; // rad/s: tilt coordination below the trainee's rotation threshold
  double rate_limit = 0.35;       // rad/s: the platform's angular rate
  double roll_limit = 0.26;       // rad
  double pitch_limit = 0.26;      // rad
};

struct InputMapDesc {
  std::string name;
  std::string source_file;
  std::vector<InputBindingDesc> keys;
  std::vector<InputBindingDesc> gamepad;
  std::vector<JoystickMapDesc> joysticks;
  MotionDesc motion;
};

// The names of keys (USB HID usage codes, which are SDL's scancodes), of a game controller's axes and
// buttons (SDL's order), and of the controls a binding may drive (engine/engine_controls.h).
struct KeyName {
  std::string_view name;
  int usage;
};
std::span<const KeyName> key_names();
std::span<const std::string_view> pad_axis_names();
std::span<const std::string_view> pad_button_names();
struct BindableControl {
  std::string_view name;
  enum class Kind { axis, gear, flag, edge } kind;
  double lo, hi;  // its values; the rest value is 0
};
std::span<const BindableControl> bindable_controls();
const BindableControl* find_bindable_control(std::string_view name);

}  // namespace hudsim::dsl
