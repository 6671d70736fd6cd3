#include "tools/play/play_input_script.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/engine_text.h"

namespace hudsim::play {

using engine::TextError;
using engine::TextField;

double InputScript::quit_time() const {
  for (const auto& e : events)
    if (e.kind == ScriptEvent::Kind::quit) return e.t;
  return -1.0;
}

namespace {

template <class Names>
std::string list_of(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

int key_code(const std::string& file, int line, const TextField& f) {
  std::vector<std::string_view> names;
  for (const auto& k : dsl::key_names()) {
    if (k.name == f.text) return k.usage;
    names.push_back(k.name);
  }
  std::string msg = fmt::format("unknown key '{}'", f.text);
  if (auto near = engine::closest_match(f.text, names)) msg += fmt::format(" (did you mean '{}'?)", *near);
  throw TextError(file, line, f.col, msg);
}

int index_in(const std::string& file, int line, const TextField& f, std::span<const std::string_view> names,
             const char* what) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == f.text) return static_cast<int>(i);
  throw TextError(file, line, f.col, fmt::format("unknown {} '{}' (the {}s: {})", what, f.text, what, list_of(names)));
}

ScriptEvent::Act act_of(const std::string& file, int line, const TextField& f) {
  if (f.text == "down") return ScriptEvent::Act::down;
  if (f.text == "up") return ScriptEvent::Act::up;
  if (f.text == "press") return ScriptEvent::Act::press;
  throw TextError(file, line, f.col, fmt::format("expected down, up or press, got '{}'", f.text));
}

double number_in(const std::string& file, int line, const TextField& f, double lo, double hi, const char* what) {
  const auto v = engine::parse_double(f.text);
  if (!v || !std::isfinite(*v)) throw TextError(file, line, f.col, fmt::format("expected {}, got '{}'", what, f.text));
  if (*v < lo || *v > hi) throw TextError(file, line, f.col, fmt::format("{} {} is outside {}..{}", what, f.text, lo, hi));
  return *v;
}

void expect_words(const std::string& file, int line, const std::vector<TextField>& w, std::size_t n, const char* form) {
  if (w.size() < n) {
    const TextField& last = w.back();
    throw TextError(file, line, last.col + static_cast<int>(last.text.size()), fmt::format("incomplete event: expected '{}'", form));
  }
  if (w.size() > n) throw TextError(file, line, w[n].col, fmt::format("unexpected '{}' after the event '{}'", w[n].text, form));
}

}  // namespace

InputScript parse_input_script(std::string_view text, std::string file) {
  InputScript s;
  s.file = file;
  std::vector<TextField> w;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (raw.find('\0') != std::string_view::npos)
      throw TextError(file, line_no, static_cast<int>(raw.find('\0')) + 1, "unexpected NUL byte (binary file?)");
    const std::string_view line = engine::strip_comment(raw);
    if (engine::trim(line).empty()) continue;
    engine::split_words(line, w);
    ScriptEvent e;
    e.line = line_no;
    const auto t = engine::parse_double(w[0].text);
    if (!t || !std::isfinite(*t)) throw TextError(file, line_no, w[0].col, fmt::format("expected a time in s, got '{}'", w[0].text));
    if (*t < 0.0) throw TextError(file, line_no, w[0].col, fmt::format("time {} is negative", w[0].text));
    if (!s.events.empty() && *t < s.events.back().t)
      throw TextError(file, line_no, w[0].col,
                      fmt::format("time {} is before the previous event's ({})", w[0].text, s.events.back().t));
    e.t = *t + 0.0;
    if (w.size() < 2) throw TextError(file, line_no, w[0].col + static_cast<int>(w[0].text.size()),
                                      "expected an event after the time (key, pad, joy, camera or quit)");
    const TextField& verb = w[1];
    using K = ScriptEvent::Kind;
    if (verb.text == "key") {
      expect_words(file, line_no, w, 4, "TIME key NAME down|up|press");
      e.kind = K::key;
      e.code = key_code(file, line_no, w[2]);
      e.act = act_of(file, line_no, w[3]);
    } else if (verb.text == "pad" || verb.text == "joy") {
      const bool pad = verb.text == "pad";
      if (w.size() < 3) expect_words(file, line_no, w, 3, pad ? "TIME pad axis|button NAME ..." : "TIME joy axis|button INDEX ...");
      const TextField& what = w[2];
      if (what.text != "axis" && what.text != "button")
        throw TextError(file, line_no, what.col, fmt::format("expected axis or button, got '{}'", what.text));
      const bool axis = what.text == "axis";
      expect_words(file, line_no, w, 5, axis ? "TIME pad|joy axis NAME|INDEX VALUE" : "TIME pad|joy button NAME|INDEX down|up|press");
      if (pad) e.code = axis ? index_in(file, line_no, w[3], dsl::pad_axis_names(), "axis")
                             : index_in(file, line_no, w[3], dsl::pad_button_names(), "button");
      else {
        const double index = number_in(file, line_no, w[3], 0, axis ? 15 : 31, axis ? "an axis index" : "a button index");
        if (index != std::floor(index)) throw TextError(file, line_no, w[3].col, "the index must be a whole number");
        e.code = static_cast<int>(index);
      }
      if (axis) e.value = number_in(file, line_no, w[4], -1.0, 1.0, "an axis value");
      else e.act = act_of(file, line_no, w[4]);
      e.kind = pad ? (axis ? K::pad_axis : K::pad_button) : (axis ? K::joy_axis : K::joy_button);
    } else if (verb.text == "camera") {
      expect_words(file, line_no, w, 3, "TIME camera cabin|chase|top");
      if (w[2].text != "cabin" && w[2].text != "chase" && w[2].text != "top")
        throw TextError(file, line_no, w[2].col, fmt::format("unknown camera '{}' (the cameras: cabin, chase, top)", w[2].text));
      e.kind = K::camera;
      e.camera = std::string(w[2].text);
    } else if (verb.text == "quit") {
      expect_words(file, line_no, w, 2, "TIME quit");
      e.kind = K::quit;
    } else {
      std::string msg = fmt::format("unknown event '{}' (the events: key, pad, joy, camera, quit)", verb.text);
      throw TextError(file, line_no, verb.col, msg);
    }
    s.events.push_back(std::move(e));
  }
  if (s.events.empty()) throw TextError(file, 0, 0, "no events (expected lines 'TIME key NAME down', ...)");
  return s;
}

