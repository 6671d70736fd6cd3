#include "tools/report/run_report.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "tools/report/report_json.h"
#include "tools/report/report_plot.h"

namespace hudsim::report {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- signals, as the report reads them
namespace {

// The signal table of a report, robust to ragged input (short unit lists, short value arrays).
struct Signals {
  const RunReport& r;
  std::size_t n = 0, rows = 0;
  explicit Signals(const RunReport& report) : r(report) {
    n = r.signal_names.size();
    rows = n == 0 ? 0 : std::min(r.times.size(), r.values.size() / n);
  }
  int find(std::string_view name) const {
    for (std::size_t i = 0; i < n; ++i)
      if (r.signal_names[i] == name) return static_cast<int>(i);
    return -1;
  }
  std::string unit(std::size_t c) const {
    return c < r.signal_units.size() && !r.signal_units[c].empty() ? r.signal_units[c] : "1";
  }
  double factor(std::size_t c) const {
    const double f = c < r.signal_factors.size() ? r.signal_factors[c] : 1.0;
    return std::isfinite(f) && f != 0.0 ? f : 1.0;
  }
  double offset(std::size_t c) const {
    const double o = c < r.signal_offsets.size() ? r.signal_offsets[c] : 0.0;
    return std::isfinite(o) ? o : 0.0;
  }
  double display(std::size_t row, std::size_t c) const { return (r.values[row * n + c] - offset(c)) / factor(c); }
  std::vector<double> column(std::size_t c) const {
    std::vector<double> v(rows);
    for (std::size_t i = 0; i < rows; ++i) v[i] = display(i, c);
    return v;
  }
  std::vector<double> t() const { return {r.times.begin(), r.times.begin() + static_cast<std::ptrdiff_t>(rows)}; }
  // "bucket.mass [kg]" (no brackets for a unitless signal).
  std::string label(std::size_t c) const {
    const std::string u = unit(c);
    return u == "1" ? r.signal_names[c] : fmt::format("{} [{}]", r.signal_names[c], u);
  }
};

std::string missing_sentence(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += fmt::format("{}'{}'", i == 0 ? "" : i + 1 == names.size() ? " and " : ", ", names[i]);
  return fmt::format("no signal {} in this run", list);
}

void write_file(const fs::path& path, std::string_view bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write: {}", path.string(), std::strerror(errno)));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw std::runtime_error(fmt::format("{}: write error", path.string()));
}

std::string hex64(std::uint64_t v) { return fmt::format("0x{:016x}", v); }

}  // namespace

void fill_step_statistics(RunReport& r) {
  r.overruns = 0;
  if (r.step_time_ns.empty()) {
    r.step_min_us = r.step_median_us = r.step_p99_us = r.step_max_us = kUnset;
    return;
  }
  std::vector<std::int64_t> s = r.step_time_ns;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  r.step_min_us = static_cast<double>(s.front()) / 1e3;
  r.step_max_us = static_cast<double>(s.back()) / 1e3;
  r.step_median_us = static_cast<double>(n % 2 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) / 1e3;
  r.step_p99_us = static_cast<double>(s[std::max<std::size_t>(rank, 1) - 1]) / 1e3;
  if (std::isfinite(r.h)) {
    const auto h_ns = static_cast<std::int64_t>(std::llround(r.h * 1e9));
    r.overruns = static_cast<std::int64_t>(s.end() - std::upper_bound(s.begin(), s.end(), h_ns));
  }
}

// ---------------------------------------------------------------- summary.json
std::string summary_json(const RunReport& r) {
  JsonWriter j;
  j.begin_object();
  j.field("outcome", r.outcome);
  j.key("breakdown").string_or_null(r.breakdown);
  j.key("breakdown_message").string_or_null(r.breakdown_message);
  j.field("score", r.score);
  j.field("pass_mark", r.pass_mark);
  j.field("passed", r.passed);
  j.field("sand_delivered_kg", r.sand_delivered_kg);
  j.field("sand_spilled_kg", r.sand_spilled_kg);
  j.field("sand_in_bucket_kg", r.sand_in_bucket_kg);
  j.field("sand_in_field_kg", r.sand_in_field_kg);
  j.field("sand_in_flight_kg", r.sand_in_flight_kg);
  j.field("sand_initial_kg", r.sand_initial_kg);
  j.field("cycles", r.cycles);
  j.field("tasks_completed", r.tasks_completed);
  j.field("sim_time_s", r.sim_time_s);
  j.field("wall_time_s", r.wall_time_s);
  j.field("real_time_factor", r.real_time_factor);
  j.field("fuel_used_pct", r.fuel_used_pct);
  j.field("max_roll_deg", r.max_roll_deg);
  j.field("state_hash", hex64(r.state_hash));
  j.field("h_s", r.h);
  j.key("step_time_us").begin_object();
  j.field("min", r.step_min_us);
  j.field("median", r.step_median_us);
  j.field("p99", r.step_p99_us);
  j.field("max", r.step_max_us);
  j.field("overruns", r.overruns);
  j.field("steps", static_cast<std::int64_t>(r.step_time_ns.size()));
  j.end_object();

  j.key("score_breakdown").begin_array();
  for (const auto& s : r.score_lines) {
    j.begin_object();
    j.field("name", s.name).field("kind", s.kind).field("detail", s.detail);
    j.field("count", s.count).field("seconds", s.seconds).field("points", s.points);
    j.end_object();
  }
  j.end_array();
  j.key("timeline").begin_array();
  for (const auto& t : r.timeline) {
    j.begin_object();
    j.field("name", t.name).field("title", t.title).field("start_s", t.start_s).field("end_s", t.end_s);
    j.field("completed", t.completed).field("cycle", t.cycle);
    j.end_object();
  }
  j.end_array();

  j.key("provenance").begin_object();
  j.field("scenario", r.scenario_name).field("scenario_file", r.scenario_file);
  j.field("machine", r.machine_name).field("machine_file", r.machine_file);
  j.field("driver", r.driver).field("version", r.version).field("build", r.build);
  j.field("seed", r.seed);
  j.key("content_files").begin_array();
  for (const auto& f : r.sources) j.begin_object().field("path", f.path).field("hash", hex64(f.hash)).end_object();
  j.end_array();
  j.end_object();

  const Signals sig(r);
  j.key("signals").begin_object();
  j.field("rows", static_cast<std::int64_t>(sig.rows));
  j.key("columns").begin_array();
  for (std::size_t c = 0; c < sig.n; ++c) j.begin_object().field("name", r.signal_names[c]).field("unit", sig.unit(c)).end_object();
  j.end_array();
  j.end_object();

  if (!r.replay_notes.empty() || !r.drift.empty()) {
    j.key("replay").begin_object();
    j.key("notes").begin_array();
    for (const auto& n : r.replay_notes) j.value(n);
    j.end_array();
    j.key("drift").begin_array();
    for (const auto& d : r.drift) {
      j.begin_object().field("signal", d.name).field("unit", d.unit).field("max_deviation", d.max_deviation);
      j.field("max_at_s", d.max_at_s).field("first_at_s", d.first_at_s).end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_object();
  return j.text();
}

// ---------------------------------------------------------------- signals.csv
namespace {
void csv_field(std::string& out, std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) {
    out += s;
    return;
  }
  out += '"';
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}
void csv_number(std::string& out, double v) {
  if (std::isnan(v)) out += "nan";
  else if (std::isinf(v)) out += v > 0 ? "inf" : "-inf";
  else fmt::format_to(std::back_inserter(out), "{}", v);
}
}  // namespace

std::string signals_csv(const RunReport& r) {
  const Signals sig(r);
  std::string out;
  out.reserve(64 + sig.rows * (sig.n + 1) * 14);
  out += "t [s]";
  for (std::size_t c = 0; c < sig.n; ++c) {
    out += ',';
    csv_field(out, valid_utf8(fmt::format("{} [{}]", r.signal_names[c], sig.unit(c))));
  }
  out += '\n';
  for (std::size_t row = 0; row < sig.rows; ++row) {
    csv_number(out, r.times[row]);
    for (std::size_t c = 0; c < sig.n; ++c) {
      out += ',';
      csv_number(out, sig.display(row, c));
    }
    out += '\n';
  }
  return out;
}

// ---------------------------------------------------------------- plots
namespace {

plot::Panel time_panel(const Signals& sig, const std::string& name, const std::string& title, int colour) {
  plot::Panel p;
  p.title = title;
  p.x_label = "t [s]";
  const int c = sig.find(name);
  if (c < 0) {
    p.y_label = name;
    p.missing = missing_sentence({name});
    return p;
  }
  p.y_label = sig.label(static_cast<std::size_t>(c));
  if (sig.rows == 0) {
    p.missing = fmt::format("signal '{}' has no samples", name);
    return p;
  }
  p.series.push_back({name, sig.t(), sig.column(static_cast<std::size_t>(c)), plot::colour(colour), 2, false});
  return p;
}

Png make_png(std::string file, std::string title, const cv::Mat& image) {
  return {std::move(file), std::move(title), plot::encode_png(image)};
}

}  // namespace

std::vector<Png> render_plots(const RunReport& r) {
  const Signals sig(r);
  std::vector<Png> out;
  const std::string run = r.scenario_name.empty() ? std::string() : " - " + r.scenario_name;

  {  // Fig. 10a
    plot::Panel p = time_panel(sig, "bucket.mass", "Sand in the bucket", 1);
    p.y_from_zero = true;
    out.push_back(make_png("bucket_mass.png", "Bucket mass over time (paper Fig. 10a)",
                           plot::render("Bucket mass" + run, {p}, 1000, 420)));
  }
  {  // Fig. 10b
    plot::Panel hgt = time_panel(sig, "bucket.height", "Bucket height", 0);
    plot::Panel tilt = time_panel(sig, "bucket.tilt", "Bucket tilt", 3);
    out.push_back(make_png("bucket_height_tilt.png", "Bucket height and tilt over time (paper Fig. 10b)",
                           plot::render("Bucket height and tilt" + run, {hgt, tilt}, 1000, 680)));
  }
  {  // Fig. 9
    plot::Panel p;
    p.title = "Path of the tractor from above";
    p.equal_aspect = true;
    const int cx = sig.find("vehicle.x"), cy = sig.find("vehicle.y");
    p.x_label = cx >= 0 ? sig.label(static_cast<std::size_t>(cx)) : "vehicle.x";
    p.y_label = cy >= 0 ? sig.label(static_cast<std::size_t>(cy)) : "vehicle.y";
    std::vector<std::string> missing;
    if (cx < 0) missing.push_back("vehicle.x");
    if (cy < 0) missing.push_back("vehicle.y");
    if (!missing.empty()) {
      p.missing = missing_sentence(missing);
    } else if (sig.rows == 0) {
      p.missing = "the position signals have no samples";
    } else {
      std::vector<double> x = sig.column(static_cast<std::size_t>(cx)), y = sig.column(static_cast<std::size_t>(cy));
      // The places are in metres; convert when the position is shown in another unit.
      const double fx = sig.factor(static_cast<std::size_t>(cx)), fy = sig.factor(static_cast<std::size_t>(cy));
      for (const auto& pl : r.places) {
        const bool pile = pl.kind == "pile";
        p.rects.push_back({(pl.x - pl.size_x / 2) / fx, (pl.y - pl.size_y / 2) / fy, (pl.x + pl.size_x / 2) / fx,
                           (pl.y + pl.size_y / 2) / fy, pl.kind == pl.name || pl.kind.empty() ? pl.name : fmt::format("{} {}", pl.kind, pl.name),
                           pile ? cv::Scalar(60, 150, 210) : cv::Scalar(80, 170, 60)});
      }
      std::size_t first = 0, last = sig.rows;
      while (first < sig.rows && !(std::isfinite(x[first]) && std::isfinite(y[first]))) ++first;
      while (last > first && !(std::isfinite(x[last - 1]) && std::isfinite(y[last - 1]))) --last;
      if (first < last) {
        p.markers.push_back({x[first], y[first], "start", plot::colour(2)});
        p.markers.push_back({x[last - 1], y[last - 1], "end", plot::colour(3)});
      }
      p.series.push_back({"path", std::move(x), std::move(y), plot::colour(0), 2, false});
    }
    out.push_back(make_png("path.png", "Path from above with the pile and the dump zone (paper Fig. 9)",
                           plot::render("Tractor path" + run, {p}, 900, 760)));
  }
  {  // Fig. 11
    plot::Panel p;
    p.title = "Compute time of every step";
    p.log_y = true;
    const bool has_h = std::isfinite(r.h) && r.h > 0.0;
    p.x_label = has_h ? "t [s]" : "step";
    p.y_label = "step compute time [\xc2\xb5s]";
    if (r.step_time_ns.empty()) {
      p.missing = "no step times in this run";
    } else {
      plot::Series s{"step compute time", {}, {}, plot::colour(0), 1, true};
      s.x.resize(r.step_time_ns.size());
      s.y.resize(r.step_time_ns.size());
      for (std::size_t i = 0; i < r.step_time_ns.size(); ++i) {
        s.x[i] = has_h ? static_cast<double>(i + 1) * r.h : static_cast<double>(i);
        s.y[i] = static_cast<double>(r.step_time_ns[i]) * 1e-3;
      }
      p.series.push_back(std::move(s));
      if (std::isfinite(r.step_p99_us)) p.hlines.push_back({r.step_p99_us, fmt::format("p99 = {:.1f} \xc2\xb5s", r.step_p99_us), plot::colour(1)});
      if (has_h) p.hlines.push_back({r.h * 1e6, fmt::format("h = {:.4g} ms (real time)", r.h * 1e3), plot::colour(3)});
    }
    out.push_back(make_png("step_time.png", "Step compute time per step against h (paper Fig. 11)",
                           plot::render("Loop integration time" + run, {p}, 1000, 420)));
  }
  return out;
}

// ---------------------------------------------------------------- report.html
namespace {

std::string html(std::string_view raw) {
  const std::string s = valid_utf8(raw);
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') out += ' ';
        else out += c;
    }
  }
  return out;
}

std::string num(double v, const char* spec = "{:.4g}") {
  if (!std::isfinite(v)) return "&ndash;";
  return fmt::format(fmt::runtime(spec), v);
}

std::string base64(const std::vector<unsigned char>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = in[i] << 16;
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (in[i] << 16) | (in[i + 1] << 8);
    out += k[(v >> 18) & 63], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
  }
  return out;
}

