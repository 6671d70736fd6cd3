#include "tools/play/play_input_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hudsim::play {

double axis_value(const dsl::InputBindingDesc& b, double raw, double lo, double hi) {
  if (!std::isfinite(raw)) raw = 0.0;
  const double r = b.invert ? -raw : raw;
  const double u = std::clamp((r - b.input_lo) / (b.input_hi - b.input_lo), 0.0, 1.0);
  const bool centred = lo < 0.0;
  double s = centred ? 2.0 * u - 1.0 : u;  // -1..1 or 0..1
  const double m = std::fabs(s);
  const double cut = m <= b.dead_zone ? 0.0 : (m - b.dead_zone) / (1.0 - b.dead_zone);
  s = std::copysign(std::pow(cut, b.curve), s);
  return centred ? s * hi : lo + s * (hi - lo);
}

InputMapper::InputMapper(const dsl::InputMapDesc& map) {
  const auto add = [&](const dsl::InputBindingDesc& d, int joystick) {
    const auto field = engine::control_field_index(d.control);
    if (!field) throw std::invalid_argument("controls: unknown control '" + d.control + "'");
    const engine::ControlField& f = engine::control_fields()[*field];
    bound_.push_back({&d, *field, f.min, f.max, joystick});
  };
  for (const auto& d : map.keys) add(d, -1);
  for (const auto& d : map.gamepad) add(d, -1);
  for (std::size_t j = 0; j < map.joysticks.size(); ++j)
    for (const auto& d : map.joysticks[j].bindings) add(d, static_cast<int>(j));
  toggled_.assign(engine::control_fields().size(), 0);
}

void InputMapper::reset() {
  for (auto& b : bound_) b.level = 0.0, b.was_down = false;
  std::fill(toggled_.begin(), toggled_.end(), 0);
}

bool InputMapper::down(const Bound& b, const DeviceState& s) const {
  using S = dsl::InputBindingDesc::Source;
  const int c = b.desc->code;
  switch (b.desc->source) {
    case S::key: return c >= 0 && c < static_cast<int>(s.keys.size()) && s.keys[c];
    case S::pad_button: return s.pad && c >= 0 && c < static_cast<int>(s.pad_button.size()) && s.pad_button[c];
    case S::joy_button:
      return s.joystick == b.joystick && c >= 0 && c < static_cast<int>(s.joy_button.size()) && s.joy_button[c];
    default: return false;
  }
}

double InputMapper::raw_axis(const Bound& b, const DeviceState& s) const {
  const int c = b.desc->code;
  if (b.desc->source == dsl::InputBindingDesc::Source::pad_axis)
    return s.pad && c >= 0 && c < static_cast<int>(s.pad_axis.size()) ? s.pad_axis[c] : std::nan("");
  return s.joystick == b.joystick && c >= 0 && c < static_cast<int>(s.joy_axis.size()) ? s.joy_axis[c] : std::nan("");
}

void InputMapper::map(const DeviceState& state, double h, engine::Controls& out) {
  using S = dsl::InputBindingDesc::Source;
  const auto fields = engine::control_fields();
  out = engine::Controls{};
  // Axis controls add up their bindings' values (keyboard and gamepad together), clamped to the span.
  double sum[16] = {};
  bool flag[16] = {};
  for (Bound& b : bound_) {
    const engine::ControlField& f = fields[b.field];
    const dsl::InputBindingDesc& d = *b.desc;
    if (d.source == S::pad_axis || d.source == S::joy_axis) {
      const double raw = raw_axis(b, state);
      if (!std::isnan(raw)) sum[b.field] += axis_value(d, raw, b.lo, b.hi);
      continue;
    }
    const bool is_down = down(b, state);
    const bool pressed = is_down && !b.was_down;
    b.was_down = is_down;
    switch (f.kind) {
      case engine::ControlKind::kAxis: {
        const double span = std::max(std::fabs(b.lo), std::fabs(b.hi));  // rest to full deflection
        const double target = is_down ? d.value : d.returns ? 0.0 : b.level;
        const double rate = is_down ? d.rate : d.return_rate;
        if (rate <= 0.0) b.level = target;
        else {
          const double step = rate * span * h;
          b.level = b.level < target ? std::min(target, b.level + step) : std::max(target, b.level - step);
        }
        sum[b.field] += b.level;
        break;
      }
      case engine::ControlKind::kGear:
        if (is_down) out.gear_select = static_cast<std::int32_t>(d.value);
        break;
      case engine::ControlKind::kFlag:
        if (d.toggle) {
          if (pressed) toggled_[b.field] ^= 1;
        } else {
          flag[b.field] = flag[b.field] || is_down;
        }
        break;
      case engine::ControlKind::kEdge: flag[b.field] = flag[b.field] || pressed; break;
    }
  }
  for (std::size_t i = 0; i < fields.size() && i < 16; ++i) {
    const engine::ControlField& f = fields[i];
    if (f.kind == engine::ControlKind::kAxis) engine::set_control(out, i, std::clamp(sum[i], f.min, f.max) + 0.0);
    if (f.kind == engine::ControlKind::kEdge && flag[i]) engine::set_control(out, i, 1.0);
    if (f.kind == engine::ControlKind::kFlag) {
      const bool has = flag[i] || toggled_[i];
      // four_wheel_drive is on by default: a binding of it turns it off while held / toggled.
      const bool def = engine::get_control(engine::Controls{}, i) != 0.0;
      engine::set_control(out, i, (has != def) ? 1.0 : 0.0);
    }
  }
}

}  // namespace hudsim::play
