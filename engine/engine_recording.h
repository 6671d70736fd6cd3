// Recording and replay of the controls of every step.
//
// The recorder keeps only changes: (step, field, value) whenever a control differs from the step
// before (step 0 compares with default Controls). Values are written in their shortest exact text
// form, so a replay feeds the plugin bit-identical controls and must end in the same state hash.
//
// Recording file (text), version 2:
//   hudsim-recording 2
//   plugin engine-test-cart           the plugin that ran
//   h 0.0013                          physics step, s
//   steps 15385                       steps run (at most 48 h of simulated time)
//   source the built-in driver (...)  what produced the controls (free text)
//   hash 0x0123456789abcdef           final state hash after `steps` steps
//   program 0.1 (git 1a2b3c4)         the program version that recorded (free text)
//   build x86-64-v3 g++ 12.2.0        the arithmetic of its build: instruction set, compiler (free text)
//   content 0x89ab... default.scenario   each content file the run read: FNV-1a 64 of its bytes and
//   content 0x0123... ../machines/tractor.machine   its path relative to the scenario's folder
//   seed 7                            optional: the sensors' noise seed given to the run (hudsim run --seed)
//   controls                          then one change per line: step, control name, value
//   0 gear_select 0
//   769 throttle 0.0006
//   end
//   trace 77 engine.speed bucket.height   optional: every 77 steps, these signals (SI values)
//   77 104.7 0.25                     step count after which the row was taken (t = step h), values
//   end
// Version 1 (no program, build, content or trace lines) is still read. '#' starts a comment.
// Errors are `file:line:col: error: message` (TextError); nothing is reserved from a count the file
// claims, so a hostile file costs at most its own size.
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

// A content file a recorded run read.
struct RecordedFile {
  std::string path;        // relative to the scenario's folder
  std::uint64_t hash = 0;  // FNV-1a 64 of the file's bytes
  friend bool operator==(const RecordedFile&, const RecordedFile&) = default;
};

// A low-rate trace of signals, so a replay can say how far each drifted.
struct SignalTrace {
  std::int64_t every = 0;            // steps between rows (0: no trace)
  std::vector<std::string> names;    // signal names
  std::vector<std::int64_t> steps;   // per row: steps run when it was taken (t = steps h)
  std::vector<double> values;        // rows x names, SI
  std::size_t rows() const { return steps.size(); }
  bool empty() const { return names.empty() || steps.empty(); }
};

inline constexpr int kRecordingVersion = 2;
inline constexpr double kMaxRecordingSeconds = 48.0 * 3600.0;  // simulated time a recording may claim
inline constexpr double kMinRecordingStep = 1e-7;  // s: the steps a mechanism may take (its `step` key)
inline constexpr double kMaxRecordingStep = 1.0;

struct Recording {
  int version = kRecordingVersion;  // as read (written: always the current one)
  std::string plugin;
  double h = 0.0;
  std::int64_t steps = 0;
  std::string source;
  std::uint64_t state_hash = 0;
  std::string program;               // version 2: program version (empty when unknown)
  std::string build;                 // version 2: instruction set and compiler
  std::vector<RecordedFile> content; // version 2: content files read
  std::int64_t seed = -1;            // version 2, optional: the sensors' noise seed the run chose (-1: the machine's)
  std::vector<ControlChange> changes;  // ordered by step, then field
  SignalTrace trace;                 // version 2, optional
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
