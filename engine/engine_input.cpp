#include "engine/engine_input.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "engine/engine_text.h"

namespace hudsim::engine {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TextError(path, 0, 0, fmt::format("cannot open: {}", std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw TextError(path, 0, 0, "read error");
  return ss.str();
}

namespace {

std::string known_controls() {
  std::string out;
  for (const auto& f : control_fields()) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

std::string fmt_range(const ControlField& f) { return fmt::format("{}..{}", f.min, f.max); }

// Checks one value of a control column; returns the value to store.
double check_value(const std::string& file, int line, const TextField& field, const ControlField& cf) {
  auto v = parse_double(field.text);
  if (field.text.empty()) throw TextError(file, line, field.col, fmt::format("missing value for '{}'", cf.name));
  if (!v) throw TextError(file, line, field.col, fmt::format("expected a number for '{}', got '{}'", cf.name, field.text));
  if (!std::isfinite(*v))
    throw TextError(file, line, field.col, fmt::format("'{}' is not a finite number ('{}')", field.text, cf.name));
  switch (cf.kind) {
    case ControlKind::kAxis:
      if (*v < cf.min || *v > cf.max)
        throw TextError(file, line, field.col, fmt::format("{} = {} is outside {}", cf.name, field.text, fmt_range(cf)));
      break;
    case ControlKind::kGear:
      if (*v != std::floor(*v) || *v < cf.min || *v > cf.max)
        throw TextError(file, line, field.col,
                        fmt::format("{} must be an integer in {}, got '{}'", cf.name, fmt_range(cf), field.text));
      break;
    case ControlKind::kFlag:
    case ControlKind::kEdge:
      if (*v != 0.0 && *v != 1.0)
        throw TextError(file, line, field.col, fmt::format("{} must be 0 or 1, got '{}'", cf.name, field.text));
      break;
  }
  return *v + 0.0;  // -0 becomes +0
}

}  // namespace

InputTable parse_input_table(std::string_view text, std::string file) {
  InputTable table;
  table.file = file;
  std::vector<TextField> fields;
  bool have_header = false;
  bool have_hold = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (raw.find('\0') != std::string_view::npos)
      throw TextError(file, line_no, static_cast<int>(raw.find('\0')) + 1, "unexpected NUL byte (binary file?)");
    std::string_view line = strip_comment(raw);
    if (trim(line).empty()) {
      if (end == text.size()) break;
      continue;
    }

    if (!have_header) {
      // A directive before the header: `hold = step|linear`.
      if (auto eq = line.find('='); eq != std::string_view::npos) {
        std::string_view key = trim(line.substr(0, eq));
        std::string_view value = trim(line.substr(eq + 1));
        int key_col = static_cast<int>(line.find(key)) + 1;
        int value_col = static_cast<int>(eq + 1 + line.substr(eq + 1).find(value)) + 1;
        if (key != "hold") throw TextError(file, line_no, key_col, fmt::format("unknown setting '{}' (expected 'hold')", key));
        if (have_hold) throw TextError(file, line_no, key_col, "'hold' is set twice");
        if (value == "step") table.hold = HoldMode::kStep;
        else if (value == "linear") table.hold = HoldMode::kLinear;
        else throw TextError(file, line_no, value_col, fmt::format("unknown hold mode '{}' (expected 'step' or 'linear')", value));
        have_hold = true;
        if (end == text.size()) break;
        continue;
      }
      split_fields(line, ',', fields);
      if (fields[0].text != "t")
        throw TextError(file, line_no, fields[0].col,
                        fmt::format("the header must start with 't' (time in s), got '{}'", fields[0].text));
      if (fields.size() < 2)
        throw TextError(file, line_no, fields[0].col, fmt::format("the header names no control (known: {})", known_controls()));
      for (std::size_t i = 1; i < fields.size(); ++i) {
        const auto& f = fields[i];
        if (f.text.empty()) throw TextError(file, line_no, f.col, "empty column name");
        auto index = control_field_index(f.text);
        if (!index) {
          std::vector<std::string_view> names;
          for (const auto& cf : control_fields()) names.push_back(cf.name);
          std::string msg = fmt::format("unknown control '{}'", f.text);
          if (auto hint = closest_match(f.text, names)) msg += fmt::format(" (did you mean '{}'?)", *hint);
          else msg += fmt::format(" (known: {})", known_controls());
          throw TextError(file, line_no, f.col, msg);
        }
        for (auto seen : table.fields)
          if (seen == *index) throw TextError(file, line_no, f.col, fmt::format("duplicate column '{}'", f.text));
        table.fields.push_back(*index);
      }
      have_header = true;
      if (end == text.size()) break;
      continue;
    }

    split_fields(line, ',', fields);
    const std::size_t expected = table.fields.size() + 1;
    if (fields.size() != expected) {
      int col = fields.size() > expected ? fields[expected].col : static_cast<int>(trim(line).size() + line.find(trim(line))) + 1;
      throw TextError(file, line_no, col, fmt::format("expected {} fields (as in the header), got {}", expected, fields.size()));
    }
    const auto& tf = fields[0];
    auto t = parse_double(tf.text);
    if (tf.text.empty()) throw TextError(file, line_no, tf.col, "missing time");
    if (!t) throw TextError(file, line_no, tf.col, fmt::format("expected a time in s, got '{}'", tf.text));
    if (!std::isfinite(*t)) throw TextError(file, line_no, tf.col, fmt::format("time '{}' is not finite", tf.text));
    if (*t < 0.0) throw TextError(file, line_no, tf.col, fmt::format("time {} is negative", tf.text));
    if (!table.times.empty() && !(*t > table.times.back()))
      throw TextError(file, line_no, tf.col,
                      fmt::format("time {} does not increase (the previous row is at {})", tf.text, table.times.back()));
    table.times.push_back(*t + 0.0);
    for (std::size_t c = 0; c < table.fields.size(); ++c)
      table.values.push_back(check_value(file, line_no, fields[c + 1], control_fields()[table.fields[c]]));
    if (end == text.size()) break;
  }
  if (!have_header) throw TextError(file, line_no, 0, "no header: expected a line 't, <control>, ...'");
  if (table.times.empty()) throw TextError(file, line_no, 0, "no data rows after the header");
  return table;
}

InputTable load_input_table(const std::string& path) { return parse_input_table(read_text_file(path), path); }

InputFileSource::InputFileSource(InputTable table) : table_(std::move(table)) {}

std::string InputFileSource::describe() const {
  return fmt::format("the input file '{}' ({} rows, {} controls, {} hold, last row at t = {} s)", table_.file,
                     table_.rows(), table_.fields.size(), table_.hold == HoldMode::kLinear ? "linear" : "step",
                     table_.times.back());
}

void InputFileSource::fill(std::int64_t step, double t, const SignalBus&, Controls& out) {
  const auto& times = table_.times;
  if (t < times[row_]) {  // time went back (a new run): start over
    row_ = 0;
    fired_ = -1;
  }
  while (row_ + 1 < times.size() && times[row_ + 1] <= t) ++row_;
  const bool active = t >= times[row_];  // false only before the first row
  out = Controls{};
  const auto fields = control_fields();
  const std::size_t ncol = table_.fields.size();
  for (std::size_t c = 0; c < ncol; ++c) {
    const std::size_t f = table_.fields[c];
    const ControlField& cf = fields[f];
    double v = table_.value(row_, c);
    if (cf.kind == ControlKind::kEdge) {
      v = 0.0;
      if (active)
        for (auto r = static_cast<std::size_t>(fired_ + 1); r <= row_; ++r)
          if (table_.value(r, c) != 0.0) v = 1.0;
    } else if (cf.kind == ControlKind::kAxis && table_.hold == HoldMode::kLinear && active && row_ + 1 < times.size()) {
      const double t0 = times[row_], t1 = times[row_ + 1];
      const double v1 = table_.value(row_ + 1, c);
      v = v + (v1 - v) * ((t - t0) / (t1 - t0));
    }
    set_control(out, f, v);
  }
  if (active) fired_ = static_cast<std::int64_t>(row_);
}

}  // namespace hudsim::engine
