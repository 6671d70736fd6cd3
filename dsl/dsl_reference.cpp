#include "dsl/dsl_reference.h"

#include <fmt/format.h>

#include <set>

#include "dsl/dsl.h"
#include "dsl/dsl_condition.h"
#include "dsl/dsl_editor.h"
#include "dsl/lint_hud.h"

namespace hudsim::dsl {

namespace {

std::string escape(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// Blocks of the file level are named by their key alone ("scenario"), others by their path.
std::string child_title(const std::string& title, const Key& k) {
  bool file_level = title.size() > 5 && title.compare(title.size() - 5, 5, " file") == 0;
  return file_level ? std::string(k.name) : title + "." + std::string(k.name);
}

void section(std::string& out, const Section& s, const std::string& title, std::set<const Section*>& done) {
  out += fmt::format("\n### `{}`\n\n", title);
  if (!s.doc.empty()) out += std::string(s.doc) + "\n\n";
  if (s.keys.empty()) {
    out += "(no keys)\n";
    return;
  }
  out += "| entry | type | cardinality | default | description |\n| --- | --- | --- | --- | --- |\n";
  for (const Key& k : s.keys) {
    std::string type;
    if (k.has_value) type = k.value.describe();
    for (const auto& l : k.labels)
      type += fmt::format("{}`{}`: {}", type.empty() ? "" : "; ", l.name, l.type.describe());
    if (k.section) type += fmt::format("{}block `{}`", type.empty() ? "" : "; ", child_title(title, k));
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", escape(key_form(k)), escape(type), key_cardinality(k),
                       k.default_text.empty() ? "" : "`" + escape(std::string(k.default_text)) + "`", escape(std::string(k.doc)));
  }
  for (const Key& k : s.keys)
    if (k.section && !done.count(k.section)) {
      done.insert(k.section);
      section(out, *k.section, child_title(title, k), done);
    }
}

}  // namespace

std::string generate_reference() {
  std::string out =
      "# hudsim content language reference\n\n"
      "Generated from the schema tables (dsl/schema_*.cpp), the unit table and the diagnostic codes by\n"
      "`cmake --build build --target dsl_reference`. Do not edit by hand.\n\n"
      "Every file starts with `hudsim 1 <kind>`; entries are `key = value`, `key <values> { ... }` or\n"
      "`when <condition> { ... }`, separated by line breaks or `;`. Comments run from `//` to the end of\n"
      "the line. Values: numbers with units (`2.5 m`, `0..2500 rpm`), strings, colours (`#40ff80`, `green`),\n"
      "tuples `(x, y)` (a unit after the tuple applies to each component), lists `[a, b]`, ranges `a..b`,\n"
      "booleans (`on`, `off`, `true`, `false`), names (`engine.speed`) and conditions.\n\n"
      "## Conditions\n\n"
      "| form | meaning |\n| --- | --- |\n"
      "| `x < a`, `<=`, `>`, `>=`, `==`, `!=` | comparison (both sides of one dimension) |\n"
      "| `x in a..b` | range test, ends included |\n"
      "| `abs(x)` | absolute value |\n"
      "| `a and b`, `a or b`, `not a` | logic |\n"
      "| `c for 1 s` | true once `c` has held for the time |\n"
      "| `x > a deadband d` | hysteresis: turns true above a, false again at or below a - d (`<`: a + d; `in`: the range widened by d) |\n"
      "| `enter c1 leave c2` | hysteresis with explicit bounds: true from `c1` until `c2` |\n"
      "| `name` | a named condition (`condition name = ...`) |\n"
      "| `in zone dump`, `in pile pile` | scenarios: the vehicle's position sensor (vehicle.x, vehicle.y) is inside the world's zone or sand pile |\n"
      "| `distance to pile < 3 m` | scenarios: distance from the vehicle's position sensor to the nearest point of the place (0 inside) |\n\n"
      "`for` binds loosest: `a and b for 3 s` holds once `a and b` has held without a break for 3 s.\n"
      "`deadband` follows its comparison on the same line (`x > 2 m deadband 0.1 m for 1 s`).\n\n"
      "### The scenario at run time\n\n"
      "The runtime evaluates the scenario 100 times a second, after the physics and the sensors, in this order:\n"
      "breakdowns (the first that holds ends the run), the goal (ends it: success), the time limits (the\n"
      "scenario's and the task's: time_limit), the current task (its rules, its `next` and its `done`), the\n"
      "alarms, the score, then what the HUD shows.\n\n"
      "- A task's conditions (`done`, its rules, its `next`) start afresh when the task starts, so a hold time\n"
      "  counts from the task's start at the earliest. Breakdowns, alarms, the goal and the score's conditions\n"
      "  run from the start of the run.\n"
      "- When `done` holds, the task is complete and the next one starts at once: the first `next <task> when\n"
      "  <condition>` that holds, else the following task in the file; after the last task the list starts\n"
      "  again at `repeat_from` (and `cycles` counts up), or without it the run ends: goal_missed.\n"
      "- `show` and `hide` of a task last while it is active: when a task starts, every gauge returns to the\n"
      "  layout's own visibility, then the task's `show` and `hide` apply. A rule's show, hide, highlight,\n"
      "  blink and message apply only while its condition holds.\n"
      "- Rules apply in the order written and the first one written wins a conflict (its message takes the\n"
      "  message area; its show, hide or highlight wins on the same gauge).\n"
      "- The HUD's message area shows the task's title and one message: that of the first holding rule (in the\n"
      "  order written) that has a message, else the task's own `message`; a holding rule without a message\n"
      "  does not blank it. The banner slot shows the breakdown that ended the run (its message, detail and\n"
      "  image) or else the most important alarm: danger before warning before info, then unacknowledged\n"
      "  first, then file order.\n"
      "- On repeat the tasks start with fresh conditions; the score and the alarms carry on.\n"
      "- Signals of the runtime, usable in every scenario condition: `time` (s since the start), `task.time`\n"
      "  (s since the current task began), `task.index`, `cycles`, `score`, and per place of the world\n"
      "  `place.<name>.inside` and `place.<name>.distance`.\n"
      "- Scoring: `initial`, plus each penalty (-) and bonus (+): `points` each time its condition begins to\n"
      "  hold (`per = occurrence`), per second it holds (`per = second`), or once if it holds at the end\n"
      "  (`per = end`), capped at `max`; plus each metric: `points` per `every` of its signal's final value,\n"
      "  increase or decrease. The run passes when it reaches the goal with a score >= `pass`.\n"
      "- Alarms: while the condition holds the alarm is on and blinks until acknowledged (the `alarm_ack`\n"
      "  control); an auto-clearing alarm goes off when its condition stops holding, a `latched` one only\n"
      "  once it is acknowledged and clear. A new occurrence asks for a new acknowledgement. One press\n"
      "  acknowledges every alarm that is on.\n"
      "- Each of these rules is pinned by a golden trace, a scripted signal timeline run through the runtime\n"
      "  and compared with a checked-in trace, in tests/engine/scenario_golden/: 001_for_binds_loosest,\n"
      "  002_show_hide_last_while_task, 003_repeat, 004_rule_order, 005_message_area, 006_alarms,\n"
      "  007_breakdown_ends_run (each case's opening comment says what it pins and why its trace is right).\n\n";
  for (Kind kind : all_kinds()) {
    out += fmt::format("## `hudsim 1 {}`\n", kind_name(kind));
    std::set<const Section*> done;
    const Section& file = file_section(kind);
    // Leave out test-only fragments (their names start with "test_").
    Section visible = kind_section(kind);
    std::vector<Key> keys;
    std::set<std::string_view> hidden;
    for (const Fragment* f : fragments(kind))
      if (f->name.rfind("test_", 0) == 0)
        for (const Key& k : f->keys) hidden.insert(k.name);
    for (const Key& k : visible.keys)
      if (!hidden.count(k.name)) keys.push_back(k);
    visible.keys = keys;
    visible.doc = "The top-level block.";
    Section top = file;
    top.doc = "The file: imports and the one top-level block.";
    for (Key& k : top.keys)
      if (k.section) k.section = &visible;
    done.insert(&visible);
    section(out, top, std::string(kind_name(kind)) + " file", done);
    section(out, visible, kind_name(kind), done);
    out += "\n";
  }
  out += "## Units\n\nValues are converted to SI when loaded. Units combine: `km/h`, `N m`, `L/min`, `m^3`, `kg/m^3`.\n\n";
  out += "| unit | SI value of 1 unit | dimension | name |\n| --- | --- | --- | --- |\n";
  for (const auto& u : unit_table())
    out += fmt::format("| `{}` | {:.10g} {} | {} | {} |\n", u.name, u.factor, u.dim.si_unit(), u.dim.name(), u.doc);
  out += "\n## Limits\n\n"
         "Content beyond these limits is refused with an error at its location (E026 unless named), so that no\n"
         "input can make a program crash or run out of memory.\n\n"
         "| limit | value | what counts |\n| --- | --- | --- |\n";
  out += fmt::format("| file size | {} MB | bytes of one source file |\n", kMaxFileSize >> 20);
  out += fmt::format("| nesting | {} levels | blocks in blocks; in one expression: parentheses, tuples, lists, `not`, unary `-` |\n",
                     kMaxNesting);
  out += fmt::format("| terms | {} | operands of `and` and `or` in one expression, all parentheses together |\n", kMaxTerms);
  out += fmt::format("| errors per file | {} | syntax errors of one file, the lexer's and the parser's together: reading stops there, with a note, and the file is not checked further (a run of unexpected bytes is one error) |\n",
                     kMaxErrorsPerFile);
  out += fmt::format("| condition depth | {} levels | nested sub-conditions of a compiled condition, through the bodies of the named conditions it uses |\n",
                     kMaxConditionDepth);
  out += fmt::format("| condition size | {} operations | operations of one compiled condition, its named conditions included (each named condition is compiled once and shared by its uses) |\n",
                     kMaxConditionNodes);
  out += fmt::format("| whole numbers | {:.0f}..{:.0f} | every integer setting (E025); a key may narrow it (see its type) |\n",
                     kIntegerMin, kIntegerMax);
  out += fmt::format("| number format | {} characters | the width and the precision of a gauge's `format` and `label_format` (`{{:8.2f}}`: 8 and 2) |\n",
                     kMaxFormatWidth);
  out += fmt::format("| tick step | {:g} of the range | `ticks` and `minor` against the larger magnitude of the range's ends (finer steps cannot be told apart) |\n",
                     kMinTickStepRelative);
  out += fmt::format("| bodies | {} | bodies of one mechanism |\n", kMaxBodies);
  out += fmt::format("| loop coordinates | {} | velocity coordinates of a mechanism with cut joints, solved with dense matrices; open trees have no limit |\n",
                     kMaxLoopCoordinates);
  out += fmt::format("| sand cells | {:.0f} million | cells of the sand height field (`cell` against the field's size) |\n",
                     kMaxSandCells / 1e6);
  out += "\nStrings hold printable UTF-8 text: a NUL byte, another control character (other than a tab) or bytes\n"
         "that are not UTF-8 inside a string are errors (E055); write a line break as `\\n`. A UTF-8 byte-order\n"
         "mark at the start of a file is accepted. An import or a file setting must name a regular file within\n"
         "the file size limit: a folder, a device or a larger file is E056.\n";
  out += "\n## Diagnostics\n\n| code | meaning |\n| --- | --- |\n";
  for (const auto& c : diagnostic_codes()) out += fmt::format("| {} | {} |\n", c.code, escape(c.title));
  return out;
}

}  // namespace hudsim::dsl