struct OutcomeStyle {
  std::string words, colour;
};
OutcomeStyle outcome_style(const RunReport& r) {
  if (r.outcome == "success") return {"SUCCESS", "#1b8a2f"};
  if (r.outcome == "breakdown") return {r.breakdown.empty() ? "BREAKDOWN" : "BREAKDOWN: " + r.breakdown, "#c62828"};
  if (r.outcome == "time_limit") return {"TIME LIMIT REACHED", "#d35400"};
  if (r.outcome == "goal_missed") return {"GOAL MISSED", "#d35400"};
  if (r.outcome == "replay_identical") return {"REPLAY BIT-IDENTICAL", "#1b8a2f"};
  if (r.outcome == "replay_differs") return {"REPLAY DIFFERS", "#c62828"};
  std::string w = r.outcome.empty() ? "NO OUTCOME" : r.outcome;
  for (auto& c : w) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return {w, "#555555"};
}

// The task timeline as an inline SVG Gantt chart: one row per task, one bar per span.
std::string gantt_svg(const RunReport& r) {
  if (r.timeline.empty()) return {};
  std::vector<std::string> rows;
  for (const auto& t : r.timeline)
    if (std::find(rows.begin(), rows.end(), t.name) == rows.end()) rows.push_back(t.name);
  double t_end = std::isfinite(r.sim_time_s) ? r.sim_time_s : 0.0;
  for (const auto& t : r.timeline)
    if (std::isfinite(t.end_s)) t_end = std::max(t_end, t.end_s);
  if (t_end <= 0.0) t_end = 1.0;
  const int label_w = 190, plot_w = 720, row_h = 24, top = 8, axis_h = 28;
  const int height = top + static_cast<int>(rows.size()) * row_h + axis_h;
  std::string s = fmt::format(
      "<svg class=\"gantt\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n",
      label_w + plot_w + 20, height, label_w + plot_w + 20, height);
  const auto X = [&](double t) { return label_w + std::clamp(t / t_end, 0.0, 1.0) * plot_w; };
  double step = 1.0;
  for (double t : plot::nice_ticks(0.0, t_end, 8, &step)) {
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                     X(t), top, top + rows.size() * row_h, height - 10, fmt::format("{:g}", t));
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">t [s]</text>\n", label_w - 6, height - 10);
  for (std::size_t i = 0; i < rows.size(); ++i)
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", label_w - 6,
                     top + static_cast<int>(i) * row_h + 16, html(rows[i]));
  for (const auto& t : r.timeline) {
    const auto row = static_cast<int>(std::find(rows.begin(), rows.end(), t.name) - rows.begin());
    const double x0 = X(std::isfinite(t.start_s) ? t.start_s : 0.0), x1 = X(std::isfinite(t.end_s) ? t.end_s : t_end);
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"{}\" rx=\"3\" fill=\"{}\">"
                     "<title>{} (cycle {}): {:.2f} s to {:.2f} s{}</title></rect>\n",
                     x0, top + row * row_h + 4, std::max(1.0, x1 - x0), row_h - 8, t.completed ? "#2e7d32" : "#ef6c00",
                     html(t.title.empty() ? t.name : t.title), t.cycle + 1, t.start_s, t.end_s,
                     t.completed ? "" : ", not completed");
  }
  s += "</svg>\n";
  return s;
}

}  // namespace

