// The scenario runtime: an engine system that executes a scenario (dsl/desc_scenario.h) over the
// signal bus at its own rate (e.g. 100 Hz), after the physics and the sensors of each step.
//
// What it does, in this order, at every update (t = the time at the end of the step just run):
//   1. publishes its own signals: time, task.time, task.index, cycles, score, and for every place of
//      the world (zones and sand piles) place.<name>.inside and place.<name>.distance from the
//      vehicle's position sensor (vehicle.x, vehicle.y);
//   2. breakdowns: the first (in file order) whose condition holds ends the run (outcome breakdown);
//   3. the goal: when it holds the run ends (outcome success);
//   4. the time limits: the scenario's (outcome time_limit) and the current task's (also time_limit);
//   5. the current task: its rules, its `next` conditions and its done condition are evaluated; when
//      done holds the task is complete and the next one starts at the same update (its conditions
//      are evaluated from the next update on). The next task is the first `next` whose condition
//      holds, else the following task in the file; after the last one the list starts again at
//      repeat_from (cycles + 1) or, without it, the run ends (outcome goal_missed);
//   6. alarms (priority, latched or auto-clearing, acknowledged by the alarm_ack control);
//   7. scoring (penalties, bonuses, metrics);
//   8. the HUD state: gauge visibility, highlights, blinks, the message area and the banner.
//
// Semantics (the reference, dsl/REFERENCE.md, states the same):
//   - Conditions keep state (hold times, hysteresis). A task's conditions (done, rules, next) restart
//     when the task starts, so `for 1 s` counts from the task's start at the earliest; breakdowns,
//     alarms, the goal and the score's conditions run from the start of the run.
//   - `a and b for 3 s` holds once (a and b) has held without a break for 3 s: `for` binds loosest.
//   - show / hide of a task last while the task is active: when a task starts, every gauge returns
//     to the layout's own visibility and the new task's show and hide apply. A rule's show, hide,
//     highlight and message apply only while its condition holds.
//   - Rules of one task apply in the order written and the first one written wins a conflict: its
//     message takes the message area, its show/hide/highlight win on the same gauge.
//   - The message area shows the task's title and one message: that of the first holding rule that
//     has a message, else the task's own message.
//   - On repeat, the tasks start again with fresh conditions; the score and the alarms carry on.
//   - One alarm_ack press acknowledges every alarm that is on; the banner ranks alarms by priority,
//     then unacknowledged first, then file order.
// Each of these is pinned by a golden trace in tests/engine/scenario_golden/ (scenario_golden_test.cpp).
// Evaluation does not allocate (the event log is reserved up front; events beyond it are counted).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/desc_hud.h"
#include "dsl/desc_scenario.h"
#include "dsl/desc_world.h"
#include "engine/engine_scheduler.h"
#include "engine/engine_signals.h"

namespace hudsim::engine {

enum class Outcome : std::uint8_t { kRunning, kSuccess, kBreakdown, kTimeLimit, kGoalMissed };
// "running", "success", "breakdown", "time_limit", "goal_missed"
std::string_view outcome_name(Outcome o);

// One task's stay: when it began and ended, whether its done condition ended it.
struct TaskSpan {
  int task = -1;
  int cycle = 0;
  double start = 0.0, end = -1.0;  // s; end < 0: still running
  bool completed = false;
};

// Something the runtime did, for the report and the sound (cues).
struct ScenarioEvent {
  enum class Kind : std::uint8_t { kTaskStart, kTaskDone, kCue, kAlarmOn, kAlarmAck, kAlarmOff, kEnd };
  Kind kind = Kind::kTaskStart;
  double t = 0.0;
  int index = -1;  // task, alarm, or (kCue) the index into cue_names()
};

// The banner the HUD draws: a breakdown (after the run ended in one, or while one with ends_run = off
// holds) or else the most important alarm.
struct BannerState {
  bool active = false;
  const std::string* text = nullptr;
  const std::string* detail = nullptr;
  const std::string* image = nullptr;
  dsl::AlarmPriority priority = dsl::AlarmPriority::warning;
  bool blink = false;  // unacknowledged (a breakdown always blinks)
};

// The score so far, term by term.
struct ScoreTermState {
  int count = 0;         // occurrences (penalty / bonus per occurrence), updates held otherwise
  double seconds = 0.0;  // time the condition held
  double points = 0.0;   // signed contribution to the score
};

class ScenarioRuntime final : public System {
 public:
  // Registers the runtime's signals on the bus (which must still be open) and binds every condition
  // to the bus. Throws SignalBindError naming a signal of the scenario that the machine does not
  // publish. `hud` names the gauges of show / hide / highlight (may be empty: no HUD state).
  ScenarioRuntime(const dsl::ScenarioDesc& scenario, const dsl::WorldDesc& world, const dsl::HudLayout& hud,
                  SignalBus& bus, std::size_t max_events = 100000);

