// The content check every program runs (dsl/dsl_check.h): the schema and lint checks of dsl plus
// the build check injected here, which runs the physics builders over the tree (the machine in
// its world, or a lone world) and reads the HUD's and the scenario's images, so that hudlint,
// every hudsim command, hudsnap and the scenario runtime refuse the same content with the same
// diagnostics.
#pragma once

#include <exception>
#include <string>
#include <string_view>

#include "dsl/dsl.h"
#include "dsl/dsl_check.h"

namespace hudsim::tools {

// The build check of every program.
dsl::CheckOptions content_checks();

// Loads and checks `path` the one way (dsl::load_and_check with content_checks()). On an error it
// writes every diagnostic to stderr as hudlint prints them, then `<program>: N errors in PATH`,
// and returns false.
bool load_checked(dsl::Session& session, const std::string& path, dsl::ContentTree& tree, std::string_view program);

// A builder's exception (physics::BuildError or a text message) as the build check reports it.
dsl::BuildFinding finding_of(const std::exception& e);

// The session's diagnostics as hudlint prints them, then `<program>: N errors in PATH ...`.
std::string render_refusal(const dsl::Session& session, std::string_view program, const std::string& path);
// Prints render_refusal() to stderr when the session has errors; true when it has none.
bool print_if_errors(const dsl::Session& session, std::string_view program, const std::string& path);

}  // namespace hudsim::tools
