#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "tools/batch/batch_backend.h"

namespace hudsim::tools::batch {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// Runs a command; its standard output and exit status.
int capture(const std::string& command, std::string& out) {
  out.clear();
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool terminal_state(const std::string& s) {
  static const std::set<std::string> done = {"COMPLETED", "FAILED",    "CANCELLED", "TIMEOUT",  "NODE_FAIL",
                                             "PREEMPTED", "BOOT_FAIL", "DEADLINE",  "OUT_OF_MEMORY", "SPECIAL_EXIT"};
  return done.count(s) > 0;
}

// Slurm's --time: minutes, rounded up.
std::string slurm_minutes(double seconds) { return std::to_string(static_cast<long>(std::ceil(seconds / 60.0))); }

}  // namespace

int run_slurm(BackendContext& c, const SlurmOptions& o) {
  if (c.pending.empty()) return 0;
  const fs::path dir = fs::path(c.out) / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  // One line per task: the run's id and its command line (shell-quoted).
  {
    std::ofstream tasks(dir / "tasks.txt");
    for (const PlannedRun* run : c.pending) {
      const fs::path run_dir = fs::path(c.out) / "runs" / run->id;
      fs::remove_all(run_dir, ec);
      fs::create_directories(run_dir, ec);
      c.gather.forget(run->id);
      std::string line = run->id + " " + shell_quote(c.program);
      for (const auto& a : run_arguments(c.plan, *run, run_dir.string(), c.results, c.key)) line += " " + shell_quote(a);
      tasks << line << "\n";
    }
    if (!tasks) {
      fmt::print(stderr, "hudsim batch: error: cannot write {}\n", (dir / "tasks.txt").string());
      return 2;
    }
  }
  const std::string partition = !o.partition.empty() ? o.partition : c.plan.slurm.partition;
  const int cpus = o.cpus > 0 ? o.cpus : c.plan.slurm.cpus;
  const std::string mem = !o.mem.empty() ? o.mem : c.plan.slurm.mem;
  std::string time = o.time;
  if (time.empty() && c.plan.slurm.time > 0) time = slurm_minutes(c.plan.slurm.time);
  if (time.empty() && c.plan.timeout > 0) time = slurm_minutes(c.plan.timeout + 60.0);
  const fs::path script = dir / "job.sh";
  {
    std::ofstream s(script);
    s << "#!/bin/bash\n"
      << "#SBATCH --job-name=hudsim-batch\n"
      << fmt::format("#SBATCH --array=0-{}\n", c.pending.size() - 1)
      << "#SBATCH --output=" << (dir / "task-%a.out").string() << "\n"
      << fmt::format("#SBATCH --cpus-per-task={}\n", cpus);
    if (!partition.empty()) s << "#SBATCH --partition=" << partition << "\n";
    if (!time.empty()) s << "#SBATCH --time=" << time << "\n";
    if (!mem.empty()) s << "#SBATCH --mem=" << mem << "\n";
    s << "# One task per run of " << shell_quote(c.plan.name) << ": line SLURM_ARRAY_TASK_ID + 1 of tasks.txt.\n"
      << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shell_quote((dir / "tasks.txt").string()) << ")\n"
      << "id=${line%% *}\n"
      << "run=" << shell_quote((fs::path(c.out) / "runs").string()) << "/$id\n";
    if (c.plan.timeout > 0)
      s << fmt::format("eval \"timeout -s KILL {} ${{line#* }}\" > \"$run/log.txt\" 2>&1\n", c.plan.timeout);
    else
      s << "eval \"${line#* }\" > \"$run/log.txt\" 2>&1\n";
    s << "code=$?\n"
      << "echo $code > \"$run/exit_code.tmp\" && mv \"$run/exit_code.tmp\" \"$run/exit_code\"\n"
      << "exit 0\n";
    if (!s) {
      fmt::print(stderr, "hudsim batch: error: cannot write {}\n", script.string());
      return 2;
    }
  }
  std::string out;
  if (capture("sbatch --parsable " + shell_quote(script.string()), out) != 0) {
    fmt::print(stderr, "hudsim batch: error: sbatch failed: {}", out.empty() ? "no output\n" : out);
    return 2;
  }
  const std::string job = out.substr(0, out.find_first_of(";\n"));
  fmt::print(stderr, "hudsim batch: submitted job array {} ({} tasks, {})\n", job, c.pending.size(), script.string());
  const auto began = Clock::now();
  std::map<std::string, std::string> state;  // task index -> last state seen
  std::set<size_t> gathered;
  int failures = 0;
  while (true) {
    // Gather every task whose exit code appeared.
    for (size_t i = 0; i < c.pending.size(); ++i) {
      if (gathered.count(i)) continue;
      const PlannedRun& run = *c.pending[i];
      std::ifstream f(fs::path(c.out) / "runs" / run.id / "exit_code");
      int code = 0;
      if (!(f >> code)) continue;
      gathered.insert(i);
      RunEnd end{RunEnd::How::kExited, code, {}};
      if (c.plan.timeout > 0 && code == 137) end = {RunEnd::How::kTimeout, 9, {}};
      else if (code > 128) end = {RunEnd::How::kSignalled, code - 128, {}};
      const std::string account = c.gather.finished(run, end);
      if (end.how != RunEnd::How::kExited || (code != 0 && code != 1)) {
        if (c.progress) std::fputs("\r\033[K", stderr);
        fmt::print(stderr, "hudsim batch: {}\n", account);
      }
    }
    if (gathered.size() == c.pending.size()) break;
    const int rc = capture(fmt::format("squeue -h -r --states=all -j {} -o '%i %T'", job), out);
    if (rc != 0) {
      if (++failures >= 20) {
        fmt::print(stderr, "hudsim batch: error: squeue keeps failing: {}", out);
        return 2;
      }
    } else {
      failures = 0;
      int active = 0;
      std::istringstream lines(out);
      std::string id, st;
      while (lines >> id >> st) {
        const auto us = id.find('_');
        state[us == std::string::npos ? id : id.substr(us + 1)] = st;
        active += !terminal_state(st);
      }
      int running = 0;
      for (const auto& [k, s] : state) running += s == "RUNNING";
      if (c.progress) {
        const int failed = c.gather.count("failed") + c.gather.count("timeout") + c.gather.count("bad_input");
        std::fputs(progress_line(c.gather.gathered(), static_cast<int>(c.plan.runs.size()), running, failed,
                                 std::chrono::duration<double>(Clock::now() - began).count())
                       .c_str(),
                   stderr);
        std::fflush(stderr);
      }
      // The job is over (or gone from squeue) but some tasks wrote no exit code: they never ran.
      if (active == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a file written just now
        bool late = false;
        for (size_t i = 0; i < c.pending.size(); ++i)
          late = late || (!gathered.count(i) && fs::exists(fs::path(c.out) / "runs" / c.pending[i]->id / "exit_code"));
        if (late) continue;
        for (size_t i = 0; i < c.pending.size(); ++i) {
          if (gathered.count(i)) continue;
          const auto it = state.find(std::to_string(i));
          const std::string why = it == state.end() ? "the task is not known to squeue" : "the Slurm task ended " + it->second;
          const std::string account = c.gather.finished(*c.pending[i], {RunEnd::How::kNotRun, 0, why});
          fmt::print(stderr, "\nhudsim batch: {}\n", account);
          gathered.insert(i);
        }
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_s));
  }
  if (c.progress) std::fputs("\n", stderr);
  fmt::print(stderr, "hudsim batch: job array {} ended after {:.1f} s\n", job,
             std::chrono::duration<double>(Clock::now() - began).count());
  return 0;
}

}  // namespace hudsim::tools::batch
