// An input script for `hudsim play --input-script FILE`: device events at simulated times, applied
// through the controls file's mapping on the physics thread at the first step at or after their
// time, so a scripted session is reproducible in its physics whatever the frame rate.
//
//   # comments start with '#'; blank lines are ignored; one event a line: TIME VERB ARGS...
//   0.5   key Up down              a key (by its controls-file name) is held from here ...
//   3.0   key Up up                ... until here
//   3.2   key E press              held for one step (an edge: one gear up)
//   4.0   pad axis leftx -0.4      a game-controller axis (-1..1; triggers 0..1)
//   4.5   pad button a down        a game-controller button: down | up | press
//   5.0   joy axis 0 0.25          the raw joystick's axis (the controls file's first joystick entry)
//   5.5   joy button 4 press       ... and button
//   6.0   camera chase             the window's camera: cabin | chase | top
//   8.0   quit                     the session ends here (as the Escape key)
// Times are in s, >= 0 and non-decreasing. Errors are `file:line:col: error: ...` (engine::TextError).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/desc_input_map.h"
#include "engine/engine_input.h"
#include "tools/play/play_input_map.h"

namespace hudsim::play {

struct ScriptEvent {
  enum class Kind { key, pad_axis, pad_button, joy_axis, joy_button, camera, quit } kind = Kind::key;
  double t = 0.0;
  int code = 0;              // scancode, axis or button index
  enum class Act { down, up, press } act = Act::down;
  double value = 0.0;        // axes
  std::string camera;        // camera
  int line = 0;
};

struct InputScript {
  std::string file;
  std::vector<ScriptEvent> events;  // by time
  double quit_time() const;         // the first quit's time; < 0 without one
};

InputScript parse_input_script(std::string_view text, std::string file);
InputScript load_input_script(const std::string& path);  // throws engine::TextError

// Plays a script's device events through the mapping (an engine input source on the physics thread).
class ScriptInputSource final : public engine::InputSource {
 public:
  ScriptInputSource(const InputScript& script, const dsl::InputMapDesc& map, double h);
  std::string describe() const override;
  void fill(std::int64_t step, double t, const engine::SignalBus& bus, engine::Controls& out) override;
  const DeviceState& state() const { return state_; }

 private:
  const InputScript& script_;
  InputMapper mapper_;
  DeviceState state_;
  std::size_t next_ = 0;
  std::vector<int> release_keys_, release_pad_, release_joy_;  // pressed last step: up now
  double h_ = 0.0;
};

}  // namespace hudsim::play
