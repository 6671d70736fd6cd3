// hudlint's engine: checks beyond the schema, run over loaded content trees, plus the driver
// used by tools/hudlint.cpp (kept here so tests call it directly).
//
// Checks register themselves from their own files dsl/lint_<area>.cpp:
//   static const bool registered = register_lint("scenario", [](LintContext& c) { ... });
// A check reads the typed descriptions of the tree (c.tree) and reports through c.session.diags,
// locating findings with c.session (Session::range_at turns file:line:col into a range).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/dsl_check.h"
#include "dsl/dsl_session.h"

namespace hudsim::dsl {

struct LintContext {
  Session& session;
  const ContentTree& tree;  // the lowered tree (parts absent for a lone machine/world/hud)
  int root = -1;            // Session::loaded index of the linted file
  // The signal catalogue of the tree as a lookup, for interval analysis.
  SignalInfo signal(std::string_view name) const;
};

using LintCheck = std::function<void(LintContext&)>;
bool register_lint(std::string_view name, LintCheck check);
// Runs every registered check (ordered by name) over one tree.
void run_lints(LintContext& context);

struct LintOptions {
  bool strict = false;      // warnings count as errors
  int max_warnings = -1;    // more warnings than this: exit code 1 (-1: no limit)
  std::string format = "text";  // text | json | sarif
  // Files a folder run leaves out: glob patterns (fnmatch) matched against the path below the
  // folder and against the file name ("drafts/*", "*_old.hud").
  std::vector<std::string> exclude;
  // The build check the program injects (dsl/dsl_check.h): hudlint passes the physics and HUD
  // builders' checks, so that what it passes loads and runs.
  CheckOptions checks;
  // The program ends after the check: the loaded files and their trees are left for the process's
  // exit to release (freeing the syntax tree of a 20,000-body machine costs ~12 ms).
  bool leave_to_exit = false;
};

// Lints files and folders (folders: every *.machine, *.world, *.hud, *.scenario, *.controls inside).
// Writes the report to `out` and a one-line summary to `summary`. Returns the exit code:
// 0 no errors (and warnings within --max-warnings), 1 errors found, 2 could not run.
int run_hudlint(const std::vector<std::string>& paths, const LintOptions& options, std::string& out,
                std::string& summary);

}  // namespace hudsim::dsl
