// The backends of `hudsim batch`: each runs the pending runs of a plan as processes of
// `hudsim run` and hands every ended run to the Gatherer as soon as it ends.
//   local  a pool of `jobs` child processes of this program (fork + exec of /proc/self/exe), each in
//          its own process group with its output in DIR/runs/<id>/log.txt; a run past the
//          timeout is killed (SIGKILL to its group); one progress bar on a terminal
//   slurm  one job array (sbatch --array=0-(N-1), one task per run) from DIR/slurm/job.sh, whose
//          tasks read their command lines from DIR/slurm/tasks.txt; followed with
//          `squeue --states=all` (sacct needs slurmdbd); each task writes its exit code to
//          DIR/runs/<id>/exit_code, which is gathered as it appears
#pragma once

#include <string>
#include <vector>

#include "tools/batch/batch_gather.h"
#include "tools/batch/batch_plan.h"

namespace hudsim::tools::batch {

struct BackendContext {
  const Plan& plan;
  std::vector<const PlannedRun*> pending;  // the runs to make, in plan order
  Gatherer& gather;
  std::string program;   // this program's path (/proc/self/exe resolved)
  std::string results;   // the results database the runs store into
  std::string key;       // the batch's key in it
  std::string out;       // DIR
  bool progress = false; // a progress bar on stderr
};

// Returns 0, 2 when the backend could not run at all (said on stderr), 130 when interrupted.
int run_local(BackendContext& c, int jobs);

struct SlurmOptions {
  std::string partition, time, mem;  // flags (override the batch file's slurm block)
  int cpus = 0;
  double poll_s = 0.5;
};
int run_slurm(BackendContext& c, const SlurmOptions& o);

// The progress line of a batch: bar, runs gathered / total, running, failed, elapsed.
std::string progress_line(int gathered, int total, int running, int failed, double elapsed_s);

}  // namespace hudsim::tools::batch
