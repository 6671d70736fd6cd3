// The runs of a batch file (dsl/desc_batch.h), in a fixed order, each with the `hudsim run`
// command line that makes it: scenarios x machines x drivers x seeds x (the sweeps, as a product
// or zipped). The same file gives the same plan, so `--resume` and the Slurm tasks find their runs
// by id (r0000, r0001, ...).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsl/dsl.h"

namespace hudsim::tools::batch {

struct SweptValue {
  std::string path;  // the value path
  std::string text;  // the value as language text ("30 %")
  double written = 0.0;  // the value in its unit as written (the plots' axis)
  std::string unit;
};

struct PlannedRun {
  std::string id;  // r0000, ...
  std::string scenario, machine, driver;  // machine empty: the scenario's own
  std::int64_t seed = -1;                 // -1: the machine's own
  std::vector<SweptValue> values;         // one per sweep, in the file's order
  std::string params() const;             // "path=value; ..." (the results database's params)
};

struct Plan {
  std::string name;                 // the batch's name
  std::vector<std::string> sweeps;  // the swept value paths
  std::vector<PlannedRun> runs;
  double until = 0.0, timeout = 0.0;
  std::string metric, trainee;
  dsl::SlurmDesc slurm;
  std::string text() const;  // one line per run (DIR/plan.txt: --resume checks the batch is the same)
};

Plan make_plan(const dsl::BatchDesc& batch);

// The arguments of `hudsim run` for one run (without the program), storing into `results` under
// the batch key `key`, the report into `report_dir`.
std::vector<std::string> run_arguments(const Plan& plan, const PlannedRun& run, const std::string& report_dir,
                                       const std::string& results, const std::string& key);

}  // namespace hudsim::tools::batch
