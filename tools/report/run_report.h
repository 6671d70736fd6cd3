// The run report: what `hudsim run` and `hudsim replay` write into a report folder.
//
// A RunReport is plain data, filled by the program after a run (it names no physics, engine or
// scenario type, so any run can be reported and tests build one by hand). write_report() turns it
// into files in one folder:
//   summary.json       the outcome, score, sand balance, times, step-time statistics, the score
//                      breakdown, the task timeline and the provenance; always valid JSON
//                      (strings escaped, invalid UTF-8 replaced, non-finite numbers as null)
//   signals.csv        every logged signal, `t [s],engine.speed [rpm],...`, values in display units
//   bucket_mass.png    bucket mass over time (the paper's Fig. 10a)
//   bucket_height_tilt.png  bucket height and tilt over time (Fig. 10b)
//   path.png           the path from above with the pile and dump zone (Fig. 9)
//   step_time.png      compute time of every step against h (Fig. 11)
//   report.html        one self-contained page (images embedded as data URIs, inline CSS, no scripts)
// A plot whose signals are missing says so in its image. The output depends only on the report
// (no clock, no locale): the same report gives the same bytes.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace hudsim::report {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();  // written as null

// One line of the score breakdown.
struct ScoreLine {
  std::string name;
  std::string kind;    // initial | penalty | bonus | metric
  std::string detail;  // e.g. "roll over 10 deg for 3.2 s", "per occurrence, 5 points"
  int count = 0;       // occurrences (penalty/bonus per occurrence); 0 when not counted
  double seconds = 0.0;  // time the condition held (per-duration rules); 0 when not timed
  double points = 0.0;   // signed contribution to the score
};

// One task as it ran (a repeated task appears once per cycle).
struct TaskSpan {
  std::string name, title;
  double start_s = 0.0, end_s = 0.0;  // scenario time
  bool completed = false;             // its done-condition held (false: the run ended inside it)
  int cycle = 0;                      // 0-based repeat count
};

// A named place of the world seen from above: centre (x, y) and size along x and y, m.
struct PlaceRect {
  std::string kind;  // pile | zone
  std::string name;
  double x = 0.0, y = 0.0, size_x = 0.0, size_y = 0.0;
};

// A content file the run read, and the FNV-1a 64 hash of its bytes.
struct SourceFile {
  std::string path;  // relative to the scenario's folder
  std::uint64_t hash = 0;
};

// A per-signal drift line of a replay (largest deviation from the recording and when).
struct SignalDrift {
  std::string name, unit;  // unit of max_deviation (display unit)
  double max_deviation = 0.0;
  double max_at_s = kUnset;    // time of the largest deviation (unset when none)
  double first_at_s = kUnset;  // first time the value differed at all (unset: never)
};

struct RunReport {
  // Provenance.
  std::string scenario_name, scenario_file, machine_name, machine_file, driver;
  std::string version;  // program version (project version, git describe)
  std::string build;    // arithmetic of the build: instruction set, compiler
  std::vector<SourceFile> sources;
  std::uint64_t seed = 0;

  // Outcome.
  std::string outcome;            // success | breakdown | time_limit | goal_missed (or a replay's own word)
  std::string breakdown;          // its name; empty = null in JSON
  std::string breakdown_message;  // what the HUD showed
  double score = kUnset, pass_mark = kUnset;
  bool passed = false;
  std::vector<ScoreLine> score_lines;
  std::vector<TaskSpan> timeline;
  int tasks_completed = 0, cycles = 0;

  // Sand balance, kg (delivered + spilled + in bucket + in field + in flight = initial, in whole grams).
  double sand_delivered_kg = kUnset, sand_spilled_kg = kUnset, sand_in_bucket_kg = kUnset,
         sand_in_field_kg = kUnset, sand_initial_kg = kUnset;
  double sand_in_flight_kg = kUnset;  // particles neither in the bucket nor at rest in the field yet

  // Run figures.
  double sim_time_s = kUnset, wall_time_s = kUnset, real_time_factor = kUnset;
  double fuel_used_pct = kUnset, max_roll_deg = kUnset;
  double h = kUnset;  // s, physics step
  std::uint64_t state_hash = 0;

  // Every step's compute time (ns) and its statistics (fill_step_statistics() computes them from
  // the samples the way engine::duration_stats does, or copy them from the engine's TimingSummary).
  std::vector<std::int64_t> step_time_ns;
  double step_min_us = kUnset, step_median_us = kUnset, step_p99_us = kUnset, step_max_us = kUnset;
  std::int64_t overruns = 0;

  // Every signal at the HUD rate: names, display units ("rpm", "1" for none), the SI value of one
  // display unit (dsl::SensorDesc::unit_factor; 1 for SI signals) and of the unit's zero
  // (unit_offset: 273.15 K for degC, else 0): display = (SI - offset) / factor.
  std::vector<std::string> signal_names, signal_units;
  std::vector<double> signal_factors, signal_offsets;
  std::vector<double> times;   // s, one per row
  std::vector<double> values;  // SI, rows x signals, row-major

  std::vector<PlaceRect> places;

  // Replay only: what the replay found before and after running (empty for a run).
  std::vector<std::string> replay_notes;  // provenance differences, in words
  std::vector<SignalDrift> drift;
};

// Fills step_min/median/p99/max_us and overruns from step_time_ns and h (nearest-rank p99, as
// engine::duration_stats).
void fill_step_statistics(RunReport& r);

// Writes every file of the report into `dir` (created when missing). Throws std::runtime_error
// naming the file that could not be written. Returns the paths written, in order.
std::vector<std::string> write_report(const RunReport& r, const std::string& dir);

// The parts, for tests and other programs.
std::string summary_json(const RunReport& r);
std::string signals_csv(const RunReport& r);
struct Png {
  std::string file;   // e.g. "path.png"
  std::string title;  // caption in the page
  std::vector<unsigned char> bytes;
};
std::vector<Png> render_plots(const RunReport& r);  // in the order listed above
std::string report_html(const RunReport& r, const std::vector<Png>& plots);

}  // namespace hudsim::report
