// Signals files for hudsnap and the tests: one frame per row, `time` plus signal values.
//
//   CSV:  a header row of names, e.g. `time, engine.speed [rpm], bucket.mass`; a name may give its
//         unit in brackets (values are converted to SI); `#` starts a comment line.
//   JSON: an array of flat objects: [{"time": 0.5, "engine.speed": 150.0}, ...] (SI values).
// Names the layout does not read are errors, reported as file:line:col with a suggestion.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "hud/hud_primitives.h"

namespace hudsim::hud {

struct SignalsFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One frame: its source line, its time and one value per HudModel slot (SI; 0 when not given).
struct SignalsRow {
  int line = 0;
  double time = 0.0;
  std::vector<double> values;
};

// Parses `text` (CSV, or JSON when it starts with '['); `path` names the file in messages.
// Throws SignalsFileError.
std::vector<SignalsRow> read_signals(const HudModel& model, const std::string& path, const std::string& text);

}  // namespace hudsim::hud
