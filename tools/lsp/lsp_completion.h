// Completion at the cursor, from what is written before it on its line:
//   at the start of an entry        the keys of the enclosing block (from the schema; keys that may
//                                   appear once and are already there are left out)
//   after when/and/or/not/enter/leave/abs(, or `=` of a signal or condition key
//                                   the signals of the machine's sensor catalogue (and in a scenario
//                                   its runtime signals, places and named conditions)
//   after a number (or a tuple of numbers)
//                                   units, those of the expected dimension first (the key's, or the
//                                   compared signal's, with the signal's own display unit)
//   after `=` of a choice, on/off or colour key
//                                   its values
//   as a label named gauge(s)       the gauges of the scenario's HUD (show, hide, highlight, blink)
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "tools/lsp/lsp_text.h"
#include "tools/lsp/lsp_workspace.h"

namespace hudsim::lsp {

// A CompletionList for byte offset `offset` of `doc`, whose lint is `lint` (of the same text).
nlohmann::json completion_at(const Document& doc, const LintResult& lint, uint32_t offset, PositionEncoding enc);

}  // namespace hudsim::lsp
