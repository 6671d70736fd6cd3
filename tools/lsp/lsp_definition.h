// Go to definition: from a signal name to its sensor in the machine, from a gauge name to the gauge
// in the HUD layout, from a named condition's use to its `condition <name> = ...`.
#pragma once

#include <cstdint>
#include <optional>

#include "dsl/dsl_diag.h"
#include "tools/lsp/lsp_workspace.h"

namespace hudsim::lsp {

// The source range (in lint.session's sources) that the name at `offset` of the document refers to.
std::optional<dsl::SourceRange> definition_at(const LintResult& lint, uint32_t offset);

}  // namespace hudsim::lsp
