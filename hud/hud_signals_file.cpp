// Signals files (CSV, JSON) -> frames of signal values.
#include "hud/hud_signals_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "dsl/dsl_diag.h"
#include "dsl/dsl_units.h"

namespace hudsim::hud {
namespace {



struct Column {
  int slot = -1;  // -1: time, -2: a known signal the layout does not draw (ignored)
  double factor = 1.0;
  double offset = 0.0;  // degC
};

constexpr int kIgnored = -2;

// What a reader needs besides the text: the signals it may ignore, and where its notes go.
struct Known {
  const std::vector<std::string>& names;
  std::vector<std::string>* notes;
  bool contains(const std::string& n) const { return std::find(names.begin(), names.end(), n) != names.end(); }
};

std::string trim(std::string s) {
  auto ws = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && ws(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && ws(s[i])) ++i;
  return s.substr(i);
}

std::string did_you_mean(const HudModel& model, const std::string& name, const std::vector<std::string>& known) {
  std::vector<std::string_view> names(model.signals().begin(), model.signals().end());
  names.insert(names.end(), known.begin(), known.end());
  names.push_back("time");
  std::string_view near = dsl::nearest(name, names);
  std::string msg;
  if (!near.empty()) msg = fmt::format("; did you mean '{}'?", near);
  std::string all;
  for (const auto& s : model.signals()) all += (all.empty() ? "" : ", ") + s;
  return msg + fmt::format(" (the layout reads: time, {})", all);
}

Column column_for(const HudModel& model, std::string header, const std::string& where, const Known& known) {
  Column c;
  std::string unit;
  if (auto open = header.find('['); open != std::string::npos) {
    auto close = header.find(']', open);
    if (close == std::string::npos) throw SignalsFileError(where + ": error: unclosed '[' in column header");
    unit = trim(header.substr(open + 1, close - open - 1));
    header = trim(header.substr(0, open));
  }
  if (header == "time") {
    c.slot = -1;
  } else {
    c.slot = model.slot(header);
    if (c.slot < 0 && known.contains(header)) {
      if (known.notes) known.notes->push_back(fmt::format("{}: note: '{}' is not drawn by this layout; ignored", where, header));
      c.slot = kIgnored;
    } else if (c.slot < 0) {
      throw SignalsFileError(fmt::format("{}: error: unknown signal '{}'{}", where, header, did_you_mean(model, header, known.names)));
    }
  }
  if (!unit.empty()) {
    auto u = dsl::parse_unit(unit);
    if (!u) throw SignalsFileError(fmt::format("{}: error: unknown unit '{}'", where, unit));
    c.factor = u->factor;
    c.offset = u->offset;
  }
  return c;
}

std::vector<SignalsRow> read_csv(const HudModel& model, const std::string& path, const std::string& text,
                                 const Known& known) {
  std::vector<SignalsRow> rows;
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
      std::string cell = line.substr(start, comma - start);
      std::size_t lead = cell.find_first_not_of(" \t");
      cells.emplace_back(cell, static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cols.empty()) {
      for (auto& [cell, col] : cells) {
        cols.push_back(column_for(model, trim(cell), fmt::format("{}:{}:{}", path, line_no, col), known));
        if (cols.back().slot == -1) have_time = true;
      }
      if (!have_time) throw SignalsFileError(fmt::format("{}:{}:1: error: the header has no 'time' column", path, line_no));
      continue;
    }
    if (cells.size() != cols.size())
      throw SignalsFileError(fmt::format("{}:{}:1: error: {} values, the header has {} columns", path, line_no, cells.size(),
                                 cols.size()));
    SignalsRow r;
    r.line = line_no;
    r.values.assign(model.signals().size(), 0.0);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string cell = trim(cells[i].first);
      char* end = nullptr;
      double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v))
        throw SignalsFileError(fmt::format("{}:{}:{}: error: '{}' is not a number", path, line_no, cells[i].second, cell));
      v = v * cols[i].factor + cols[i].offset;
      if (!std::isfinite(v))
        throw SignalsFileError(fmt::format("{}:{}:{}: error: '{}' overflows in SI units (the column's unit makes it infinite)",
                                           path, line_no, cells[i].second, cell));
      if (cols[i].slot == -1) r.time = v;
      else if (cols[i].slot >= 0) r.values[static_cast<std::size_t>(cols[i].slot)] = v;
    }
    rows.push_back(std::move(r));
  }
  if (cols.empty()) throw SignalsFileError(path + ":1:1: error: the signals file is empty");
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
    throw SignalsFileError(fmt::format("{}:{}:{}: error: {}", path, line, i - line_start + 1, what));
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

std::vector<SignalsRow> read_json(const HudModel& model, const std::string& path, const std::string& text,
                                  const Known& known) {
  Json j{text, path};
  std::vector<SignalsRow> rows;
  std::vector<std::string> ignored;
  j.expect('[');
  if (j.peek(']')) return rows;
  while (true) {
    j.ws();
    SignalsRow r;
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
        // A key ignored once is noted once (its first frame), not in every frame.
        std::vector<std::string>* notes = known.notes && std::find(ignored.begin(), ignored.end(), key) == ignored.end()
                                              ? known.notes : nullptr;
        Column c = column_for(model, key, at, Known{known.names, notes});
        v = v * c.factor + c.offset;
        if (!std::isfinite(v)) j.fail(fmt::format("the value of \"{}\" overflows in SI units", key));
        if (c.slot == -1) r.time = v, have_time = true;
        else if (c.slot >= 0) r.values[static_cast<std::size_t>(c.slot)] = v;
        else if (notes) ignored.push_back(key);
        if (j.peek(',')) {
          ++j.i;
          continue;
        }
        break;
      }
    j.expect('}');
    if (!have_time) throw SignalsFileError(fmt::format("{}:{}: error: the frame has no \"time\"", path, r.line));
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

}  // namespace

std::vector<SignalsRow> read_signals(const HudModel& model, const std::string& path, const std::string& text,
                                     const std::vector<std::string>& known, std::vector<std::string>* notes) {
  const Known k{known, notes};
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '[') return read_json(model, path, text, k);
  return read_csv(model, path, text, k);
}

std::string frame_file_name(double time, int repeat) {
  if (!std::isfinite(time)) time = 0.0;
  std::string t = fmt::format("{:08.3f}", time);
  if (t == "-000.000") t = "0000.000";  // no "-0"
  return repeat > 0 ? fmt::format("frame_t{}s_{}.png", t, repeat + 1) : fmt::format("frame_t{}s.png", t);
}

}  // namespace hudsim::hud
