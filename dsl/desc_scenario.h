// Typed description of a scenario (`hudsim 1 scenario`): tasks, conditions, breakdowns, goal,
// limits. Plain data in SI units, filled by dsl/schema_scenario.cpp. Conditions are compiled
// programs (dsl/dsl_condition.h): bind their signals once, evaluate without allocating.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_condition.h"

namespace hudsim::dsl {

// Where something was written (for run-time messages that point back at content).
struct SourcePos {
  std::string file;
  int line = 0, column = 0;
};

enum class HighlightStyle { color, blink };

// "Highlight gauge G in colour C" (while the enclosing rule or task is active).
struct HighlightDesc {
  std::string gauge;       // a gauge name of the scenario's HUD
  uint32_t rgb = 0x40ff80; // 0xRRGGBB
  bool blink = false;
};

// A rule inside a task: while `when` holds, show / hide / highlight gauges and show a message;
// a cue (a named sound) plays once each time the condition begins to hold.
struct RuleDesc {
  ConditionProgram when;
  std::vector<std::string> show, hide;
  std::vector<HighlightDesc> highlight;
  std::string message;
  std::string cue;
  SourcePos pos;
};

// Where a task goes when it is done: `next <task> when <condition>` (the first that holds wins;
// none holds, or none written: the next task in the file).
struct NextDesc {
  std::string task;
  int index = -1;  // index into ScenarioDesc::tasks
  ConditionProgram when;
  SourcePos pos;
};

struct TaskDesc {
  std::string name;   // identifier (reports, hudlint)
  std::string title;  // instruction shown to the trainee
  std::vector<std::string> show, hide;  // gauges visible while the task is active
  std::vector<HighlightDesc> highlight;
  std::vector<RuleDesc> rules;
  std::vector<NextDesc> next;
  std::string message;    // shown in the HUD's message area for the whole task (below the title)
  std::string cue;        // a named sound played when the task begins
  ConditionProgram done;  // the task is finished when this holds (empty: never)
  bool advances_goal = false;  // finishing the task moves the scenario toward its goal
  double time_limit = 0.0;     // s; 0 = none
  SourcePos pos;
};

struct BreakdownDesc {
  std::string name;
  ConditionProgram when;
  std::string message;   // banner text
  std::string detail;    // second line
  std::string image;     // resolved path of an icon, empty for none
  bool ends_run = true;  // a breakdown ends the run (exit code 1)
  SourcePos pos;
};

enum class AlarmPriority { info, warning, danger };

// An alarm: while `when` holds it is active and drawn in the HUD's banner slot in its priority's
// colour, blinking until acknowledged (the alarm_ack control). An auto-clearing alarm goes away
// when its condition stops holding; a latched one stays until it is acknowledged and clear.
struct AlarmDesc {
  std::string name;
  ConditionProgram when;
  AlarmPriority priority = AlarmPriority::warning;
  std::string message, detail, image;
  bool latched = false;
  SourcePos pos;
};

// A term of the score. Penalties subtract and bonuses add `points` per occurrence (each time the
// condition begins to hold), per second it holds, or once when it holds at the end of the run;
// `max` caps the term's total (0: no cap). A metric adds points * (measure / every) at the end,
// where the measure is the signal's final value, its increase or its decrease over the run.
struct ScoreTermDesc {
  enum class Kind { penalty, bonus, metric } kind = Kind::penalty;
  enum class Per { occurrence, second, end } per = Per::occurrence;
  enum class Of { value, increase, decrease } of = Of::value;
  std::string name;
  ConditionProgram when;   // penalty, bonus
  std::string signal;      // metric
  double points = 0.0;
  double every = 1.0;      // metric: SI amount of the signal that earns `points`
  std::string every_text;  // as written, for reports ("100 kg")
  double max = 0.0;
  SourcePos pos;
};

struct ScoringDesc {
  bool present = false;
  double initial = 0.0;
  double pass = 0.0;       // the run passes when it succeeds with a score >= pass
  std::vector<ScoreTermDesc> terms;
};

struct NamedConditionDesc {
  std::string name;
  ConditionProgram condition;
};

// The signals the scenario runtime publishes itself (besides the machine's sensors and the places'
// place.<name>.inside / place.<name>.distance): usable in every scenario condition.
struct ScenarioSignal {
  std::string_view name;
  Dim dim;
  double lo, hi;  // SI
  std::string_view unit, doc;
};
std::span<const ScenarioSignal> scenario_signals();

struct ScenarioDesc {
  std::string name;
  std::string source_file;
  std::string machine_file, world_file, hud_file;  // resolved imports
  ConditionProgram goal;
  double time_limit = 0.0;   // s; 0 = none
  double fuel_start = 1.0;   // fraction of the tank at start
  int repeat_from = -1;      // after the last task, start again at this task index (-1: stop)
  std::vector<NamedConditionDesc> conditions;
  std::vector<TaskDesc> tasks;
  std::vector<BreakdownDesc> breakdowns;
  std::vector<AlarmDesc> alarms;
  ScoringDesc scoring;

  bool empty() const { return tasks.empty(); }
};

}  // namespace hudsim::dsl
