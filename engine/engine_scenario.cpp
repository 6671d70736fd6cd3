#include "engine/engine_scenario.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "engine/engine_controls.h"

namespace hudsim::engine {

std::string_view outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kSuccess: return "success";
    case Outcome::kBreakdown: return "breakdown";
    case Outcome::kTimeLimit: return "time_limit";
    case Outcome::kGoalMissed: return "goal_missed";
  }
  return "running";
}

namespace {
const std::string kEmpty;
}  // namespace

ScenarioRuntime::ScenarioRuntime(const dsl::ScenarioDesc& scenario, const dsl::WorldDesc& world,
                                 const dsl::HudLayout& hud, SignalBus& bus, std::size_t max_events)
    : scenario_(scenario), hud_(hud), bus_(bus) {
  // The runtime's own signals, then the places.
  auto add = [&](std::string_view name) {
    for (const auto& s : dsl::scenario_signals())
      if (s.name == name) return bus_.add({std::string(s.name), std::string(s.unit == "s" ? "s" : "1"), std::string(s.doc)});
    return SignalId{};
  };
  sig_time_ = add("time");
  sig_task_time_ = add("task.time");
  sig_task_index_ = add("task.index");
  sig_score_ = add("score");
  sig_cycles_ = add("cycles");
  auto place = [&](const std::string& name, double x, double y, double sx, double sy) {
    Place p{x - sx / 2, x + sx / 2, y - sy / 2, y + sy / 2, {}, {}};
    p.inside = bus_.add({dsl::place_inside_signal(name), "1", "1 while the vehicle is inside " + name});
    p.distance = bus_.add({dsl::place_distance_signal(name), "m", "distance from the vehicle to " + name});
    places_.push_back(p);
  };
  for (const auto& z : world.zones) place(z.name, z.x, z.y, z.size_x, z.size_y);
  for (const auto& p : world.sand.piles) place(p.name, p.x, p.y, p.size_x, p.size_y);
  if (auto x = bus_.find("vehicle.x"), y = bus_.find("vehicle.y"); x && y) {
    sig_x_ = *x;
    sig_y_ = *y;
    has_position_ = true;
  }

  // Conditions, bound to bus slots once.
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < scenario_.tasks.size(); ++i) {
    const dsl::TaskDesc& d = scenario_.tasks[i];
    Task t;
    bind(t.done, d.done, fmt::format("task '{}' done", d.name));
    for (const auto& n : d.next) {
      t.next.emplace_back();
      bind(t.next.back(), n.when, fmt::format("task '{}' next {}", d.name, n.task));
    }
    for (const auto& s : d.show) t.show.push_back(gauge(s));
    for (const auto& s : d.hide) t.hide.push_back(gauge(s));
    for (const auto& h : d.highlight) t.highlight.emplace_back(gauge(h.gauge), 0x01000000u | h.rgb);
    t.cue = cue(d.cue);
    for (const auto& r : d.rules) {
      Rule rule;
      bind(rule.when, r.when, fmt::format("a rule of task '{}'", d.name));
      for (const auto& s : r.show) rule.show.push_back(gauge(s));
      for (const auto& s : r.hide) rule.hide.push_back(gauge(s));
      for (const auto& h : r.highlight) {
        if (h.blink) rule.blink.push_back(gauge(h.gauge));
        else rule.highlight.emplace_back(gauge(h.gauge), 0x01000000u | h.rgb);
      }
      rule.cue = cue(r.cue);
      t.rules.push_back(std::move(rule));
    }
    tasks_.push_back(std::move(t));
  }
  for (const auto& b : scenario_.breakdowns) {
    breakdowns_.emplace_back();
    bind(breakdowns_.back(), b.when, fmt::format("breakdown '{}'", b.name));
  }
  bind(goal_, scenario_.goal, "the goal");
  for (const auto& a : scenario_.alarms) {
    alarms_.emplace_back();
    bind(alarms_.back().when, a.when, fmt::format("alarm '{}'", a.name));
  }
  for (const auto& d : scenario_.scoring.terms) {
    Term t;
    if (d.kind == dsl::ScoreTermDesc::Kind::metric) {
      t.signal = bind_signal(bus_, d.signal, fmt::format("scenario metric '{}'", d.name));
    } else {
      bind(t.when, d.when, fmt::format("score term '{}'", d.name));
    }
    term_eval_.push_back(std::move(t));
  }
  terms_.resize(term_eval_.size());

  default_visible_.resize(hud_.gauges.size());
  for (std::size_t i = 0; i < hud_.gauges.size(); ++i) default_visible_[i] = hud_.gauges[i].visible ? 1 : 0;
  visible_ = default_visible_;
  blink_.assign(hud_.gauges.size(), 0);
  highlight_.assign(hud_.gauges.size(), 0);
  events_.reserve(max_events);
  spans_.reserve(max_events);
}

