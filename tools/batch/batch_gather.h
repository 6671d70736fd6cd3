// Gathering a batch's runs as they end: a run that stored its result (in the results database,
// itself) is completed; a run that crashed, exited with 2 or 3, or was killed at its timeout is
// stored by the batch as failed / timeout with what it said. After each run DIR/results.csv is
// written again (to a temporary file, then renamed), so whatever was gathered is on disk.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tools/batch/batch_plan.h"
#include "tools/results/results_db.h"

namespace hudsim::tools::batch {

// How a run's process ended, as the backend saw it.
struct RunEnd {
  enum class How { kExited, kSignalled, kTimeout, kNotRun } how = How::kExited;
  int code = 0;         // exit code or signal
  std::string detail;   // kNotRun: why (e.g. the Slurm task's state)
};

class Gatherer {
 public:
  // key: the batch's key in the database (its output folder, absolute).
  Gatherer(const Plan& plan, std::string out_dir, std::string key, results::ResultsDb& db);

  // The runs that have a completed result already (--resume skips them).
  bool completed(const std::string& id) const { return done_.count(id) && done_.at(id).status == "completed"; }
  // Forgets an earlier failure of a run before it runs again.
  void forget(const std::string& id);
  // A run ended: reads its row, or stores the failure. Returns a one-line account of the run.
  std::string finished(const PlannedRun& run, const RunEnd& end);
  int count(const std::string& status) const;
  int passed() const;
  int gathered() const { return static_cast<int>(done_.size()); }

  void write_csv() const;
  const std::map<std::string, results::RunRecord>& records() const { return done_; }
  const Plan& plan() const { return plan_; }
  const std::string& out_dir() const { return out_; }

 private:
  void reload();
  const Plan& plan_;
  std::string out_, key_;
  results::ResultsDb& db_;
  std::map<std::string, results::RunRecord> done_;  // by run id: the latest row
};

// The first line of a run's log that says "error" (or its last line), for messages.
std::string log_message(const std::string& log_path);

}  // namespace hudsim::tools::batch