InputScript load_input_script(const std::string& path) { return parse_input_script(engine::read_text_file(path), path); }

ScriptInputSource::ScriptInputSource(const InputScript& script, const dsl::InputMapDesc& map, double h)
    : script_(script), mapper_(map), h_(h) {
  for (std::size_t j = 0; j < map.joysticks.size() && state_.joystick < 0; ++j)
    if (map.joysticks[j].match.empty()) state_.joystick = static_cast<int>(j);
  if (state_.joystick < 0 && !map.joysticks.empty()) state_.joystick = 0;
  state_.pad = !map.gamepad.empty();
  release_keys_.reserve(16), release_pad_.reserve(16), release_joy_.reserve(16);
}

std::string ScriptInputSource::describe() const {
  return fmt::format("the input script '{}' ({} events)", script_.file, script_.events.size());
}

void ScriptInputSource::fill(std::int64_t step, double t, const engine::SignalBus&, engine::Controls& out) {
  if (step == 0) {  // a new run (a restart)
    next_ = 0;
    const int joystick = state_.joystick;
    const bool pad = state_.pad;
    state_ = DeviceState{};
    state_.joystick = joystick, state_.pad = pad;
    mapper_.reset();
    release_keys_.clear(), release_pad_.clear(), release_joy_.clear();
  }
  for (int k : release_keys_) state_.keys[k] = 0;
  for (int b : release_pad_) state_.pad_button[b] = 0;
  for (int b : release_joy_) state_.joy_button[b] = 0;
  release_keys_.clear(), release_pad_.clear(), release_joy_.clear();
  using K = ScriptEvent::Kind;
  using A = ScriptEvent::Act;
  // An event at time T applies from the first step whose time reaches T (within a nanosecond).
  for (; next_ < script_.events.size() && script_.events[next_].t <= t + 1e-9; ++next_) {
    const ScriptEvent& e = script_.events[next_];
    const std::uint8_t v = e.act == A::up ? 0 : 1;
    switch (e.kind) {
      case K::key:
        state_.keys[static_cast<std::size_t>(e.code)] = v;
        if (e.act == A::press) release_keys_.push_back(e.code);
        break;
      case K::pad_button:
        state_.pad_button[static_cast<std::size_t>(e.code)] = v;
        if (e.act == A::press) release_pad_.push_back(e.code);
        break;
      case K::joy_button:
        state_.joy_button[static_cast<std::size_t>(e.code)] = v;
        if (e.act == A::press) release_joy_.push_back(e.code);
        break;
      case K::pad_axis: state_.pad_axis[static_cast<std::size_t>(e.code)] = static_cast<float>(e.value); break;
      case K::joy_axis: state_.joy_axis[static_cast<std::size_t>(e.code)] = static_cast<float>(e.value); break;
      case K::camera:
      case K::quit: break;  // the window's and the session's
    }
  }
  mapper_.map(state_, h_, out);
}

}  // namespace hudsim::play
