// hudsnap: renders a HUD layout to PNGs from a signals file, or previews it with a slider per signal.
//
//   hudsnap SCENARIO|LAYOUT.hud --signals FILE --out DIR [--size WxH] [--background IMAGE|sky|soil|transparent]
//   hudsnap SCENARIO|LAYOUT.hud --preview [--size WxH]
//
// Signals files hold one frame per row: `time` plus signal values in SI units (rad/s, m, kg,
// fraction). A CSV column may name its unit in brackets (`engine.speed [rpm]`); a JSON file is an
// array of flat objects ({"time": 0.5, "engine.speed": 150}). Names the layout does not read are
// errors reported as file:line:col. Exit codes: 0 success, 2 bad input.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/dsl.h"
#include "hud/hud.h"

namespace {

using namespace hudsim;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One frame of a signals file: its source line and values per layout slot.
struct Row {
  int line = 0;
  double time = 0.0;
  std::vector<double> values;
};

struct Column {
  int slot = -1;  // -1: time
  double factor = 1.0;
};

std::string trim(std::string s) {
  auto ws = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && ws(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && ws(s[i])) ++i;
  return s.substr(i);
}

std::string did_you_mean(const hud::HudModel& model, const std::string& name) {
  std::vector<std::string_view> names(model.signals().begin(), model.signals().end());
  names.push_back("time");
  std::string_view near = dsl::nearest(name, names);
  std::string msg;
  if (!near.empty()) msg = fmt::format("; did you mean '{}'?", near);
  std::string all;
  for (const auto& s : model.signals()) all += (all.empty() ? "" : ", ") + s;
  return msg + fmt::format(" (the layout reads: time, {})", all);
}

Column column_for(const hud::HudModel& model, std::string header, const std::string& where) {
  Column c;
  std::string unit;
  if (auto open = header.find('['); open != std::string::npos) {
    auto close = header.find(']', open);
    if (close == std::string::npos) throw BadInput(where + ": error: unclosed '[' in column header");
    unit = trim(header.substr(open + 1, close - open - 1));
    header = trim(header.substr(0, open));
  }
  if (header == "time") {
    c.slot = -1;
  } else {
    c.slot = model.slot(header);
    if (c.slot < 0)
      throw BadInput(fmt::format("{}: error: unknown signal '{}'{}", where, header, did_you_mean(model, header)));
  }
  if (!unit.empty()) {
    auto u = dsl::parse_unit(unit);
    if (!u) throw BadInput(fmt::format("{}: error: unknown unit '{}'", where, unit));
    c.factor = u->factor;
  }
  return c;
}

std::vector<Row> read_csv(const hud::HudModel& model, const std::string& path, const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<Column> cols;
  bool have_time = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::pair<std::string, int>> cells;  // text, column (1-based)
    std::size_t start = 0;
    while (true) {
      std::size_t comma = line.find(',', start);
      cells.emplace_back(line.substr(start, comma - start), static_cast<int>(start) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cols.empty()) {
      for (auto& [cell, col] : cells) {
        cols.push_back(column_for(model, trim(cell), fmt::format("{}:{}:{}", path, line_no, col)));
        if (cols.back().slot < 0) have_time = true;
      }
      if (!have_time) throw BadInput(fmt::format("{}:{}:1: error: the header has no 'time' column", path, line_no));
      continue;
    }
    if (cells.size() != cols.size())
      throw BadInput(fmt::format("{}:{}:1: error: {} values, the header has {} columns", path, line_no, cells.size(),
                                 cols.size()));
    Row r;
    r.line = line_no;
    r.values.assign(model.signals().size(), 0.0);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string cell = trim(cells[i].first);
      char* end = nullptr;
      double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v))
        throw BadInput(fmt::format("{}:{}:{}: error: '{}' is not a number", path, line_no, cells[i].second, cell));
      v *= cols[i].factor;
      if (cols[i].slot < 0) r.time = v;
      else r.values[static_cast<std::size_t>(cols[i].slot)] = v;
    }
    rows.push_back(std::move(r));
  }
  if (cols.empty()) throw BadInput(path + ":1:1: error: the signals file is empty");
  return rows;
}

