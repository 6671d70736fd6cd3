// A batch file (`hudsim 1 batch`): many runs of `hudsim run` as the product of its axes.
//   batch "Fuel sweep" {
//     scenarios = ["../scenarios/default.scenario"]     // globbed, relative to the batch file
//     drivers = ["autopilot"]                           // or controls files, globbed
//     seeds = [1, 2]
//     sweep scenario.fuel.start { values = [20 %, 30 %] }
//     sweep machine.vehicle.fuel.tank { from = 120 L  to = 180 L  count = 3 }
//     combine = product      // the sweeps: product (every combination) or zip (the i-th values together)
//     until = 20 s  timeout = 2 min  metric = score
//     slurm { partition = "debug"  cpus = 1  time = 10 min  mem = "1G" }
//   }
// The runs: scenarios x machines x drivers x seeds x (the sweeps, combined), in that order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsl/dsl_override.h"

namespace hudsim::dsl {

struct SweepDesc {
  ValueOverride target;       // the value path, resolved against the schema (value unset)
  std::vector<Expr> values;   // each checked against target.key's type (dimension, bounds)
};

struct SlurmDesc {
  std::string partition;  // empty: the cluster's default
  int cpus = 1;           // per run
  double time = 0.0;      // s per run (0: the batch's timeout, else the partition's limit)
  std::string mem;        // Slurm's syntax ("1G", "500M"); empty: the default
};

struct BatchDesc {
  std::string name;
  std::string source_file;
  std::vector<std::string> scenarios;  // files, globs expanded (sorted per pattern)
  std::vector<std::string> machines;   // empty: each scenario's own machine
  std::vector<std::string> drivers;    // "autopilot" or controls files
  std::vector<std::int64_t> seeds;     // empty: the machines' own seeds
  bool zip = false;                    // the sweeps zipped (equal lengths) instead of their product
  std::vector<SweepDesc> sweeps;
  double until = 0.0;    // s of simulated time per run (0: the scenario's limit)
  double timeout = 0.0;  // s of wall time per run (0: none)
  std::string metric = "score";  // the figure batch.html plots against each swept value
  std::string trainee = "batch";  // the runs' trainee in the results database
  SlurmDesc slurm;
};

}  // namespace hudsim::dsl
