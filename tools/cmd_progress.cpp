// `hudsim progress --trainee NAME [--plot FILE] [--results FILE]`: a trainee's attempts from the
// results database as a table, and the score over attempts as a plot (tools/results/).
#include <fmt/format.h>

#include <fstream>
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/results/results_db.h"
#include "tools/results/results_progress.h"

namespace {

struct ProgressOptions {
  std::string trainee, plot, results;
};

int run_progress(const ProgressOptions& o) {
  const std::string path = o.results.empty() ? hudsim::results::default_results_path() : o.results;
  std::vector<hudsim::results::RunRecord> runs;
  try {
    hudsim::results::ResultsDb db(path, hudsim::results::ResultsDb::Mode::kReadOnly);
    runs = db.runs_of_trainee(o.trainee);
    if (runs.empty()) {
      const auto names = db.trainees();
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      fmt::print(stderr, "hudsim progress: no attempts of '{}' in {}{}\n", o.trainee, path,
                 names.empty() ? "" : fmt::format(" (its trainees: {})", list));
      return 1;
    }
  } catch (const hudsim::results::ResultsError& e) {
    fmt::print(stderr, "hudsim progress: error: {}\n", e.what());
    return 2;
  }
  fmt::print("{} attempts of {} ({})\n{}", runs.size(), o.trainee, path, hudsim::results::progress_table(runs));
  if (!o.plot.empty()) {
    const auto png = hudsim::results::progress_plot_png(o.trainee, runs);
    std::ofstream f(o.plot, std::ios::binary);
    f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!f) {
      fmt::print(stderr, "hudsim progress: error: {}: cannot write the plot\n", o.plot);
      return 2;
    }
    fmt::print("plot written to {}\n", o.plot);
  }
  return 0;
}

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("progress", "A trainee's attempts from the results database, and the score over attempts");
  auto o = std::make_shared<ProgressOptions>();
  sub->add_option("--trainee", o->trainee, "The trainee")->required();
  sub->add_option("--plot", o->plot, "Write the score over attempts as a PNG to this file");
  sub->add_option("--results", o->results, "The results database (default: $HUDSIM_RESULTS or ~/.local/share/hudsim/results.db)");
  return [sub, o]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    return run_progress(*o);
  };
});

}  // namespace