// A small reader for the JSON this tool accepts: an array of flat objects of numbers.
struct Json {
  const std::string& s;
  const std::string& path;
  std::size_t i = 0;
  int line = 1;
  std::size_t line_start = 0;
  [[noreturn]] void fail(const std::string& what) {
    throw BadInput(fmt::format("{}:{}:{}: error: {}", path, line, i - line_start + 1, what));
  }
  std::string where() const { return fmt::format("{}:{}:{}", path, line, i - line_start + 1); }
  void ws() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) {
      if (s[i] == '\n') ++line, line_start = i + 1;
      ++i;
    }
  }
  void expect(char c) {
    ws();
    if (i >= s.size() || s[i] != c) fail(fmt::format("expected '{}'", c));
    ++i;
  }
  bool peek(char c) {
    ws();
    return i < s.size() && s[i] == c;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\' && i + 1 < s.size()) ++i;
      out += s[i++];
    }
    if (i >= s.size()) fail("unterminated string");
    ++i;
    return out;
  }
  double number() {
    ws();
    const char* b = s.c_str() + i;
    char* end = nullptr;
    double v = std::strtod(b, &end);
    if (end == b || !std::isfinite(v)) fail("expected a number");
    i += static_cast<std::size_t>(end - b);
    return v;
  }
};

std::vector<Row> read_json(const hud::HudModel& model, const std::string& path, const std::string& text) {
  Json j{text, path};
  std::vector<Row> rows;
  j.expect('[');
  if (j.peek(']')) return rows;
  while (true) {
    j.ws();
    Row r;
    r.line = j.line;
    r.values.assign(model.signals().size(), 0.0);
    bool have_time = false;
    j.expect('{');
    if (!j.peek('}'))
      while (true) {
        j.ws();
        std::string at = j.where();
        std::string key = j.string();
        j.expect(':');
        double v = j.number();
        Column c = column_for(model, key, at);
        v *= c.factor;
        if (c.slot < 0) r.time = v, have_time = true;
        else r.values[static_cast<std::size_t>(c.slot)] = v;
        if (j.peek(',')) {
          ++j.i;
          continue;
        }
        break;
      }
    j.expect('}');
    if (!have_time) throw BadInput(fmt::format("{}:{}: error: the frame has no \"time\"", path, r.line));
    rows.push_back(std::move(r));
    if (j.peek(',')) {
      ++j.i;
      continue;
    }
    break;
  }
  j.expect(']');
  return rows;
}

cv::Size parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw BadInput(fmt::format("--size: expected WxH between 16x16 and 8192x8192, got '{}'", s));
  return {w, h};
}

cv::Mat background(const std::string& spec, cv::Size size) {
  if (spec.empty()) return cv::Mat(size, CV_8UC3, cv::Scalar(58, 52, 48));
  if (spec == "sky" || spec == "soil") {
    cv::Mat m(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y) {
      double t = double(y) / std::max(1, size.height - 1);
      cv::Scalar c = spec == "sky" ? cv::Scalar(235 + 12 * t, 212 + 22 * t, 178 + 42 * t)
                                   : cv::Scalar(30 + 10 * t, 42 + 10 * t, 56 + 12 * t);
      m.row(y).setTo(c);
    }
    return m;
  }
  cv::Mat img = cv::imread(spec, cv::IMREAD_COLOR);
  if (img.empty()) throw BadInput(fmt::format("--background: cannot read image '{}'", spec));
  cv::resize(img, img, size, 0, 0, cv::INTER_AREA);
  return img;
}

bool load_layout(const std::string& path, dsl::HudLayout& layout) {
  dsl::Session session;
  dsl::ContentTree tree;
  int index = dsl::load_any(session, path, tree);
  bool ok = index >= 0 && !session.diags.has_errors();
  if (session.diags.error_count() + session.diags.warning_count() > 0)
    std::fputs(session.diags.render_text().c_str(), stderr);
  if (!ok) return false;
  if (tree.hud_file < 0) {
    std::fprintf(stderr, "%s: error: neither a scenario nor a hud layout (it has no HUD to draw)\n", path.c_str());
    return false;
  }
  layout = std::move(tree.hud);
  return true;
}

// The range a slider sweeps for a signal: that of the first gauge reading it.
std::pair<double, double> slider_range(const hud::HudModel& m, int slot) {
  for (std::size_t i = 0; i < m.gauge_count(); ++i) {
    const auto& g = m.layout().gauges[i];
    if (m.source_slot(i) != slot && m.condition_slot(i) != slot) continue;
    if (auto* d = std::get_if<dsl::AnalogDialDesc>(&g.body)) return {d->range.lo, d->range.hi};
    if (auto* d = std::get_if<dsl::BarDesc>(&g.body)) return {d->range.lo, d->range.hi};
    if (auto* d = std::get_if<dsl::ArcDesc>(&g.body)) return {d->range.lo, d->range.hi};
    if (auto* d = std::get_if<dsl::InclinometerDesc>(&g.body)) return {-d->range, d->range};
    if (auto* d = std::get_if<dsl::GearSignDesc>(&g.body); d && !d->gears.empty())
      return {d->gears.front().value, d->gears.back().value};
    if (std::get_if<dsl::DigitalDesc>(&g.body)) return {0.0, 1000.0};
  }
  return {0.0, 1.0};
}

