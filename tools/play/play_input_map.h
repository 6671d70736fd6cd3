// The trainee's devices -> the machine's controls, by a controls file (dsl/desc_input_map.h).
//   DeviceState   what the devices report at one instant: keys held (by scancode), the game
//                 controller's axes and buttons, one raw joystick's axes and buttons
//   InputMapper   maps states to Controls step by step on the physics thread: keys act by state
//                 (hold to act, never by key repeat), axes slew at the binding's ramp, edges fire once
//                 per press, toggles flip once per press. Deterministic: the same states at the same
//                 steps give the same controls.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dsl/desc_input_map.h"
#include "engine/engine_controls.h"

namespace hudsim::play {

struct DeviceState {
  std::array<std::uint8_t, 256> keys{};        // 1 while held, by USB HID usage (SDL scancode)
  bool pad = false;                            // a game controller is open
  std::array<float, 6> pad_axis{};             // SDL's axes: sticks -1..1, triggers 0..1
  std::array<std::uint8_t, 15> pad_button{};   // SDL's buttons
  int joystick = -1;                           // index of the matched InputMapDesc::joysticks entry; -1 none
  std::array<float, 16> joy_axis{};            // -1..1
  std::array<std::uint8_t, 32> joy_button{};
};

// The value of an axis binding for a raw value (-1..1), in the control's span [lo, hi] (lo is
// -hi for centred controls, 0 for pedals): invert, map `input` onto the span, dead zone, curve.
double axis_value(const dsl::InputBindingDesc& b, double raw, double lo, double hi);

class InputMapper {
 public:
  explicit InputMapper(const dsl::InputMapDesc& map);
  // The controls of one step of h seconds for the devices' state.
  void map(const DeviceState& state, double h, engine::Controls& out);
  void reset();  // back to rest (a restart)

 private:
  struct Bound {
    const dsl::InputBindingDesc* desc;
    std::size_t field;  // engine control field
    double lo, hi;
    int joystick = -1;  // joystick bindings: their entry
    double level = 0.0; // keys and buttons on axes: the current value
    bool was_down = false;
  };
  bool down(const Bound& b, const DeviceState& s) const;
  double raw_axis(const Bound& b, const DeviceState& s) const;
  std::vector<Bound> bound_;
  std::vector<std::uint8_t> toggled_;  // per control field
};

}  // namespace hudsim::play
