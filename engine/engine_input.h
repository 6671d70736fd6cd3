// Input sources: where each step's Controls come from. Behind one interface: a recorded input file
// (below), a driver program (the built-in scripted driver in engine_driver.h; the autopilot later),
// a replay of a recording (engine_recording.h), devices (later).
//
// Input file format (text, one table):
//   # comments start with '#', anywhere on a line; blank lines are ignored
//   hold = linear                  optional, before the header: 'step' (default) or 'linear'
//   t, throttle, brake, steering   header: 't' (time in s) first, then control names (any subset)
//   0,   0,   0,   0               one row per time; times strictly increase, the first one >= 0
//   2.5, 0.6, 0,   0.1
// Between rows, axes (steering, throttle, ...) hold the row's value ('step') or interpolate linearly
// to the next row ('linear'); gear_select and flags always hold; edges (gear_up, gear_down,
// alarm_ack) are true on the one step at which their row becomes active. Before the first row the
// first row holds; after the last row the last row holds. Controls without a column keep their
// defaults. Errors are `file:line:col: error: message` (TextError); bad files never crash.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/engine_controls.h"
#include "engine/engine_signals.h"

namespace hudsim::engine {

class InputSource {
 public:
  virtual ~InputSource() = default;
  // One line saying what drives the machine, e.g. "the input file 'x.csv' (4 rows)".
  virtual std::string describe() const = 0;
  // Resolves the signal names the source reads (once, at load). Throws SignalBindError.
  virtual void bind(const SignalBus& bus) {}
  // Fills the controls of step n (t = n h). Called once per step with increasing n. No allocation.
  virtual void fill(std::int64_t step, double t, const SignalBus& bus, Controls& out) = 0;
};

enum class HoldMode { kStep, kLinear };

// A parsed input file (immutable).
struct InputTable {
  std::string file;
  HoldMode hold = HoldMode::kStep;
  std::vector<std::size_t> fields;  // (columns) control field index of each column after 't'
  std::vector<double> times;        // (rows) s, strictly increasing
  std::vector<double> values;       // (rows x columns) row-major
  std::size_t rows() const { return times.size(); }
  double value(std::size_t row, std::size_t col) const { return values[row * fields.size() + col]; }
};

// Parses the text of an input file; `file` names it in messages. Throws TextError.
InputTable parse_input_table(std::string_view text, std::string file);
// Reads and parses a file. Throws TextError (also when the file cannot be read).
InputTable load_input_table(const std::string& path);

// Plays an input table back, step by step.
class InputFileSource final : public InputSource {
 public:
  explicit InputFileSource(InputTable table);
  std::string describe() const override;
  void fill(std::int64_t step, double t, const SignalBus& bus, Controls& out) override;
  const InputTable& table() const { return table_; }

 private:
  InputTable table_;
  std::size_t row_ = 0;        // active row: the last with times[row] <= t (0 before the first)
  std::int64_t fired_ = -1;    // last row whose edges were emitted
};

// Reads a whole file into a string. Throws TextError when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace hudsim::engine