void ScenarioRuntime::bind(dsl::ConditionEvaluator& ev, const dsl::ConditionProgram& p, const std::string& what) {
  ev = dsl::ConditionEvaluator(p);
  std::string missing;
  const bool ok = ev.bind([&](std::string_view name) -> int {
    if (auto id = bus_.find(name)) return static_cast<int>(id->index);
    missing += (missing.empty() ? "" : ", ") + std::string(name);
    return -1;
  });
  if (!ok)
    throw SignalBindError(fmt::format("scenario '{}': {} reads signals the machine does not publish: {}",
                                      scenario_.name, what, missing));
}

int ScenarioRuntime::gauge(const std::string& name) const {
  for (std::size_t i = 0; i < hud_.gauges.size(); ++i)
    if (hud_.gauges[i].name == name) return static_cast<int>(i);
  return -1;  // the scenario was checked against its HUD; a missing gauge is ignored
}

int ScenarioRuntime::cue(const std::string& name) {
  if (name.empty()) return -1;
  for (std::size_t i = 0; i < cue_names_.size(); ++i)
    if (cue_names_[i] == name) return static_cast<int>(i);
  cue_names_.push_back(name);
  return static_cast<int>(cue_names_.size()) - 1;
}

void ScenarioRuntime::event(ScenarioEvent::Kind k, double t, int index) {
  if (events_.size() < events_.capacity()) events_.push_back({k, t, index});
  else ++dropped_;
}

void ScenarioRuntime::start_task(int index, double t) {
  task_ = index;
  task_start_ = t;
  Task& task = tasks_[static_cast<std::size_t>(index)];
  task.done.reset();
  for (auto& n : task.next) n.reset();
  for (auto& r : task.rules) {
    r.when.reset();
    r.was = false;
  }
  if (spans_.size() < spans_.capacity()) spans_.push_back({index, cycles_, t, -1.0, false});
  else ++dropped_;
  event(ScenarioEvent::Kind::kTaskStart, t, index);
  if (task.cue >= 0) event(ScenarioEvent::Kind::kCue, t, task.cue);
}

void ScenarioRuntime::complete_task(double t) {
  Task& task = tasks_[static_cast<std::size_t>(task_)];
  const dsl::TaskDesc& d = scenario_.tasks[static_cast<std::size_t>(task_)];
  ++completed_;
  if (!spans_.empty() && spans_.back().task == task_ && spans_.back().end < 0) {
    spans_.back().end = t;
    spans_.back().completed = true;
  }
  event(ScenarioEvent::Kind::kTaskDone, t, task_);
  int next = -1;
  for (std::size_t i = 0; i < task.next.size() && next < 0; ++i)
    if (task.next[i].value()) next = d.next[i].index;
  if (next < 0) next = task_ + 1;
  if (next >= static_cast<int>(tasks_.size())) {
    if (scenario_.repeat_from < 0) {
      end(t, Outcome::kGoalMissed);
      return;
    }
    next = scenario_.repeat_from;
  }
  if (next <= task_) ++cycles_;  // went back: a new cycle
  start_task(next, t);
}

void ScenarioRuntime::end(double t, Outcome o, int breakdown) {
  if (outcome_ != Outcome::kRunning) return;
  outcome_ = o;
  end_time_ = t;
  breakdown_ = breakdown;
  if (!spans_.empty() && spans_.back().end < 0) spans_.back().end = t;
  update_score(t, std::max(0.0, t - last_t_), bus_.values().data(), true);
  event(ScenarioEvent::Kind::kEnd, t, static_cast<int>(o));
  publish(t);
  update_hud(t);
}

void ScenarioRuntime::finish(double t, Outcome o) { end(t, o); }

void ScenarioRuntime::enter_task(int index, double t) {
  if (index < 0 || index >= static_cast<int>(tasks_.size())) return;
  started_ = true;
  start_task(index, t);
}

void ScenarioRuntime::preview(double t) {
  publish(t);
  const double* v = bus_.values().data();
  if (task_ >= 0)
    for (auto& r : tasks_[static_cast<std::size_t>(task_)].rules) r.when.update(v, t);
  update_hud(t);
}

bool ScenarioRuntime::passed() const {
  if (outcome_ != Outcome::kSuccess) return false;
  return !scenario_.scoring.present || score_ >= scenario_.scoring.pass;
}

