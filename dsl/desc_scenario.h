// Typed description of a scenario (`hudsim 1 scenario`): tasks, conditions, breakdowns, goal,
// limits. Plain data in SI units, filled by dsl/schema_scenario.cpp. Conditions are compiled
// programs (dsl/dsl_condition.h): bind their signals once, evaluate without allocating.
#pragma once

#include <cstdint>
#include <string>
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

// A rule inside a task: while `when` holds, show / hide / highlight gauges and show a message.
struct RuleDesc {
  ConditionProgram when;
  std::vector<std::string> show, hide;
  std::vector<HighlightDesc> highlight;
  std::string message;
  SourcePos pos;
};

struct TaskDesc {
  std::string name;   // identifier (reports, hudlint)
  std::string title;  // instruction shown to the trainee
  std::vector<std::string> show, hide;  // gauges visible while the task is active
  std::vector<HighlightDesc> highlight;
  std::vector<RuleDesc> rules;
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

struct NamedConditionDesc {
  std::string name;
  ConditionProgram condition;
};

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

  bool empty() const { return tasks.empty(); }
};

}  // namespace hudsim::dsl
