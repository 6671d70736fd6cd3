#include "engine/engine_controls.h"

#include <array>

namespace hudsim::engine {

namespace {
constexpr std::array<ControlField, 13> kFields{{
    {"steering", ControlKind::kAxis, -1.0, 1.0, "-1 full left .. +1 full right"},
    {"throttle", ControlKind::kAxis, 0.0, 1.0, "accelerator, 0 .. 1"},
    {"brake", ControlKind::kAxis, 0.0, 1.0, "service brake, 0 .. 1"},
    {"clutch", ControlKind::kAxis, 0.0, 1.0, "0 engaged .. 1 disengaged"},
    {"loader_lift", ControlKind::kAxis, -1.0, 1.0, "-1 lower .. +1 raise"},
    {"loader_tilt", ControlKind::kAxis, -1.0, 1.0, "-1 dump .. +1 curl"},
    {"gear_select", ControlKind::kGear, -1.0, 16.0, "-1 reverse, 0 neutral, 1..n"},
    {"gear_up", ControlKind::kEdge, 0.0, 1.0, "shift up one gear (one step)"},
    {"gear_down", ControlKind::kEdge, 0.0, 1.0, "shift down one gear (one step)"},
    {"parking_brake", ControlKind::kFlag, 0.0, 1.0, "0/1"},
    {"diff_lock", ControlKind::kFlag, 0.0, 1.0, "0/1"},
    {"four_wheel_drive", ControlKind::kFlag, 0.0, 1.0, "0/1"},
    {"alarm_ack", ControlKind::kEdge, 0.0, 1.0, "acknowledge the active alarm (one step)"},
}};
}  // namespace

std::span<const ControlField> control_fields() { return kFields; }

std::optional<std::size_t> control_field_index(std::string_view name) {
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (kFields[i].name == name) return i;
  return std::nullopt;
}

double get_control(const Controls& c, std::size_t field) {
  switch (field) {
    case 0: return c.steering;
    case 1: return c.throttle;
    case 2: return c.brake;
    case 3: return c.clutch;
    case 4: return c.loader_lift;
    case 5: return c.loader_tilt;
    case 6: return static_cast<double>(c.gear_select);
    case 7: return c.gear_up ? 1.0 : 0.0;
    case 8: return c.gear_down ? 1.0 : 0.0;
    case 9: return c.parking_brake ? 1.0 : 0.0;
    case 10: return c.diff_lock ? 1.0 : 0.0;
    case 11: return c.four_wheel_drive ? 1.0 : 0.0;
    case 12: return c.alarm_ack ? 1.0 : 0.0;
  }
  return 0.0;
}

void set_control(Controls& c, std::size_t field, double v) {
  switch (field) {
    case 0: c.steering = v; break;
    case 1: c.throttle = v; break;
    case 2: c.brake = v; break;
    case 3: c.clutch = v; break;
    case 4: c.loader_lift = v; break;
    case 5: c.loader_tilt = v; break;
    case 6: c.gear_select = static_cast<std::int32_t>(v); break;
    case 7: c.gear_up = v != 0.0; break;
    case 8: c.gear_down = v != 0.0; break;
    case 9: c.parking_brake = v != 0.0; break;
    case 10: c.diff_lock = v != 0.0; break;
    case 11: c.four_wheel_drive = v != 0.0; break;
    case 12: c.alarm_ack = v != 0.0; break;
  }
}

}  // namespace hudsim::engine
