// The trainee's devices through SDL (on the window's thread, which pumps SDL's events): the
// keyboard by its state (SDL_GetKeyboardState: hold to act, never key repeat), the first game
// controller SDL has a mapping for (SDL_GameController), and the first other joystick (a wheel with
// pedals) matched against the controls file's joystick entries by name. Devices may come and go.
#pragma once

#include <SDL.h>

#include <string>

#include "dsl/desc_input_map.h"
#include "tools/play/play_input_map.h"

namespace hudsim::play {

class Devices {
 public:
  explicit Devices(const dsl::InputMapDesc& map);
  ~Devices();
  // Opens or closes devices on SDL's device events; true when the event was one.
  bool handle(const SDL_Event& e);
  // The devices' state now.
  void read(DeviceState& out) const;
  std::string describe() const;  // "keyboard, gamepad 'Xbox Controller', joystick 'G29' (as '')"

 private:
  void open_all();
  void close_all();
  const dsl::InputMapDesc& map_;
  SDL_GameController* pad_ = nullptr;
  SDL_Joystick* joystick_ = nullptr;
  int joystick_map_ = -1;
};

}  // namespace hudsim::play
