// The results database: every finished run (`hudsim run`, `hudsim batch`, later `hudsim play`) is
// one row of an SQLite file, with its score parts as rows of a child table.
//
//   runs        one row per run: trainee, scenario, machine, start time (UTC, ISO 8601), outcome,
//               breakdown, score, passed, sand delivered, fuel used, max roll, duration, recording,
//               state hash, seed, driver, and for batch runs the batch's name, the run's key in it
//               and the swept values; status is 'completed' for a run that ended and reported, or
//               what a batch saw of a run that did not ('failed', 'timeout', 'bad_input')
//   score_parts the score breakdown of a run (initial, penalties, bonuses, metrics) in order
//
// A run is written in one transaction, so a process killed at any moment leaves either the whole
// row (with its parts) or nothing. The file is opened in WAL mode with a busy timeout, so the
// processes of a batch may write to one file at once and readers never block writers.
//
// Errors (a file that is not a database, a database of another program, a full disk, a lock held
// longer than the timeout) are thrown as ResultsError with the path and SQLite's words; callers
// say so and exit 2 (reading) or keep the run's summary.json and say the row is missing (writing).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;

namespace hudsim::report {
struct RunReport;
}

namespace hudsim::results {

class ResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScorePart {
  std::string name, kind, detail;  // kind: initial | penalty | bonus | metric
  int count = 0;
  double seconds = 0.0;
  double points = 0.0;
};

// One run. Numbers that were not measured are NaN (NULL in the database).
struct RunRecord {
  std::int64_t id = 0;  // assigned by add()
  std::string trainee, scenario, scenario_file, machine, driver;
  std::string started_at;  // UTC, "2026-12-17T19:15:13Z"
  std::string status = "completed";
  std::string outcome, breakdown;
  double score = 0.0;
  bool passed = false;
  double sand_delivered_kg = 0.0, fuel_used_pct = 0.0, max_roll_deg = 0.0, duration_s = 0.0, wall_time_s = 0.0;
  std::string recording, report;  // paths as given to the run (may be empty)
  std::string state_hash;         // "0x0123456789abcdef"
  std::int64_t seed = 0;
  std::string batch, run_key, params;  // batch runs: the batch's name, the run's id in it, "path=value; ..."
  int exit_code = 0;
  std::vector<ScorePart> parts;
};

// The record of a reported run (score parts from the report's score lines).
RunRecord record_from_report(const report::RunReport& r);

// The current time as "YYYY-MM-DDTHH:MM:SSZ" (UTC).
std::string utc_now();

// Where runs are stored when no --results is given: $HUDSIM_RESULTS, else
// $XDG_DATA_HOME/hudsim/results.db, else ~/.local/share/hudsim/results.db (empty when none is known).
std::string default_results_path();

class ResultsDb {
 public:
  enum class Mode { kReadOnly, kReadWrite };
  // Opens (kReadWrite: creates, with its folder) the database and checks that it is one of ours.
  // Throws ResultsError.
  ResultsDb(const std::string& path, Mode mode);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  // Stores a run and its parts in one transaction; returns its id. Throws ResultsError.
  std::int64_t add(const RunRecord& run);
  // Removes the rows of a batch run that did not complete (before it is run again).
  void remove_incomplete(const std::string& batch, const std::string& run_key);

  // Runs in the order they were stored (ids ascending), with their parts.
  std::vector<RunRecord> runs_of_trainee(const std::string& trainee) const;
  std::vector<RunRecord> runs_of_batch(const std::string& batch) const;
  std::vector<std::string> trainees() const;

  const std::string& path() const { return path_; }

 private:
  std::vector<RunRecord> select(const char* where, const std::string& value) const;
  void exec(const char* sql) const;
  [[noreturn]] void fail(const std::string& what) const;
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace hudsim::results
