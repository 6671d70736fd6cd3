// The names a controls file gives device inputs: keys by their USB HID usage (SDL's scancodes are
// these codes, so tools/play passes them to SDL unchanged), a game controller's axes and buttons in
// SDL's order (SDL_GameControllerAxis / SDL_GameControllerButton), and the bindable controls
// (engine/engine_controls.h; tests/play checks the two lists agree).

#include "dsl/desc_input_map.h"

namespace hudsim::dsl {

namespace {
constexpr KeyName kKeys[] = {
    {"A", 4},  {"B", 5},  {"C", 6},  {"D", 7},  {"E", 8},  {"F", 9},  {"G", 10}, {"H", 11}, {"I", 12},
    {"J", 13}, {"K", 14}, {"L", 15}, {"M", 16}, {"N", 17}, {"O", 18}, {"P", 19}, {"Q", 20}, {"R", 21},
    {"S", 22}, {"T", 23}, {"U", 24}, {"V", 25}, {"W", 26}, {"X", 27}, {"Y", 28}, {"Z", 29},
    {"Digit1", 30}, {"Digit2", 31}, {"Digit3", 32}, {"Digit4", 33}, {"Digit5", 34}, {"Digit6", 35},
    {"Digit7", 36}, {"Digit8", 37}, {"Digit9", 38}, {"Digit0", 39},
    {"Return", 40}, {"Escape", 41}, {"Backspace", 42}, {"Tab", 43}, {"Space", 44}, {"Minus", 45},
    {"Equals", 46}, {"LeftBracket", 47}, {"RightBracket", 48}, {"Backslash", 49}, {"Semicolon", 51},
    {"Apostrophe", 52}, {"Grave", 53}, {"Comma", 54}, {"Period", 55}, {"Slash", 56}, {"CapsLock", 57},
    {"F1", 58}, {"F2", 59}, {"F3", 60}, {"F4", 61}, {"F5", 62}, {"F6", 63}, {"F7", 64}, {"F8", 65},
    {"F9", 66}, {"F10", 67}, {"F11", 68}, {"F12", 69},
    {"Insert", 73}, {"Home", 74}, {"PageUp", 75}, {"Delete", 76}, {"End", 77}, {"PageDown", 78},
    {"Right", 79}, {"Left", 80}, {"Down", 81}, {"Up", 82},
    {"KeypadDivide", 84}, {"KeypadMultiply", 85}, {"KeypadMinus", 86}, {"KeypadPlus", 87}, {"KeypadEnter", 88},
    {"Keypad1", 89}, {"Keypad2", 90}, {"Keypad3", 91}, {"Keypad4", 92}, {"Keypad5", 93}, {"Keypad6", 94},
    {"Keypad7", 95}, {"Keypad8", 96}, {"Keypad9", 97}, {"Keypad0", 98},
    {"LeftCtrl", 224}, {"LeftShift", 225}, {"LeftAlt", 226}, {"RightCtrl", 228}, {"RightShift", 229},
    {"RightAlt", 230},
};
constexpr std::string_view kPadAxes[] = {"leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
constexpr std::string_view kPadButtons[] = {"a",         "b",          "x",          "y",
                                                       "back",      "guide",      "start",      "leftstick",
                                                       "rightstick", "leftshoulder", "rightshoulder", "dpup",
                                                       "dpdown",    "dpleft",     "dpright"};
using K = BindableControl::Kind;
constexpr BindableControl kControls[] = {
    {"steering", K::axis, -1, 1},       {"throttle", K::axis, 0, 1},    {"brake", K::axis, 0, 1},
    {"clutch", K::axis, 0, 1},          {"loader_lift", K::axis, -1, 1}, {"loader_tilt", K::axis, -1, 1},
    {"gear_select", K::gear, -1, 16},   {"gear_up", K::edge, 0, 1},     {"gear_down", K::edge, 0, 1},
    {"parking_brake", K::flag, 0, 1},   {"diff_lock", K::flag, 0, 1},   {"four_wheel_drive", K::flag, 0, 1},
    {"alarm_ack", K::edge, 0, 1},
};
}  // namespace

std::span<const KeyName> key_names() { return kKeys; }
std::span<const std::string_view> pad_axis_names() { return kPadAxes; }
std::span<const std::string_view> pad_button_names() { return kPadButtons; }
std::span<const BindableControl> bindable_controls() { return kControls; }
const BindableControl* find_bindable_control(std::string_view name) {
  for (const auto& c : kControls)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace hudsim::dsl
