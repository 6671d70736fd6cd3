// Signals files for hudsnap and the tests: one frame per row, `time` plus signal values.
//
//   CSV:  a header row of names, e.g. `time, engine.speed [rpm], bucket.mass`; a name may give its
//         unit in brackets (values are converted to SI); `#` starts a comment line.
//   JSON: an array of flat objects: [{"time": 0.5, "engine.speed": 150.0}, ...] (SI values).
// A name the layout does not read is ignored with a note when it is a known signal (a sensor of the
// machine the input names: `known`), and otherwise an error, reported as file:line:col with a suggestion.
// Frames are named by their time: frame_file_name().
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/dsl_units.h"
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
// Columns (keys) naming a signal of `known` that the layout does not read are ignored, each with one
// "file:line:col: note: ..." line appended to `notes` (when given). Throws SignalsFileError.
// A column's unit must have its signal's dimension: `dims` gives it for the machine's sensors; for the
// others the display unit of a gauge that shows the signal does (the time column's is a time). A
// name given twice, and a value that overflows when converted to SI, are errors too.
using SignalDims = std::map<std::string, dsl::Dim, std::less<>>;
std::vector<SignalsRow> read_signals(const HudModel& model, const std::string& path, const std::string& text,
                                     const std::vector<std::string>& known = {},
                                     std::vector<std::string>* notes = nullptr, const SignalDims* dims = nullptr);

// The PNG name of a frame at `time` (s): "frame_t0012.500s.png", the time with 3 decimals and at least
// 4 digits before the point, so names sort by time up to 9999.999 s (negative times: "frame_t-001.000s.png").
// `repeat` > 0 marks the repeat-th further frame at the same time: "frame_t0012.500s_2.png" for the first.
std::string frame_file_name(double time, int repeat = 0);

}  // namespace hudsim::hud
