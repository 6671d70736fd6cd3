// Recording and replay of the controls of every step.
//
// The recorder keeps only changes: (step, field, value) whenever a control differs from the step
// before (step 0 compares with default Controls). Values are written in their shortest exact text
// form, so a replay feeds the plugin bit-identical controls and must end in the same state hash.
//
// Recording file (text):
//   hudsim-recording 1
//   plugin engine-test-cart           the plugin that ran
//   h 0.0013                          physics step, s
//   steps 15385                       steps run
//   source the built-in driver (...)  what produced the controls (free text)
//   hash 0x0123456789abcdef           final state hash after `steps` steps
//   controls                          then one change per line: step, control name, value
//   0 gear_select 0
//   769 throttle 0.0006
//   end
// '#' starts a comment. Errors are `file:line:col: error: message` (TextError).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/engine_input.h"

namespace hudsim::engine {

struct ControlChange {
  std::int64_t step = 0;
  std::uint32_t field = 0;  // index into control_fields()
  double value = 0.0;
  friend bool operator==(const ControlChange&, const ControlChange&) = default;
};

struct Recording {
  std::string plugin;
  double h = 0.0;
  std::int64_t steps = 0;
  std::string source;
  std::uint64_t state_hash = 0;
  std::vector<ControlChange> changes;  // ordered by step, then field
};

class ControlsRecorder {
 public:
  // Reserves room for `more_steps` further steps in the worst case (every control changing every
  // step), so record() never allocates; untouched reserved pages cost no memory.
  void reserve(std::int64_t more_steps);
  void clear();
  // Records the controls of step n (n increasing by one from 0). No allocation within the
  // reserved steps; beyond them it drops changes and sets overflowed() rather than allocate.
  void record(std::int64_t step, const Controls& c);
  const std::vector<ControlChange>& changes() const { return changes_; }
  std::int64_t steps_recorded() const { return steps_; }
  bool overflowed() const { return overflowed_; }

 private:
  std::vector<ControlChange> changes_;
  Controls last_{};
  std::int64_t steps_ = 0;
  bool overflowed_ = false;
};

std::string format_recording(const Recording& r);
void write_recording(const Recording& r, const std::string& path);  // throws std::runtime_error
Recording parse_recording(std::string_view text, std::string file);  // throws TextError
Recording load_recording(const std::string& path);                   // throws TextError

// Feeds recorded controls back, step by step.
class ReplaySource final : public InputSource {
 public:
  ReplaySource(std::vector<ControlChange> changes, std::string origin);
  std::string describe() const override;
  void fill(std::int64_t step, double t, const SignalBus& bus, Controls& out) override;

 private:
  std::vector<ControlChange> changes_;
  std::string origin_;
  std::size_t next_ = 0;
  std::int64_t last_step_ = -1;
  Controls current_{};
};

}  // namespace hudsim::engine
