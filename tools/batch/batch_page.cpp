#include "tools/batch/batch_page.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "tools/report/report_json.h"
#include "tools/report/report_plot.h"

namespace hudsim::tools::batch {

namespace fs = std::filesystem;

double metric_of(const results::RunRecord& r, const std::string& metric) {
  if (r.status != "completed") return NAN;
  if (metric == "sand_delivered_kg") return r.sand_delivered_kg;
  if (metric == "fuel_used_pct") return r.fuel_used_pct;
  if (metric == "max_roll_deg") return r.max_roll_deg;
  if (metric == "duration_s") return r.duration_s;
  return r.score;
}

namespace {

std::string html(const std::string& s) {
  std::string out;
  for (char c : report::valid_utf8(s)) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
std::string num(double v, const char* f = "{:.4g}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : ""; }

struct Point {
  double x, y;
  bool passed;
  std::string id;
};

// A scatter plot as inline SVG: x the swept value, y the metric; passed runs green, others red.
std::string scatter_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                        const std::vector<Point>& points) {
  const int w = 560, h = 320, l = 64, r = 16, t = 28, b = 48;
  std::string s = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' viewBox='0 0 {} {}'>", w, h, w, h);
  s += fmt::format("<text x='{}' y='18' text-anchor='middle' class='t'>{}</text>", w / 2, html(title));
  if (points.empty()) return s + fmt::format("<text x='{}' y='{}' text-anchor='middle'>no completed run yet</text></svg>", w / 2, h / 2);
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const auto& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  auto pad = [](double& lo, double& hi) {
    const double span = hi - lo;
    const double m = span > 0 ? 0.08 * span : std::max(1.0, std::fabs(lo) * 0.1);
    lo -= m;
    hi += m;
  };
  pad(x0, x1);
  pad(y0, y1);
  auto X = [&](double x) { return l + (x - x0) / (x1 - x0) * (w - l - r); };
  auto Y = [&](double y) { return h - b - (y - y0) / (y1 - y0) * (h - t - b); };
  s += fmt::format("<rect x='{}' y='{}' width='{}' height='{}' class='f'/>", l, t, w - l - r, h - t - b);
  for (double v : report::plot::nice_ticks(x0, x1, 6))
    if (v >= x0 && v <= x1)
      s += fmt::format("<line x1='{0:.1f}' y1='{1}' x2='{0:.1f}' y2='{2}' class='g'/><text x='{0:.1f}' y='{3}' text-anchor='middle'>{4}</text>",
                       X(v), t, h - b, h - b + 16, num(v));
  for (double v : report::plot::nice_ticks(y0, y1, 5))
    if (v >= y0 && v <= y1)
      s += fmt::format("<line x1='{0}' y1='{1:.1f}' x2='{2}' y2='{1:.1f}' class='g'/><text x='{3}' y='{4:.1f}' text-anchor='end'>{5}</text>",
                       l, Y(v), w - r, l - 6, Y(v) + 4, num(v));
  s += fmt::format("<text x='{}' y='{}' text-anchor='middle'>{}</text>", l + (w - l - r) / 2, h - 10, html(x_label));
  s += fmt::format("<text transform='translate(14 {}) rotate(-90)' text-anchor='middle'>{}</text>", t + (h - t - b) / 2, html(y_label));
  for (const auto& p : points)
    s += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='5' class='{}'><title>{}: {}</title></circle>", X(p.x), Y(p.y),
                     p.passed ? "p" : "n", p.id, num(p.y));
  return s + "</svg>";
}

}  // namespace

std::string batch_page(const Gatherer& g) {
  const Plan& plan = g.plan();
  const auto& recs = g.records();
  const int total = static_cast<int>(plan.runs.size());
  const int completed = g.count("completed"), passed = g.passed();
  const int failed = g.count("failed") + g.count("bad_input"), timeout = g.count("timeout");
  std::string s = "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" + html(plan.name) + "</title>\n<style>\n"
                  "body{font-family:sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse;font-size:13px}"
                  "th,td{border:1px solid #ccc;padding:3px 7px;text-align:left}th{background:#eee;cursor:pointer}"
                  "td.n{text-align:right}tr.completed.pass td:first-child{border-left:5px solid #2a2}"
                  "tr.completed.nopass td:first-child{border-left:5px solid #d80}tr.failed td:first-child,tr.bad_input td:first-child,"
                  "tr.timeout td:first-child{border-left:5px solid #d22}.counts span{margin-right:1.5em;font-weight:bold}"
                  "svg{margin:0.5em 1em 0 0;font-size:11px}svg .t{font-size:13px;font-weight:bold}svg .f{fill:none;stroke:#888}"
                  "svg .g{stroke:#ddd}svg .p{fill:#2a2}svg .n{fill:#d22}\n</style></head><body>\n";
  s += fmt::format("<h1>{}</h1>\n<p class='counts'><span>{} runs</span><span>{} completed</span><span>{} passed</span>"
                   "<span>{} not passed</span><span>{} failed</span><span>{} timed out</span><span>{} pending</span></p>\n",
                   html(plan.name), total, completed, passed, completed - passed, failed, timeout,
                   total - g.gathered());
  // The plots: the metric against each swept value.
  s += "<h2>" + html(plan.metric) + " against the swept values</h2>\n<div>";
  const size_t axes = plan.sweeps.empty() ? 1 : plan.sweeps.size();
  for (size_t a = 0; a < axes; ++a) {
    std::vector<Point> points;
    std::string x_label = "run";
    for (size_t i = 0; i < plan.runs.size(); ++i) {
      const auto& run = plan.runs[i];
      auto it = recs.find(run.id);
      if (it == recs.end()) continue;
      const double y = metric_of(it->second, plan.metric);
      if (!std::isfinite(y)) continue;
      double x = static_cast<double>(i);
      if (!plan.sweeps.empty()) {
        x = run.values[a].written;
        x_label = plan.sweeps[a] + (run.values[a].unit.empty() ? "" : " [" + run.values[a].unit + "]");
      }
      points.push_back({x, y, it->second.passed, run.id});
    }
    s += scatter_svg(plan.sweeps.empty() ? plan.metric + " of each run" : plan.metric + " against " + plan.sweeps[a], x_label,
                     plan.metric, points);
  }
  s += "</div>\n<h2>Runs</h2>\n<table id='runs'><thead><tr>";
  std::vector<std::string> heads = {"id", "scenario", "machine", "driver", "seed"};
  for (const auto& p : plan.sweeps) heads.push_back(p);
  for (const char* h : {"status", "outcome", "score", "passed", "sand [kg]", "fuel [%]", "max roll [deg]", "time [s]",
                        "wall [s]", "state hash", "report"})
    heads.emplace_back(h);
  for (size_t i = 0; i < heads.size(); ++i) s += fmt::format("<th onclick='sortBy({})'>{}</th>", i, html(heads[i]));
  s += "</tr></thead><tbody>\n";
  for (const auto& run : plan.runs) {
    auto it = recs.find(run.id);
    const results::RunRecord* r = it == recs.end() ? nullptr : &it->second;
    const std::string status = r ? r->status : "pending";
    s += fmt::format("<tr class='{} {}'><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class='n'>{}</td>", status,
                     r && r->passed ? "pass" : "nopass", run.id, html(fs::path(run.scenario).filename().string()),
                     html(run.machine.empty() ? "(the scenario's)" : fs::path(run.machine).filename().string()),
                     html(run.driver == "autopilot" ? run.driver : fs::path(run.driver).filename().string()),
                     run.seed >= 0 ? std::to_string(run.seed) : "");
    for (const auto& v : run.values) s += fmt::format("<td class='n' data-v='{}'>{}</td>", v.written, html(v.text));
    std::string outcome = r ? r->outcome : "";
    if (r && !r->breakdown.empty()) outcome += " (" + r->breakdown + ")";
    const std::string report = r && r->status == "completed" ? "runs/" + run.id + "/report.html" : "runs/" + run.id + "/log.txt";
    s += fmt::format("<td>{}</td><td>{}</td><td class='n'>{}</td><td>{}</td><td class='n'>{}</td><td class='n'>{}</td>"
                     "<td class='n'>{}</td><td class='n'>{}</td><td class='n'>{}</td><td>{}</td><td><a href='{}'>{}</a></td></tr>\n",
                     status, html(outcome), r ? num(r->score, "{:.2f}") : "", r && r->status == "completed" ? (r->passed ? "yes" : "no") : "",
                     r ? num(r->sand_delivered_kg, "{:.1f}") : "", r ? num(r->fuel_used_pct, "{:.3f}") : "",
                     r ? num(r->max_roll_deg, "{:.2f}") : "", r ? num(r->duration_s, "{:.2f}") : "",
                     r ? num(r->wall_time_s, "{:.2f}") : "", r ? html(r->state_hash) : "", report,
                     r && r->status == "completed" ? "report" : "log");
  }
  s += "</tbody></table>\n<script>\n"
       "var dir = {};\n"
       "function key(td) { var v = td.getAttribute('data-v'); if (v === null) v = td.textContent;"
       " var n = parseFloat(v); return isNaN(n) || !/^[-+0-9.eE]+$/.test(v.trim()) ? v : n; }\n"
       "function sortBy(c) {\n"
       "  var body = document.querySelector('#runs tbody'); var rows = Array.from(body.rows);\n"
       "  dir[c] = -(dir[c] || -1);\n"
       "  rows.sort(function (a, b) { var x = key(a.cells[c]), y = key(b.cells[c]);\n"
       "    if (typeof x !== typeof y) { x = String(x); y = String(y); }\n"
       "    return (x < y ? -1 : x > y ? 1 : 0) * dir[c]; });\n"
       "  rows.forEach(function (r) { body.appendChild(r); });\n"
       "}\n</script>\n</body></html>\n";
  return s;
}

bool write_batch_page(const Gatherer& g) {
  const fs::path path = fs::path(g.out_dir()) / "batch.html";
  const fs::path tmp = fs::path(g.out_dir()) / "batch.html.tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << batch_page(g);
    if (!f) {
      fmt::print(stderr, "hudsim batch: error: cannot write {}\n", tmp.string());
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fmt::print(stderr, "hudsim batch: error: cannot write {}: {}\n", path.string(), ec.message());
    return false;
  }
  return true;
}

}  // namespace hudsim::tools::batch
