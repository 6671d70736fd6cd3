#include "tools/play/play_devices.h"

#include <fmt/format.h>

#include <algorithm>

namespace hudsim::play {

Devices::Devices(const dsl::InputMapDesc& map) : map_(map) {
  SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK);
  open_all();
}

Devices::~Devices() { close_all(); }

void Devices::close_all() {
  if (pad_) SDL_GameControllerClose(pad_);
  if (joystick_) SDL_JoystickClose(joystick_);
  pad_ = nullptr, joystick_ = nullptr, joystick_map_ = -1;
}

void Devices::open_all() {
  close_all();
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_IsGameController(i)) {
      if (!pad_) pad_ = SDL_GameControllerOpen(i);
      continue;
    }
    if (joystick_) continue;
    const char* name = SDL_JoystickNameForIndex(i);
    const std::string n = name ? name : "";
    for (std::size_t j = 0; j < map_.joysticks.size() && joystick_map_ < 0; ++j)
      if (map_.joysticks[j].match.empty() || n.find(map_.joysticks[j].match) != std::string::npos)
        joystick_map_ = static_cast<int>(j);
    if (joystick_map_ >= 0) joystick_ = SDL_JoystickOpen(i);
  }
}

bool Devices::handle(const SDL_Event& e) {
  switch (e.type) {
    case SDL_CONTROLLERDEVICEADDED:
    case SDL_CONTROLLERDEVICEREMOVED:
    case SDL_JOYDEVICEADDED:
    case SDL_JOYDEVICEREMOVED: open_all(); return true;
    default: return false;
  }
}

void Devices::read(DeviceState& out) const {
  int count = 0;
  const Uint8* keys = SDL_GetKeyboardState(&count);
  for (int k = 0; k < static_cast<int>(out.keys.size()); ++k) out.keys[k] = k < count && keys[k] ? 1 : 0;
  out.pad = pad_ != nullptr;
  for (int a = 0; a < static_cast<int>(out.pad_axis.size()); ++a)
    out.pad_axis[a] = pad_ ? std::max(-1.0f, SDL_GameControllerGetAxis(pad_, static_cast<SDL_GameControllerAxis>(a)) / 32767.0f) : 0.0f;
  for (int b = 0; b < static_cast<int>(out.pad_button.size()); ++b)
    out.pad_button[b] = pad_ && SDL_GameControllerGetButton(pad_, static_cast<SDL_GameControllerButton>(b)) ? 1 : 0;
  out.joystick = joystick_ ? joystick_map_ : -1;
  const int axes = joystick_ ? SDL_JoystickNumAxes(joystick_) : 0, buttons = joystick_ ? SDL_JoystickNumButtons(joystick_) : 0;
  for (int a = 0; a < static_cast<int>(out.joy_axis.size()); ++a)
    out.joy_axis[a] = a < axes ? std::max(-1.0f, SDL_JoystickGetAxis(joystick_, a) / 32767.0f) : 0.0f;
  for (int b = 0; b < static_cast<int>(out.joy_button.size()); ++b)
    out.joy_button[b] = b < buttons && SDL_JoystickGetButton(joystick_, b) ? 1 : 0;
}

std::string Devices::describe() const {
  std::string out = "keyboard";
  if (pad_) out += fmt::format(", game controller '{}'", SDL_GameControllerName(pad_) ? SDL_GameControllerName(pad_) : "?");
  if (joystick_)
    out += fmt::format(", joystick '{}' (as \"{}\")", SDL_JoystickName(joystick_) ? SDL_JoystickName(joystick_) : "?",
                       map_.joysticks[static_cast<std::size_t>(joystick_map_)].match);
  return out;
}

}  // namespace hudsim::play
