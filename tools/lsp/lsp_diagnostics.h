// hudlint's diagnostics as the protocol's Diagnostic objects: a range in the file they are about
// (an import's diagnostics go to the imported file's URI), severity, code, source "hudlint", the
// message, and the notes: a located note becomes relatedInformation when the client takes it, the
// others (and all, when it does not) follow the message as "note: ..." and "help: ..." lines.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/lsp/lsp_text.h"
#include "tools/lsp/lsp_workspace.h"

namespace hudsim::lsp {

struct DiagnosticOptions {
  PositionEncoding encoding = PositionEncoding::Utf16;
  bool related_information = true;
};

// The diagnostics of the lint of open document `root_uri`, by the URI of the file each is in
// (each value a JSON array). `root_uri` always has an entry, possibly empty.
std::map<std::string, nlohmann::json> diagnostics_by_uri(const Workspace& workspace, const std::string& root_uri,
                                                         const LintResult& lint, const DiagnosticOptions& options);

// An LSP Range of a byte range in a loaded source file.
nlohmann::json range_json(const dsl::SourceFile& file, uint32_t begin, uint32_t end, PositionEncoding enc);

}  // namespace hudsim::lsp
