#include "engine/engine_recording.h"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "engine/engine_text.h"

namespace hudsim::engine {

void ControlsRecorder::reserve(std::int64_t more_steps) {
  changes_.reserve(changes_.size() +
                   static_cast<std::size_t>(std::max<std::int64_t>(more_steps, 1)) * control_fields().size());
}

void ControlsRecorder::clear() {
  changes_.clear();
  last_ = Controls{};
  steps_ = 0;
  overflowed_ = false;
}

namespace {
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
// Bitwise equality of every field (unlike ==, tells -0 from +0).
bool bitwise_equal(const Controls& a, const Controls& b) {
  return same_bits(a.steering, b.steering) && same_bits(a.throttle, b.throttle) && same_bits(a.brake, b.brake) &&
         same_bits(a.clutch, b.clutch) && same_bits(a.loader_lift, b.loader_lift) &&
         same_bits(a.loader_tilt, b.loader_tilt) && a.gear_select == b.gear_select && a.gear_up == b.gear_up &&
         a.gear_down == b.gear_down && a.parking_brake == b.parking_brake && a.diff_lock == b.diff_lock &&
         a.four_wheel_drive == b.four_wheel_drive && a.alarm_ack == b.alarm_ack;
}
}  // namespace

void ControlsRecorder::record(std::int64_t step, const Controls& c) {
  if (bitwise_equal(c, last_)) {  // the common case: nothing changed
    ++steps_;
    return;
  }
  const std::size_t n = control_fields().size();
  for (std::size_t f = 0; f < n; ++f) {
    const double v = get_control(c, f);
    const double before = get_control(last_, f);
    if (std::memcmp(&v, &before, sizeof v) != 0) {
      if (changes_.size() == changes_.capacity()) {
        overflowed_ = true;  // more steps than reserved: drop rather than allocate
        continue;
      }
      changes_.push_back({step, static_cast<std::uint32_t>(f), v});
    }
  }
  last_ = c;
  ++steps_;
}

namespace {
// Free text on one line: no line breaks, no comment sign.
std::string one_line(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r' || c == '#' || c == '\0') c = ' ';
  return s;
}
}  // namespace

std::string format_recording(const Recording& r) {
  std::string out = fmt::format("hudsim-recording {}\n", kRecordingVersion);
  out += fmt::format("plugin {}\n", r.plugin);
  out += fmt::format("h {}\n", format_exact(r.h));
  out += fmt::format("steps {}\n", r.steps);
  out += fmt::format("source {}\n", one_line(r.source));
  out += fmt::format("hash 0x{:016x}\n", r.state_hash);
  out += fmt::format("program {}\n", one_line(r.program));
  out += fmt::format("build {}\n", one_line(r.build));
  for (const auto& f : r.content) out += fmt::format("content 0x{:016x} {}\n", f.hash, one_line(f.path));
  if (r.seed >= 0) out += fmt::format("seed {}\n", r.seed);
  out += "controls\n";
  const auto fields = control_fields();
  for (const auto& c : r.changes) out += fmt::format("{} {} {}\n", c.step, fields[c.field].name, format_exact(c.value));
  out += "end\n";
  const SignalTrace& t = r.trace;
  if (t.every > 0 && !t.names.empty()) {
    out += fmt::format("trace {}", t.every);
    for (const auto& n : t.names) out += ' ' + n;
    out += '\n';
    const std::size_t n = t.names.size();
    for (std::size_t row = 0; row < t.rows() && (row + 1) * n <= t.values.size(); ++row) {
      out += fmt::format("{}", t.steps[row]);
      for (std::size_t c = 0; c < n; ++c) {
        out += ' ';
        out += format_exact(t.values[row * n + c]);
      }
      out += '\n';
    }
    out += "end\n";
  }
  return out;
}

void write_recording(const Recording& r, const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  f << format_recording(r);
  f.close();
  if (!f) throw std::runtime_error(fmt::format("{}: write error", path));
}

namespace {

struct Lines {
  std::string_view text;
  std::size_t pos = 0;
  int line = 0;
  // Next non-empty line with the comment removed; false at the end.
  bool next(std::string_view& out) {
    while (pos <= text.size() && pos != std::string_view::npos) {
      std::size_t end = text.find('\n', pos);
      std::string_view raw = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
      pos = end == std::string_view::npos ? std::string_view::npos : end + 1;
      ++line;
      std::string_view l = strip_comment(raw);
      if (!trim(l).empty()) {
        out = l;
        return true;
      }
    }
    return false;
  }
};

}  // namespace

namespace {

std::optional<std::uint64_t> parse_hex64(std::string_view hex) {
  if (hex.size() > 2 && hex[0] == '0' && (hex[1] == 'x' || hex[1] == 'X')) hex.remove_prefix(2);
  if (hex.empty() || hex.size() > 16) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : hex) {
    const int d = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
    if (d < 0) return std::nullopt;
    value = value * 16 + static_cast<std::uint64_t>(d);
  }
  return value;
}

// `trace EVERY NAME...` (already split in w), rows `STEP VALUE...`, then `end`. False when the
// file ends before the trace's `end`.
template <class Fail>
bool parse_trace(Lines& lines, std::string_view& line, std::vector<TextField>& w, Recording& r, const Fail& fail) {
  SignalTrace& t = r.trace;
  if (w.size() < 3) fail(w[0].col, "expected 'trace EVERY SIGNAL...'");
  const auto every = parse_int(w[1].text);
  if (!every || *every < 1 || *every > std::max<std::int64_t>(r.steps, 1))
    fail(w[1].col, fmt::format("the trace's period must be a step count from 1 to {}, got '{}'", std::max<std::int64_t>(r.steps, 1), w[1].text));
  t.every = *every;
  for (std::size_t i = 2; i < w.size(); ++i) {
    for (const auto& n : t.names)
      if (n == w[i].text) fail(w[i].col, fmt::format("signal '{}' appears twice in the trace", w[i].text));
    t.names.emplace_back(w[i].text);
  }
  const std::size_t n = t.names.size();
  while (lines.next(line)) {
    split_words(line, w);
    if (w.size() == 1 && w[0].text == "end") return true;
    if (w.size() != n + 1) fail(w[0].col, fmt::format("expected a step and {} values or 'end', got {} fields", n, w.size()));
    const auto step = parse_int(w[0].text);
    if (!step || *step < 0 || *step > r.steps) fail(w[0].col, fmt::format("expected a step count from 0 to {}, got '{}'", r.steps, w[0].text));
    if (!t.steps.empty() && *step <= t.steps.back()) fail(w[0].col, "trace rows must be ordered by step, without repeats");
    t.steps.push_back(*step);
    for (std::size_t c = 1; c <= n; ++c) {
      const auto v = parse_double(w[c].text);
      if (!v) fail(w[c].col, fmt::format("expected a number, got '{}'", w[c].text));
      t.values.push_back(*v);
    }
  }
  return false;
}

}  // namespace

