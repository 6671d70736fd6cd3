#include "tools/results/results_progress.h"

#include <cmath>
#include <fmt/format.h>

#include "tools/report/report_plot.h"

namespace hudsim::results {

namespace {
std::string number_or_dash(double v, const char* format) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "-";
}
}  // namespace

std::string progress_table(const std::vector<RunRecord>& runs) {
  std::string out = fmt::format("{:>3}  {:<20}  {:<24}  {:<22}  {:>7}  {:<6}  {:>9}  {:>7}  {:>8}  {:>8}\n", "#",
                                "started (UTC)", "scenario", "outcome", "score", "passed", "sand [kg]", "fuel [%]",
                                "roll [deg]", "time [s]");
  int n = 0;
  for (const RunRecord& r : runs) {
    std::string outcome = r.status == "completed" ? r.outcome : r.status;
    if (!r.breakdown.empty()) outcome += " (" + r.breakdown + ")";
    out += fmt::format("{:>3}  {:<20}  {:<24.24}  {:<22.22}  {:>7}  {:<6}  {:>9}  {:>7}  {:>8}  {:>8}\n", ++n,
                       r.started_at, r.scenario, outcome, number_or_dash(r.score, "{:.1f}"), r.passed ? "yes" : "no",
                       number_or_dash(r.sand_delivered_kg, "{:.1f}"), number_or_dash(r.fuel_used_pct, "{:.2f}"),
                       number_or_dash(r.max_roll_deg, "{:.1f}"), number_or_dash(r.duration_s, "{:.1f}"));
  }
  return out;
}

std::vector<unsigned char> progress_plot_png(const std::string& trainee, const std::vector<RunRecord>& runs) {
  report::plot::Panel score{"Score over attempts", "attempt", "score", false, false, true, {}, {}, {}, {}, {}};
  report::plot::Panel sand{"Sand delivered over attempts", "attempt", "sand [kg]", false, false, true, {}, {}, {}, {}, {}};
  report::plot::Series s{"score", {}, {}, report::plot::colour(0), 2, false};
  report::plot::Series d{"sand delivered", {}, {}, report::plot::colour(1), 2, false};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double x = static_cast<double>(i + 1);
    s.x.push_back(x);
    s.y.push_back(runs[i].score);
    d.x.push_back(x);
    d.y.push_back(runs[i].sand_delivered_kg);
    score.markers.push_back({x, runs[i].score, runs[i].passed ? "" : "x",
                             runs[i].passed ? report::plot::colour(2) : report::plot::colour(3)});
  }
  if (runs.empty()) {
    score.missing = "no attempts stored for this trainee";
    sand.missing = score.missing;
  }
  score.series.push_back(std::move(s));
  sand.series.push_back(std::move(d));
  const cv::Mat image = report::plot::render(fmt::format("Progress of {} ({} attempts)", trainee, runs.size()),
                                             {score, sand}, 1000, 700);
  return report::plot::encode_png(image);
}

}  // namespace hudsim::results
