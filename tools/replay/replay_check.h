// What a recording depends on, and a replay that says what differs.
//
// A run's recording (engine/engine_recording.h, version 2) names what its result depends on: the
// FNV-1a 64 hash of every content file the load read (the dsl Session's sources and the machine's
// mesh files, with paths relative to the scenario's folder), the program version and the build's
// arithmetic (instruction set flavour and compiler), and it carries a low-rate trace of every
// signal (5 Hz). `hudsim replay` checks the first three before running and says plainly what
// differs, then runs, and reports per signal the largest deviation from the trace, when it
// happened and when the signal first deviated at all, besides the final state hash.
//
// The run side (hudsim run --record):   stamp_recording(rec, content.files, trace)
//   with `trace = &add_trace(sim, steps)` added before the run.
// The replay side:                     replay_recording(path, options); options.setup adds the
//   systems the run had (the scenario runtime), options.fill_report completes the RunReport that
//   --report DIR writes with report::write_report.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl.h"
#include "engine/engine.h"
#include "tools/report/run_report.h"

namespace hudsim::tools {

struct JobContent;  // tools/hudsim_engine_job.h

// ---------------------------------------------------------------- what a run depends on
struct BuildInfo {
  std::string program;   // "0.1 (git 1a2b3c4)": the project version and git describe at build time
  std::string arch;      // "x86-64-v3" (FMA, AVX2) or "baseline", from the compiler's own macros
  std::string compiler;  // "g++ 12.2.0"
  std::string build() const { return arch + " " + compiler; }  // the recording's `build` line
};
const BuildInfo& this_build();

std::uint64_t fnv1a64(std::string_view bytes);

// Every content file a scenario load read: the session's sources (scenario, machine, world, HUD,
// imports) and the machine's meshes; paths relative to the scenario's folder, in load order.
std::vector<engine::RecordedFile> content_files(const dsl::Session& session, const dsl::MachineDesc& machine,
                                                const std::string& scenario_path);

// ---------------------------------------------------------------- the trace
// Samples every signal of the bus at its rate into rows reserved before the run (no allocation
// in the step); rows are taken after a step's physics, as engine::SignalLog does.
class TraceRecorder final : public engine::System {
 public:
  TraceRecorder(const engine::SignalBus& bus, std::int64_t every, std::int64_t steps);
  void update(const engine::StepContext& ctx) override;
  const engine::SignalTrace& trace() const { return trace_; }

 private:
  engine::SignalTrace trace_;
  std::size_t capacity_ = 0;
};
// Adds a TraceRecorder ("trace", stage record) sampling at `rate_hz` for a run of `steps` steps.
// Every signal at 5 Hz: the tractor's 131 signals make about 12 kB per simulated second of text.
inline constexpr double kTraceRateHz = 5.0;
TraceRecorder& add_trace(engine::Simulation& sim, std::int64_t steps, double rate_hz = kTraceRateHz);

// Fills a recording's program, build, content files and trace (trace may be null).
void stamp_recording(engine::Recording& rec, const std::vector<engine::RecordedFile>& files, const TraceRecorder* trace);

// ---------------------------------------------------------------- the checks
// Differences between what a recording names and what this program and the files on disk are
// now, one sentence each; empty when all match. `scenario` is the recording's scenario path
// (content paths are relative to its folder).
std::vector<std::string> provenance_differences(const engine::Recording& rec, const std::string& scenario,
                                                const BuildInfo& now);
// Files read now but not named by the recording (after a load), one sentence each.
std::vector<std::string> unrecorded_files(const engine::Recording& rec, const std::vector<engine::RecordedFile>& now,
                                          const std::string& scenario);

// Display unit of a signal: its unit text and the SI value of one display unit.
struct DisplayUnit {
  std::string unit = "1";
  double factor = 1.0;
};
using UnitOf = std::function<DisplayUnit(const std::string& name)>;

// Per signal of both traces, in the recorded order: the largest deviation (display units), when,
// and the first time the value differed bitwise. Rows are matched by step. Signals only in one
// trace are named in `notes`.
struct DriftResult {
  std::vector<report::SignalDrift> signals;  // every compared signal
  std::size_t rows_compared = 0;
  std::vector<std::string> notes;
  bool identical() const;
};
DriftResult trace_drift(const engine::SignalTrace& recorded, const engine::SignalTrace& replayed, double h,
                        const UnitOf& unit_of);
std::string format_drift(const DriftResult& d, double rate_hz);

// ---------------------------------------------------------------- the generic part of a report
// Provenance, times, hash, step times and the logged signals (in display units of the machine's
// sensors), the places of the world; the scenario's outcome, score and timeline are left for the
// caller. `signals` may be null; `signal_names` are the names the log was made with (empty: the log
// holds every signal of the bus, as engine::SignalLog(bus, {}) does).
report::RunReport report_from_run(const engine::Simulation& sim, const JobContent& content, const engine::RunResult& r,
                                  const engine::SignalLog* signals, const std::vector<std::string>& signal_names);

// ---------------------------------------------------------------- the steps of a replay
// Before: the scenario to load (the recorded path, or the same path next to the recording when it
// is not found from here) and what differs from the recording; both printed.
struct ReplayPlan {
  std::string scenario;
  std::vector<std::string> notes;
};
ReplayPlan plan_replay(const engine::Recording& rec, const std::string& recording_path);
// Adds the trace recorder a replay compares with the recorded trace (the recording's period).
TraceRecorder& add_replay_trace(engine::Simulation& sim, const engine::Recording& rec);
// After: the drift of every traced signal (display units of the machine's sensors), printed.
DriftResult replay_drift(const engine::Recording& rec, const TraceRecorder& trace, const dsl::MachineDesc& machine,
                         const engine::SignalBus& bus);
// The report's replay part: outcome replay_identical / replay_differs, notes, drift lines.
void add_replay_findings(report::RunReport& rep, bool identical, const std::vector<std::string>& notes,
                         const DriftResult& drift, std::uint64_t hash, std::uint64_t recorded_hash);
// The generic part of a report from the pieces (report_from_run above, without a JobContent).
report::RunReport report_from_parts(const engine::Simulation& sim, const std::string& scenario_name,
                                    const std::string& scenario_path, const dsl::MachineDesc& machine,
                                    const dsl::WorldDesc& world, const std::vector<engine::RecordedFile>& files,
                                    const engine::RunResult& r, const engine::SignalLog* signals,
                                    const std::vector<std::string>& signal_names);

// ---------------------------------------------------------------- the replay of a machine run
struct ReplayOptions {
  std::string report_dir;  // --report DIR: write the run report there (empty: none)
  double report_rate_hz = 10.0;  // rate of the report's signals
  // Adds the systems the recorded run had besides physics (e.g. the scenario runtime), before it runs.
  std::function<void(engine::Simulation&, const JobContent&)> setup;
  // Completes the report (outcome, score, timeline) after the run.
  std::function<void(const engine::Simulation&, const engine::RunResult&, report::RunReport&)> fill_report;
};
// Checks, replays and reports. Exit code: 0 bit-identical (state hash and trace), 1 differs or
// the run failed, 2 bad input. Throws engine::TextError for a malformed recording and
// std::exception when the recorded scenario cannot be loaded (the caller prints them, exit 2).
int replay_recording(const std::string& path, const ReplayOptions& options = {});

}  // namespace hudsim::tools