Recording parse_recording(std::string_view text, std::string file) {
  Recording r;
  Lines lines{text};
  std::string_view line;
  std::vector<TextField> w;
  const auto fail = [&](int col, std::string msg) { throw TextError(file, lines.line, col, std::move(msg)); };
  if (text.find('\0') != std::string_view::npos) throw TextError(file, 0, 0, "unexpected NUL byte (binary file?)");

  if (!lines.next(line)) throw TextError(file, lines.line, 0, "empty file: expected 'hudsim-recording 1'");
  split_words(line, w);
  if (w[0].text != "hudsim-recording") fail(w[0].col, fmt::format("expected 'hudsim-recording 1', got '{}'", w[0].text));
  if (w.size() != 2 || (w[1].text != "1" && w[1].text != "2"))
    fail(w.size() > 1 ? w[1].col : static_cast<int>(line.size()) + 1, "unsupported recording version (expected 1 or 2)");
  r.version = w[1].text == "1" ? 1 : 2;
  const auto rest_of_line = [&] { return std::string(trim(line.substr(static_cast<std::size_t>(w[0].col - 1) + w[0].text.size()))); };

  // The header keys, each exactly once, in this order (version 2 adds program and build).
  std::vector<const char*> keys = {"plugin", "h", "steps", "source", "hash"};
  if (r.version >= 2) keys.insert(keys.end(), {"program", "build"});
  for (const char* key : keys) {
    if (!lines.next(line)) throw TextError(file, lines.line, 0, fmt::format("unexpected end of file: expected '{}'", key));
    split_words(line, w);
    if (w[0].text != key) fail(w[0].col, fmt::format("expected '{}', got '{}'", key, w[0].text));
    const std::string_view k = key;
    if (k == "source" || k == "program" || k == "build") {
      (k == "source" ? r.source : k == "program" ? r.program : r.build) = rest_of_line();
      continue;
    }
    if (w.size() != 2) fail(w.size() > 2 ? w[2].col : static_cast<int>(line.size()) + 1,
                            fmt::format("'{}' takes one value", key));
    const TextField& v = w[1];
    if (k == "plugin") {
      r.plugin = std::string(v.text);
    } else if (k == "h") {
      auto h = parse_double(v.text);
      if (!h || !std::isfinite(*h) || *h <= 0.0) fail(v.col, fmt::format("h must be a positive number of s, got '{}'", v.text));
      if (*h < kMinRecordingStep || *h > kMaxRecordingStep)
        fail(v.col, fmt::format("h = {} s is outside the steps a machine may take ({:g} s to {:g} s)", v.text,
                                kMinRecordingStep, kMaxRecordingStep));
      r.h = *h;
    } else if (k == "steps") {
      auto n = parse_int(v.text);
      if (!n || *n < 0 || *n > (std::int64_t{1} << 40)) fail(v.col, fmt::format("steps must be a step count, got '{}'", v.text));
      if (static_cast<double>(*n) * r.h > kMaxRecordingSeconds)
        fail(v.col, fmt::format("steps {} at h = {} s are {:.3g} h of simulated time; a recording holds at most {:.0f} h",
                                *n, format_exact(r.h), static_cast<double>(*n) * r.h / 3600.0, kMaxRecordingSeconds / 3600.0));
      r.steps = *n;
    } else {
      const auto hash = parse_hex64(v.text);
      if (!hash) fail(v.col, fmt::format("hash must be a 64-bit hex number, got '{}'", v.text));
      r.state_hash = *hash;
    }
  }
  if (!lines.next(line)) throw TextError(file, lines.line, 0, "unexpected end of file: expected 'controls'");
  split_words(line, w);
  // Version 2: the content files, then 'controls'.
  while (r.version >= 2 && w[0].text == "content") {
    if (w.size() < 3) fail(w[0].col, "expected 'content HASH PATH'");
    const auto hash = parse_hex64(w[1].text);
    if (!hash) fail(w[1].col, fmt::format("hash must be a 64-bit hex number, got '{}'", w[1].text));
    const std::size_t at = static_cast<std::size_t>(w[2].col - 1);
    r.content.push_back({std::string(trim(line.substr(at))), *hash});
    if (!lines.next(line)) throw TextError(file, lines.line, 0, "unexpected end of file: expected 'controls'");
    split_words(line, w);
  }
  if (r.version >= 2 && w[0].text == "seed") {
    const auto n = w.size() == 2 ? parse_int(w[1].text) : std::nullopt;
    if (!n || *n < 0) fail(w.size() > 1 ? w[1].col : w[0].col, "seed must be a whole number >= 0");
    r.seed = *n;
    if (!lines.next(line)) throw TextError(file, lines.line, 0, "unexpected end of file: expected 'controls'");
    split_words(line, w);
  }
  if (w.size() != 1 || w[0].text != "controls")
    fail(w[0].col, fmt::format("expected '{}controls', got '{}'", r.version >= 2 ? "content or " : "", trim(line)));

  std::vector<std::string_view> names;
  for (const auto& f : control_fields()) names.push_back(f.name);
  bool ended = false;
  while (lines.next(line)) {
    split_words(line, w);
    if (w.size() == 1 && w[0].text == "end") {
      ended = true;
      break;
    }
    if (w.size() != 3) fail(w[0].col, fmt::format("expected 'STEP CONTROL VALUE' or 'end', got '{}'", trim(line)));
    auto step = parse_int(w[0].text);
    if (!step || *step < 0) fail(w[0].col, fmt::format("expected a step number, got '{}'", w[0].text));
    if (*step >= r.steps) fail(w[0].col, fmt::format("step {} is not below the recording's {} steps", *step, r.steps));
    auto field = control_field_index(w[1].text);
    if (!field) {
      std::string msg = fmt::format("unknown control '{}'", w[1].text);
      if (auto hint = closest_match(w[1].text, names)) msg += fmt::format(" (did you mean '{}'?)", *hint);
      fail(w[1].col, msg);
    }
    if (!r.changes.empty()) {
      const auto& prev = r.changes.back();
      if (*step < prev.step || (*step == prev.step && *field <= prev.field))
        fail(w[0].col, "changes must be ordered by step, then by control, without repeats");
    }
    auto value = parse_double(w[2].text);
    if (!value) fail(w[2].col, fmt::format("expected a number, got '{}'", w[2].text));
    const ControlField& cf = control_fields()[*field];
    const bool gear_keep = cf.kind == ControlKind::kGear && *value == static_cast<double>(Controls::kKeepGear);
    bool valid = std::isfinite(*value) && (gear_keep || (*value >= cf.min && *value <= cf.max));
    if (cf.kind == ControlKind::kGear && *value != std::floor(*value)) valid = false;
    if ((cf.kind == ControlKind::kFlag || cf.kind == ControlKind::kEdge) && *value != 0.0 && *value != 1.0) valid = false;
    if (!valid) fail(w[2].col, fmt::format("{} = {} is not a valid value ({}..{})", cf.name, w[2].text, cf.min, cf.max));
    r.changes.push_back({*step, static_cast<std::uint32_t>(*field), *value});
  }
  if (!ended) throw TextError(file, lines.line, 0, "unexpected end of file: expected 'end' (truncated recording?)");
  if (!lines.next(line)) return r;
  split_words(line, w);
  if (r.version < 2 || w[0].text != "trace") fail(1, r.version < 2 ? "text after 'end'" : "expected 'trace' or the end of the file after 'end'");
  const int trace_line = lines.line;
  if (!parse_trace(lines, line, w, r, fail))
    throw TextError(file, lines.line, 0, "unexpected end of file: expected the trace's 'end' (truncated recording?)");
  if (lines.next(line)) fail(1, "text after the trace's 'end'");
  // The trace samples the whole run, every `every` steps: its rows bound the steps the header may
  // claim (a replay runs and times every claimed step).
  const std::int64_t covered = r.trace.steps.empty() ? 0 : r.trace.steps.back();
  if (r.steps - covered > r.trace.every)
    throw TextError(file, trace_line, 1,
                    fmt::format("the trace ends at step {} (a row every {} steps), but the header claims {} steps; a "
                                "recording's trace runs to its last step",
                                covered, r.trace.every, r.steps));
  return r;
}

Recording load_recording(const std::string& path) { return parse_recording(read_text_file(path), path); }

ReplaySource::ReplaySource(std::vector<ControlChange> changes, std::string origin)
    : changes_(std::move(changes)), origin_(std::move(origin)) {}

std::string ReplaySource::describe() const {
  return fmt::format("the replay of {} ({} recorded control changes)", origin_, changes_.size());
}

void ReplaySource::fill(std::int64_t step, double, const SignalBus&, Controls& out) {
  if (step <= last_step_) {  // a new run
    next_ = 0;
    current_ = Controls{};
  }
  while (next_ < changes_.size() && changes_[next_].step <= step) {
    set_control(current_, changes_[next_].field, changes_[next_].value);
    ++next_;
  }
  last_step_ = step;
  out = current_;
}

}  // namespace hudsim::engine