std::string report_html(const RunReport& r, const std::vector<Png>& plots) {
  const OutcomeStyle o = outcome_style(r);
  std::string s;
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += fmt::format("<title>hudsim report: {}</title>\n", html(r.scenario_name.empty() ? "run" : r.scenario_name));
  s += R"(<style>
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 2em auto; max-width: 1040px; color: #222; }
h1 { font-size: 1.4em; margin-bottom: 0.2em; }
h2 { font-size: 1.15em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
.outcome { font-size: 2.6em; font-weight: bold; margin: 0.3em 0 0.1em 0; }
.score { font-size: 1.3em; }
.message { font-size: 1.1em; font-style: italic; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
tr.total td { font-weight: bold; }
th { background: #f2f2f2; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { color: #555; font-size: 0.9em; }
code { font-size: 0.92em; }
.pass { color: #1b8a2f; font-weight: bold; } .fail { color: #c62828; font-weight: bold; }
</style>
</head>
<body>
)";
  s += fmt::format("<h1>{}</h1>\n", html(r.scenario_name.empty() ? "hudsim run" : r.scenario_name));
  s += fmt::format("<div>{} &middot; driver: {}</div>\n", html(r.machine_name), html(r.driver));
  s += fmt::format("<div class=\"outcome\" style=\"color:{}\">{}</div>\n", o.colour, html(o.words));
  if (!r.breakdown_message.empty()) s += fmt::format("<div class=\"message\">{}</div>\n", html(r.breakdown_message));
  if (std::isfinite(r.score))
    s += fmt::format("<div class=\"score\">Score <b>{}</b>{} &mdash; <span class=\"{}\">{}</span></div>\n", num(r.score, "{:.1f}"),
                     std::isfinite(r.pass_mark) ? " (pass mark " + num(r.pass_mark, "{:.1f}") + ")" : "",
                     r.passed ? "pass" : "fail", r.passed ? "PASSED" : "NOT PASSED");

  s += "<h2>Run</h2>\n<table>\n";
  const auto row = [&](const std::string& k, const std::string& v) { s += fmt::format("<tr><th>{}</th><td class=\"n\">{}</td></tr>\n", k, v); };
  row("sand delivered", num(r.sand_delivered_kg, "{:.1f}") + " kg");
  row("sand spilled", num(r.sand_spilled_kg, "{:.1f}") + " kg");
  row("sand in the bucket", num(r.sand_in_bucket_kg, "{:.1f}") + " kg");
  row("sand in the field", num(r.sand_in_field_kg, "{:.1f}") + " kg");
  row("sand at the start", num(r.sand_initial_kg, "{:.1f}") + " kg");
  row("cycles", fmt::format("{}", r.cycles));
  row("tasks completed", fmt::format("{}", r.tasks_completed));
  row("simulated time", num(r.sim_time_s, "{:.2f}") + " s");
  row("wall time", num(r.wall_time_s, "{:.2f}") + " s");
  row("real-time factor", num(r.real_time_factor, "{:.1f}"));
  row("fuel used", num(r.fuel_used_pct, "{:.2f}") + " %");
  row("largest roll", num(r.max_roll_deg, "{:.1f}") + " deg");
  s += "</table>\n";

  s += "<h2>Score breakdown</h2>\n";
  if (r.score_lines.empty()) {
    s += "<p>No scoring in this run.</p>\n";
  } else {
    s += "<table>\n<tr><th>rule</th><th>kind</th><th>detail</th><th>count</th><th>time [s]</th><th>points</th></tr>\n";
    for (const auto& l : r.score_lines)
      s += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n",
                       html(l.name), html(l.kind), html(l.detail), l.count, num(l.seconds, "{:.1f}"), num(l.points, "{:+.1f}"));
    s += fmt::format("<tr class=\"total\"><td colspan=\"5\">score</td><td class=\"n\">{}</td></tr>\n</table>\n", num(r.score, "{:.1f}"));
  }

  s += "<h2>Task timeline</h2>\n";
  if (r.timeline.empty()) {
    s += "<p>No tasks ran.</p>\n";
  } else {
    s += gantt_svg(r);
    s += "<table>\n<tr><th>#</th><th>task</th><th>cycle</th><th>start [s]</th><th>end [s]</th><th>duration [s]</th><th>done</th></tr>\n";
    for (std::size_t i = 0; i < r.timeline.size(); ++i) {
      const auto& t = r.timeline[i];
      s += fmt::format("<tr><td class=\"n\">{}</td><td>{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td><td class=\"n\">{}</td>"
                       "<td class=\"n\">{}</td><td>{}</td></tr>\n",
                       i + 1, html(t.title.empty() ? t.name : t.title), t.cycle + 1, num(t.start_s, "{:.2f}"), num(t.end_s, "{:.2f}"),
                       num(t.end_s - t.start_s, "{:.2f}"), t.completed ? "yes" : "<span class=\"fail\">no</span>");
    }
    s += "</table>\n";
  }

  s += "<h2>Plots</h2>\n";
  for (const auto& p : plots)
    s += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0} ({2})</figcaption></figure>\n",
                     html(p.title), base64(p.bytes), html(p.file));

  s += "<h2>Step compute time</h2>\n<table>\n";
  row("steps", fmt::format("{}", r.step_time_ns.size()));
  row("h", num(r.h * 1e3, "{:.4g}") + " ms");
  row("min", num(r.step_min_us, "{:.1f}") + " &micro;s");
  row("median", num(r.step_median_us, "{:.1f}") + " &micro;s");
  row("p99", num(r.step_p99_us, "{:.1f}") + " &micro;s");
  row("max", num(r.step_max_us, "{:.1f}") + " &micro;s");
  row("overruns of h", fmt::format("{}", r.overruns));
  s += "</table>\n";

  if (!r.replay_notes.empty() || !r.drift.empty()) {
    s += "<h2>Replay</h2>\n";
    if (!r.replay_notes.empty()) {
      s += "<ul>\n";
      for (const auto& n : r.replay_notes) s += fmt::format("<li>{}</li>\n", html(n));
      s += "</ul>\n";
    }
    if (!r.drift.empty()) {
      s += "<table>\n<tr><th>signal</th><th>largest deviation</th><th>at [s]</th><th>first deviated at [s]</th></tr>\n";
      for (const auto& d : r.drift)
        s += fmt::format("<tr><td>{}</td><td class=\"n\">{} {}</td><td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n", html(d.name),
                         num(d.max_deviation, "{:.3g}"), html(d.unit == "1" ? "" : d.unit), num(d.max_at_s, "{:.3f}"),
                         num(d.first_at_s, "{:.3f}"));
      s += "</table>\n";
    }
  }

  s += "<h2>Provenance</h2>\n<table>\n";
  const auto text_row = [&](const std::string& k, const std::string& v) { s += fmt::format("<tr><th>{}</th><td><code>{}</code></td></tr>\n", k, html(v)); };
  text_row("scenario", r.scenario_file);
  text_row("machine", r.machine_file);
  text_row("driver", r.driver);
  text_row("program version", r.version);
  text_row("build", r.build);
  text_row("seed", fmt::format("{}", r.seed));
  text_row("state hash", hex64(r.state_hash));
  for (const auto& f : r.sources) text_row("content file", fmt::format("{}  {}", f.path, hex64(f.hash)));
  s += "</table>\n</body>\n</html>\n";
  return s;
}

// ---------------------------------------------------------------- write_report
std::vector<std::string> write_report(const RunReport& r, const std::string& dir) {
  const fs::path d(dir.empty() ? "." : dir);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec || !fs::is_directory(d)) throw std::runtime_error(fmt::format("{}: cannot create the report folder: {}", d.string(), ec.message()));
  std::vector<std::string> written;
  const auto put = [&](const std::string& name, std::string_view bytes) {
    write_file(d / name, bytes);
    written.push_back((d / name).string());
  };
  put("summary.json", summary_json(r));
  put("signals.csv", signals_csv(r));
  const std::vector<Png> plots = render_plots(r);
  for (const auto& p : plots) put(p.file, {reinterpret_cast<const char*>(p.bytes.data()), p.bytes.size()});
  put("report.html", report_html(r, plots));
  return written;
}

}  // namespace hudsim::report