void ScenarioRuntime::publish(double t) {
  bus_.set(sig_time_, t);
  bus_.set(sig_task_time_, task_ >= 0 ? t - task_start_ : 0.0);
  bus_.set(sig_task_index_, task_);
  bus_.set(sig_score_, score_);
  bus_.set(sig_cycles_, cycles_);
  const double x = has_position_ ? bus_.get(sig_x_) : std::nan("");
  const double y = has_position_ ? bus_.get(sig_y_) : std::nan("");
  for (const Place& p : places_) {
    const double dx = std::max({p.x0 - x, 0.0, x - p.x1});
    const double dy = std::max({p.y0 - y, 0.0, y - p.y1});
    const bool in = x >= p.x0 && x <= p.x1 && y >= p.y0 && y <= p.y1;
    bus_.set(p.inside, in ? 1.0 : 0.0);
    bus_.set(p.distance, has_position_ ? std::hypot(dx, dy) : std::nan(""));
  }
}

void ScenarioRuntime::update(const StepContext& ctx) {
  if (outcome_ != Outcome::kRunning) return;
  run(static_cast<double>(ctx.step + 1) * ctx.h);  // the state is at the end of this step
  if (outcome_ != Outcome::kRunning && ctx.stop) *ctx.stop = true;
}

void ScenarioRuntime::run(double t) {
  const double dt = started_ ? t - last_t_ : 0.0;
  if (!started_) {
    started_ = true;
    for (std::size_t i = 0; i < term_eval_.size(); ++i)
      if (term_eval_[i].signal.valid()) term_eval_[i].start_value = bus_.get(term_eval_[i].signal);
    if (!tasks_.empty()) start_task(0, t);
  }
  publish(t);
  const double* v = bus_.values().data();

  for (std::size_t i = 0; i < breakdowns_.size(); ++i)
    if (breakdowns_[i].update(v, t) && scenario_.breakdowns[i].ends_run) {
      end(t, Outcome::kBreakdown, static_cast<int>(i));
      return;
    }
  if (!scenario_.goal.empty() && goal_.update(v, t)) {
    end(t, Outcome::kSuccess);
    return;
  }
  if (scenario_.time_limit > 0.0 && t >= scenario_.time_limit - 1e-9) {
    end(t, Outcome::kTimeLimit);
    return;
  }
  if (task_ >= 0) {
    const dsl::TaskDesc& d = scenario_.tasks[static_cast<std::size_t>(task_)];
    if (d.time_limit > 0.0 && t - task_start_ >= d.time_limit - 1e-9) {
      end(t, Outcome::kTimeLimit);
      return;
    }
    Task& task = tasks_[static_cast<std::size_t>(task_)];
    for (auto& r : task.rules) {
      const bool on = r.when.update(v, t);
      if (on && !r.was && r.cue >= 0) event(ScenarioEvent::Kind::kCue, t, r.cue);
      r.was = on;
    }
    for (auto& n : task.next) n.update(v, t);
    if (!d.done.empty() && task.done.update(v, t)) {
      complete_task(t);
      if (outcome_ != Outcome::kRunning) return;
    }
  }
  update_alarms(t, v);
  update_score(t, dt, v, false);
  last_t_ = t;
  bus_.set(sig_score_, score_);
  update_hud(t);
}

void ScenarioRuntime::update_alarms(double t, const double* v) {
  const bool ack = ack_pending_;
  ack_pending_ = false;
  for (std::size_t i = 0; i < alarms_.size(); ++i) {
    Alarm& a = alarms_[i];
    const bool cond = a.when.update(v, t);
    if (cond && !a.was) {
      if (!a.on) event(ScenarioEvent::Kind::kAlarmOn, t, static_cast<int>(i));
      a.on = true;
      a.acked = false;  // a new occurrence asks for a new acknowledgement
    }
    if (ack && a.on && !a.acked) {
      a.acked = true;
      event(ScenarioEvent::Kind::kAlarmAck, t, static_cast<int>(i));
    }
    const bool clear = !cond && (!scenario_.alarms[i].latched || a.acked);
    if (a.on && clear) {
      a.on = false;
      event(ScenarioEvent::Kind::kAlarmOff, t, static_cast<int>(i));
    }
    a.was = cond;
  }
}

