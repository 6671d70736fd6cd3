// One checking path for every program: what hudlint passes loads and runs, and every program
// refuses content with errors with the same diagnostics, printed the same way.
//
// Why the build checks are injected, not copied into dsl: the physics builders (mb_model.cpp,
// machine.cpp, hydraulics, vehicle, contact, sand, sensors) hold about 130 checks of the
// descriptions, and some of them can only be answered by running physics: the initial assembly of
// the closed loops (a Gauss-Newton solve), reading a height map or a mesh with OpenCV or assimp,
// the mass scale of a loop. A second implementation in dsl would drift from the builders, and dsl
// may not depend on physics (DESIGN.md). So the builders stay the one implementation: they throw
// one structured, located error (physics::BuildError, carrying a BuildFinding below: the entry's
// SourceRef, the key the finding is about, related notes), and the programs inject a "build check"
// into the load through CheckOptions: a callback that runs the builders over the lowered tree and
// hands their findings back. dsl turns a finding into a Diagnostic at the key's source range
// (report_finding). dsl itself still knows no physics; a program that passes no callback (a test
// of dsl alone) gets the schema and lint checks only.
//
// The one load-and-check function is load_and_check(): load_any, then the lints, then the build
// check, each stage only over a tree the previous stages left without errors. hudlint, every hudsim
// command, hudsnap and the scenario runtime's loader call it (tools/content_check.h gives them the
// physics and HUD checks).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/desc_mechanism.h"  // SourceRef
#include "dsl/dsl_session.h"

namespace hudsim::dsl {

// A finding of a builder about the description of one entry. `where` is the entry (its block's
// SourceRef, as the lowering recorded it); `key` names the property the finding is about
// ("inertia", "position", "stiffness"; empty: the entry as a whole). Related entries (the other
// joints of a loop, the body a joint names) are notes.
struct BuildNote {
  SourceRef where;
  std::string key;
  std::string text;
};
struct BuildFinding {
  std::string code = "E041";  // see diagnostic_codes(): E041 entry, E042 joint graph, E043 assembly, ...
  SourceRef where;
  std::string key;
  std::string message;
  std::vector<BuildNote> notes;
  std::string help;
  std::string file;  // a file the finding is about when `where` names none (e.g. the machine file)
};

// Turns a builder's text message into a finding: "path:line:col: message" or "path: message"
// (the form of the builders' std::invalid_argument / std::runtime_error messages).
BuildFinding finding_from_message(std::string_view message, std::string_view code = "E041");

// The source range a SourceRef points at: the entry that starts there (its key word), or, with a
// key, that key's entry in its block (its value). Invalid when the file is not in the session.
SourceRange range_of(const Session& session, const SourceRef& where, std::string_view key = {});

// Reports a finding as an error at its key's range, with its notes located the same way.
Diagnostic& report_finding(Session& session, const BuildFinding& finding);

// The build check a program injects: runs the builders over a tree that loaded and linted
// cleanly, appending what they refuse.
using BuildCheck = std::function<void(const Session& session, const ContentTree& tree, int root,
                                      std::vector<BuildFinding>& findings)>;
struct CheckOptions {
  BuildCheck build;  // empty: schema and lint checks only
};

// Reports every number of a parsed file that is infinite or NaN after its unit's arithmetic
// (E040, at the literal). Session::load calls it after parsing.
void check_finite_numbers(Diagnostics& diags, const File& file);

// The one load-and-check function: loads `path` (any kind, with its imports), lowers it, runs the
// lints and then the build check. Returns the loaded index (-1 when unreadable); the file is good
// when session.diags has no errors afterwards.
int load_and_check(Session& session, const std::string& path, ContentTree& tree, const CheckOptions& checks);

// Runs the lints and the build check over a tree loaded by load_any (used by load_and_check and by
// hudlint, which loads several files into one session).
void check_tree(Session& session, const ContentTree& tree, int root, const CheckOptions& checks);

}  // namespace hudsim::dsl