  // One update at the end of step ctx.step; when the run ends it sets *ctx.stop.
  void update(const StepContext& ctx) override;
  // Call every step (a cheap per-step system): latches the alarm_ack edge, so no press is missed
  // between two updates.
  void note_controls(const Controls& c) { ack_pending_ = ack_pending_ || c.alarm_ack; }

  // Previews (hudsnap --task): make `index` the current task with fresh conditions, then evaluate its
  // rules over the bus at time t and update the HUD state only (no breakdowns, goal, limits, alarms
  // or score).
  void enter_task(int index, double t);
  void preview(double t);

  // Ends the run now with this outcome (used when the physics fails or the duration runs out:
  // kGoalMissed if the goal was not reached). Finalises the score. Does nothing after an end.
  void finish(double t, Outcome outcome);

  const dsl::ScenarioDesc& scenario() const { return scenario_; }
  Outcome outcome() const { return outcome_; }
  bool ended() const { return outcome_ != Outcome::kRunning; }
  double end_time() const { return end_time_; }
  int breakdown() const { return breakdown_; }  // index into scenario().breakdowns, -1 none
  int task() const { return task_; }            // current task index (-1 before the first update)
  double task_start() const { return task_start_; }
  int cycles() const { return cycles_; }
  int tasks_completed() const { return completed_; }
  double score() const { return score_; }
  bool passed() const;
  std::span<const ScoreTermState> score_terms() const { return terms_; }
  std::span<const TaskSpan> timeline() const { return spans_; }
  std::span<const ScenarioEvent> events() const { return events_; }
  std::size_t dropped_events() const { return dropped_; }
  const std::vector<std::string>& cue_names() const { return cue_names_; }

  // HUD state, one entry per gauge of the layout.
  std::span<const std::uint8_t> visible() const { return visible_; }
  std::span<const std::uint32_t> highlight_rgb() const { return highlight_; }  // 0 = none, else 0x01RRGGBB
  std::span<const std::uint8_t> blinking() const { return blink_; }
  const std::string& title() const;    // the current task's title (empty before the first update)
  const std::string& message() const;  // the message area's message (may be empty)
  const BannerState& banner() const { return banner_; }
  // Alarm states (file order).
  bool alarm_on(std::size_t i) const { return alarms_[i].on; }
  bool alarm_acknowledged(std::size_t i) const { return alarms_[i].acked; }

 private:
  struct Rule {
    dsl::ConditionEvaluator when;
    std::vector<int> show, hide;
    std::vector<std::pair<int, std::uint32_t>> highlight;  // gauge, 0x01RRGGBB
    std::vector<int> blink;
    int cue = -1;
    bool was = false;
  };
  struct Task {
    dsl::ConditionEvaluator done;
    std::vector<dsl::ConditionEvaluator> next;
    std::vector<Rule> rules;
    std::vector<int> show, hide;
    std::vector<std::pair<int, std::uint32_t>> highlight;
    int cue = -1;
  };
  struct Alarm {
    dsl::ConditionEvaluator when;
    bool on = false, acked = false, was = false;
  };
  struct Term {
    dsl::ConditionEvaluator when;
    SignalId signal;
    double start_value = 0.0;
    bool was = false;
  };
  struct Place {
    double x0, x1, y0, y1;
    SignalId inside, distance;
  };

  void run(double t);
  void bind(dsl::ConditionEvaluator& ev, const dsl::ConditionProgram& p, const std::string& what);
  int gauge(const std::string& name) const;
  int cue(const std::string& name);
  void start_task(int index, double t);
  void complete_task(double t);
  void end(double t, Outcome o, int breakdown = -1);
  void event(ScenarioEvent::Kind k, double t, int index);
  void update_alarms(double t, const double* v);
  void update_score(double t, double dt, const double* v, bool final);
  void update_hud(double t);
  void publish(double t);

  const dsl::ScenarioDesc& scenario_;
  const dsl::HudLayout& hud_;
  SignalBus& bus_;
  std::vector<std::string> cue_names_;
  std::vector<Task> tasks_;
  std::vector<dsl::ConditionEvaluator> breakdowns_;
  dsl::ConditionEvaluator goal_;
  std::vector<Alarm> alarms_;
  std::vector<Term> term_eval_;
  std::vector<ScoreTermState> terms_;
  std::vector<Place> places_;
  SignalId sig_time_, sig_task_time_, sig_task_index_, sig_score_, sig_cycles_, sig_x_, sig_y_;
  bool has_position_ = false;

  Outcome outcome_ = Outcome::kRunning;
  double end_time_ = -1.0;
  int breakdown_ = -1;
  int task_ = -1;
  double task_start_ = 0.0;
  int cycles_ = 0;
  int completed_ = 0;
  double score_ = 0.0;
  double last_t_ = 0.0;
  bool started_ = false;
  bool ack_pending_ = false;

  std::vector<std::uint8_t> default_visible_, visible_, blink_;
  std::vector<std::uint32_t> highlight_;
  const std::string* message_ = nullptr;
  BannerState banner_;
  std::vector<TaskSpan> spans_;
  std::vector<ScenarioEvent> events_;
  std::size_t dropped_ = 0;
};

}  // namespace hudsim::engine