void ScenarioRuntime::update_score(double t, double dt, const double* v, bool final) {
  if (!scenario_.scoring.present) return;
  double total = scenario_.scoring.initial;
  for (std::size_t i = 0; i < term_eval_.size(); ++i) {
    const dsl::ScoreTermDesc& d = scenario_.scoring.terms[i];
    Term& e = term_eval_[i];
    ScoreTermState& s = terms_[i];
    using K = dsl::ScoreTermDesc::Kind;
    using P = dsl::ScoreTermDesc::Per;
    if (d.kind == K::metric) {
      const double now = bus_.get(e.signal);
      const double measure = d.of == dsl::ScoreTermDesc::Of::increase   ? now - e.start_value
                             : d.of == dsl::ScoreTermDesc::Of::decrease ? e.start_value - now
                                                                        : now;
      s.points = std::isfinite(measure) ? d.points * measure / d.every : 0.0;
    } else {
      const double sign = d.kind == K::penalty ? -1.0 : 1.0;
      // At the end the condition is not updated again (its last value stands).
      const bool on = final ? e.when.value() : e.when.update(v, t);
      if (on) s.seconds += dt;
      double magnitude = 0.0;
      switch (d.per) {
        case P::occurrence:
          if (on && !e.was && !final) ++s.count;
          magnitude = d.points * s.count;
          break;
        case P::second:
          if (on) ++s.count;
          magnitude = d.points * s.seconds;
          break;
        case P::end:
          s.count = final && on ? 1 : 0;
          magnitude = d.points * s.count;
          break;
      }
      if (d.max > 0.0) magnitude = std::min(magnitude, d.max);
      s.points = sign * magnitude;
      if (!final) e.was = on;
    }
    total += s.points;
  }
  score_ = total;
}

const std::string& ScenarioRuntime::title() const {
  if (task_ < 0) return kEmpty;
  return scenario_.tasks[static_cast<std::size_t>(task_)].title;
}

const std::string& ScenarioRuntime::message() const { return message_ ? *message_ : kEmpty; }

void ScenarioRuntime::update_hud(double) {
  std::copy(default_visible_.begin(), default_visible_.end(), visible_.begin());
  std::fill(highlight_.begin(), highlight_.end(), 0u);
  std::fill(blink_.begin(), blink_.end(), 0);
  message_ = nullptr;
  auto set = [](auto& vec, int i, auto value) {
    if (i >= 0 && static_cast<std::size_t>(i) < vec.size()) vec[static_cast<std::size_t>(i)] = value;
  };
  if (task_ >= 0) {
    const Task& task = tasks_[static_cast<std::size_t>(task_)];
    const dsl::TaskDesc& d = scenario_.tasks[static_cast<std::size_t>(task_)];
    for (int g : task.show) set(visible_, g, std::uint8_t{1});
    for (int g : task.hide) set(visible_, g, std::uint8_t{0});
    for (auto [g, rgb] : task.highlight) set(highlight_, g, rgb);
    if (!d.message.empty()) message_ = &d.message;
    // Rules last to first, so the first one written wins every conflict.
    for (std::size_t k = task.rules.size(); k-- > 0;) {
      const Rule& r = task.rules[k];
      if (!r.when.value()) continue;
      for (int g : r.show) set(visible_, g, std::uint8_t{1});
      for (int g : r.hide) set(visible_, g, std::uint8_t{0});
      for (auto [g, rgb] : r.highlight) set(highlight_, g, rgb);
      for (int g : r.blink) set(blink_, g, std::uint8_t{1});
      if (!d.rules[k].message.empty()) message_ = &d.rules[k].message;
    }
  }
  banner_ = BannerState{};
  if (outcome_ == Outcome::kBreakdown && breakdown_ >= 0) {
    const dsl::BreakdownDesc& b = scenario_.breakdowns[static_cast<std::size_t>(breakdown_)];
    banner_ = {true, &b.message, &b.detail, &b.image, dsl::AlarmPriority::danger, true};
    return;
  }
  // A breakdown that does not end the run (ends_run = off) shows its banner while it holds, above
  // every alarm (the first such breakdown written wins).
  for (std::size_t i = 0; i < breakdowns_.size(); ++i) {
    const dsl::BreakdownDesc& b = scenario_.breakdowns[i];
    if (b.ends_run || !breakdowns_[i].value()) continue;
    banner_ = {true, &b.message, &b.detail, &b.image, dsl::AlarmPriority::danger, true};
    return;
  }
  // The most important alarm: higher priority first, then unacknowledged, then file order.
  int best = -1;
  auto rank = [&](std::size_t i) {
    return static_cast<int>(scenario_.alarms[i].priority) * 2 + (alarms_[i].acked ? 0 : 1);
  };
  for (std::size_t i = 0; i < alarms_.size(); ++i)
    if (alarms_[i].on && (best < 0 || rank(i) > rank(static_cast<std::size_t>(best)))) best = static_cast<int>(i);
  if (best >= 0) {
    const dsl::AlarmDesc& a = scenario_.alarms[static_cast<std::size_t>(best)];
    banner_ = {true, &a.message, &a.detail, &a.image, a.priority, !alarms_[static_cast<std::size_t>(best)].acked};
  }
}

}  // namespace hudsim::engine
