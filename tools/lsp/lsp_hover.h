// Hover: what the schema says about the key under the cursor (its form, documentation, type, unit,
// default and cardinality), what the machine's sensor catalogue says about a signal name (its doc,
// unit and declared range), and the SI value of a number with a unit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "tools/lsp/lsp_workspace.h"

namespace hudsim::lsp {

struct HoverText {
  std::string markdown;
  uint32_t begin = 0, end = 0;  // the byte range of the document it is about
};

// The hover at a byte offset of the document linted in `lint` (its own text); nothing when the
// offset is on no key, signal or number.
std::optional<HoverText> hover_at(const LintResult& lint, uint32_t offset);

}  // namespace hudsim::lsp
