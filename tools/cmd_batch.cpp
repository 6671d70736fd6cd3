// `hudsim batch FILE [--backend local|slurm] [--jobs N] [--out DIR] [--resume]`: the runs of a batch
// file (dsl/desc_batch.h) as processes of `hudsim run`, on this machine or as a Slurm job array
// (tools/batch/batch_backend.h). DIR gets runs/<id>/ (each run's report and log), results.db (the
// results database, unless --results names another), results.csv and batch.html.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "dsl/dsl.h"
#include "tools/batch/batch_backend.h"
#include "tools/batch/batch_page.h"
#include "tools/hudsim_commands.h"

namespace {

namespace fs = std::filesystem;
using namespace hudsim::tools::batch;

struct BatchOptions {
  std::string file, backend = "local", out = "hudsim-batch", results;
  int jobs = 0;
  bool resume = false;
  SlurmOptions slurm;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run_batch(const BatchOptions& o) {
  hudsim::dsl::Session session;
  hudsim::dsl::BatchDesc desc;
  if (!hudsim::dsl::load_batch(session, o.file, desc)) {
    fmt::print(stderr, "{}", session.diags.render_text());
    return 2;
  }
  const Plan plan = make_plan(desc);
  std::error_code ec;
  fs::create_directories(fs::path(o.out) / "runs", ec);
  if (ec) {
    fmt::print(stderr, "hudsim batch: error: cannot make {}: {}\n", o.out, ec.message());
    return 2;
  }
  const std::string out = fs::weakly_canonical(fs::absolute(o.out)).string();
  const fs::path plan_file = fs::path(out) / "plan.txt";
  if (fs::exists(plan_file) && slurp(plan_file) != plan.text()) {
    fmt::print(stderr, "hudsim batch: error: {} holds another batch (its plan.txt differs from {}'s runs){}\n", o.out, o.file,
               o.resume ? "" : "; give another --out");
    return 2;
  }
  const std::string results = o.results.empty() ? (fs::path(out) / "results.db").string() : o.results;
  std::unique_ptr<hudsim::results::ResultsDb> db;
  try {
    db = std::make_unique<hudsim::results::ResultsDb>(results, hudsim::results::ResultsDb::Mode::kReadWrite);
  } catch (const hudsim::results::ResultsError& e) {
    fmt::print(stderr, "hudsim batch: error: {}\n", e.what());
    return 2;
  }
  Gatherer gather(plan, out, out, *db);
  if (gather.gathered() > 0 && !o.resume) {
    fmt::print(stderr, "hudsim batch: error: {} already holds {} results of this batch: add --resume to run only the "
                       "missing ones, or give another --out\n", o.out, gather.gathered());
    return 2;
  }
  {
    std::ofstream f(plan_file, std::ios::binary);
    f << plan.text();
  }
  BackendContext c{plan, {}, gather, {}, results, out, out, isatty(STDERR_FILENO) != 0};
  for (const auto& run : plan.runs)
    if (!gather.completed(run.id)) c.pending.push_back(&run);
  c.program = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    fmt::print(stderr, "hudsim batch: error: cannot find this program (/proc/self/exe): {}\n", ec.message());
    return 2;
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (o.resume && c.pending.size() < plan.runs.size())
    fmt::print(stderr, "hudsim batch: {} of {} runs have results; running the other {}\n", plan.runs.size() - c.pending.size(),
               plan.runs.size(), c.pending.size());
  gather.write_csv();
  const auto began = std::chrono::steady_clock::now();
  const int rc = o.backend == "slurm" ? run_slurm(c, o.slurm) : run_local(c, jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  gather.write_csv();
  write_batch_page(gather);
  if (rc != 0) return rc;
  const int completed = gather.count("completed"), passed = gather.passed();
  const int failed = gather.count("failed") + gather.count("bad_input"), timeout = gather.count("timeout");
  fmt::print("hudsim batch: '{}': {} runs, {} completed ({} passed), {} failed, {} timed out, in {:.1f} s ({}); "
             "results in {} (results.csv, batch.html, {})\n",
             plan.name, plan.runs.size(), completed, passed, failed, timeout, wall,
             o.backend == "slurm" ? std::string("slurm") : fmt::format("{} jobs", jobs), o.out,
             o.results.empty() ? std::string("results.db") : results);
  return completed == static_cast<int>(plan.runs.size()) && passed == completed ? 0 : 1;
}

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("batch", "Run the runs of a batch file (scenarios x machines x drivers x seeds x sweeps) "
                                          "on this machine or on a Slurm cluster");
  auto o = std::make_shared<BatchOptions>();
  sub->add_option("FILE", o->file, "The batch file (hudsim 1 batch)")->required()->check(CLI::ExistingFile);
  sub->add_option("--backend", o->backend, "local (a pool of processes) or slurm (one job array)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  sub->add_option("--jobs,-j", o->jobs, "Runs at once on the local backend (default: the CPUs)")->check(CLI::Range(1, 1024));
  sub->add_option("--out", o->out, "Folder of the batch's runs and results")->capture_default_str();
  sub->add_flag("--resume", o->resume, "Run only the runs without a completed result in --out");
  sub->add_option("--results", o->results, "The results database (default: DIR/results.db)");
  sub->add_option("--partition", o->slurm.partition, "Slurm partition (overrides the batch file)");
  sub->add_option("--cpus", o->slurm.cpus, "Slurm CPUs per run")->check(CLI::Range(1, 1024));
  sub->add_option("--time", o->slurm.time, "Slurm time limit per run (Slurm's syntax, e.g. 10 or 0:30:00)");
  sub->add_option("--mem", o->slurm.mem, "Slurm memory per run (Slurm's syntax, e.g. 1G)");
  return [sub, o]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run_batch(*o);
  };
});

}  // namespace