int preview(const hud::HudModel& model, cv::Size size) {
  const std::string win = "hudsnap: " + model.layout().name;
  try {
    cv::namedWindow(win, cv::WINDOW_AUTOSIZE);
  } catch (const cv::Exception& e) {
    std::fprintf(stderr, "hudsnap: error: cannot open a window (no display?): %s\n", e.what());
    return 2;
  }
  const int steps = 1000;
  std::vector<int> pos(model.signals().size(), 0);
  std::vector<std::pair<double, double>> ranges;
  for (std::size_t s = 0; s < model.signals().size(); ++s) {
    ranges.push_back(slider_range(model, static_cast<int>(s)));
    double lo = ranges[s].first, hi = ranges[s].second;
    pos[s] = hi > lo ? static_cast<int>(std::lround(steps * (std::clamp(0.0, lo, hi) - lo) / (hi - lo))) : 0;
    cv::createTrackbar(model.signals()[s], win, &pos[s], steps);
  }
  hud::HudRenderer renderer(model);
  hud::NeedleFilter filter(model);
  std::vector<double> values(model.signals().size());
  cv::Mat bg = background("sky", size), frame;
  const double t0 = cv::getTickCount() / cv::getTickFrequency();
  double last = t0;
  while (true) {
    for (std::size_t s = 0; s < values.size(); ++s)
      values[s] = ranges[s].first + (ranges[s].second - ranges[s].first) * pos[s] / double(steps);
    double now = cv::getTickCount() / cv::getTickFrequency();
    filter.update(values, now - last);
    last = now;
    hud::FrameInput in;
    in.values = values;
    in.displayed = filter.displayed();
    in.time = now - t0;
    bg.copyTo(frame);
    hud::composite_over(renderer.render(in, size), frame, {0, 0, size.width, size.height});
    cv::imshow(win, frame);
    int key = cv::waitKey(30);
    if (key == 27 || key == 'q') break;
    if (cv::getWindowProperty(win, cv::WND_PROP_VISIBLE) < 1) break;
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"hudsnap: render a HUD layout to PNG frames from a signals file, or preview it"};
  std::string input, signals, out_dir, size_text = "1280x720", bg_spec;
  bool show_preview = false;
  app.add_option("SCENARIO", input, "a scenario (its HUD) or a .hud layout file")->required();
  app.add_option("--signals", signals, "CSV or JSON file: time plus signal values, one frame per row");
  app.add_option("--out", out_dir, "folder for the PNG frames");
  app.add_option("--size", size_text, "frame size WxH")->capture_default_str();
  app.add_option("--background", bg_spec, "image under the HUD, or sky, soil, transparent (default: plain)");
  app.add_flag("--preview", show_preview, "open a window with a slider per signal");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    cv::Size size = parse_size(size_text);
    dsl::HudLayout layout;
    if (!load_layout(input, layout)) return 2;
    hud::HudModel model(std::move(layout));
    if (show_preview) return preview(model, size);
    if (signals.empty() || out_dir.empty()) throw BadInput("give --signals FILE and --out DIR (or --preview)");
    std::ifstream f(signals, std::ios::binary);
    if (!f) throw BadInput(fmt::format("{}: error: cannot read the signals file", signals));
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::size_t first = text.find_first_not_of(" \t\r\n");
    std::vector<Row> rows = first != std::string::npos && text[first] == '[' ? read_json(model, signals, text)
                                                                             : read_csv(model, signals, text);
    std::filesystem::create_directories(out_dir);
    const bool transparent = bg_spec == "transparent";
    cv::Mat bg = transparent ? cv::Mat() : background(bg_spec, size);
    hud::HudRenderer renderer(model);
    cv::Rect area = hud::hud_area(model.layout().viewing, size);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      hud::FrameInput in;
      in.values = rows[k].values;
      in.time = rows[k].time;
      std::string name = (std::filesystem::path(out_dir) / fmt::format("frame_{:04d}.png", k)).string();
      bool ok;
      if (transparent) {
        ok = cv::imwrite(name, hud::unpremultiply(renderer.render(in, size)));
      } else {
        cv::Mat frame = bg.clone();
        hud::composite_over(renderer.render(in, area.size()), frame, area);
        ok = cv::imwrite(name, frame);
      }
      if (!ok) throw BadInput(fmt::format("cannot write '{}'", name));
    }
    std::printf("hudsnap: %zu frame%s written to %s\n", rows.size(), rows.size() == 1 ? "" : "s", out_dir.c_str());
    return 0;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hudsnap: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) { return run(argc, argv); }
