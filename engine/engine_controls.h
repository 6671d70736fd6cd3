// The driver's inputs for one step. Filled by an input source (recorded file, driver program,
// devices) and recorded every step for replay. Plain data; compare and hash bitwise.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace hudsim::engine {

struct Controls {
  double steering = 0.0;      // -1 full left .. +1 full right (steering wheel, normalised)
  double throttle = 0.0;      // 0 .. 1 (accelerator pedal / hand throttle)
  double brake = 0.0;         // 0 .. 1 (service brake pedal)
  double clutch = 0.0;        // 0 pedal released (engaged) .. 1 fully pressed (disengaged)
  double loader_lift = 0.0;   // -1 lower .. +1 raise (joystick; spool reference)
  double loader_tilt = 0.0;   // -1 dump .. +1 curl (joystick; spool reference)
  std::int32_t gear_select = kKeepGear;  // requested gear: -1 reverse, 0 neutral, 1..n; kKeepGear = no request
  bool gear_up = false;       // edge: shift one gear up this step
  bool gear_down = false;     // edge: shift one gear down this step
  bool parking_brake = false;
  bool diff_lock = false;
  bool four_wheel_drive = true;
  bool alarm_ack = false;     // acknowledge the active alarm / banner

  static constexpr std::int32_t kKeepGear = INT32_MIN;
  friend bool operator==(const Controls&, const Controls&) = default;
};

// The fields of Controls as a table, so file formats (input files, recordings) name them once.
// Every field reads and writes as a double: bools as 0/1, gear_select as an integer (kKeepGear too).
enum class ControlKind : std::uint8_t {
  kAxis,   // continuous in [min, max]; input files may interpolate it linearly
  kGear,   // integer in [min, max], or Controls::kKeepGear
  kFlag,   // 0/1, held
  kEdge,   // 0/1, true for one step only (gear_up, gear_down, alarm_ack)
};
struct ControlField {
  std::string_view name;
  ControlKind kind;
  double min, max;
  std::string_view doc;
};
std::span<const ControlField> control_fields();
std::optional<std::size_t> control_field_index(std::string_view name);
double get_control(const Controls& c, std::size_t field);
void set_control(Controls& c, std::size_t field, double value);  // value must be valid for the field

}  // namespace hudsim::engine
