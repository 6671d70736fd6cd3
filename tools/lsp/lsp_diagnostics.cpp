#include "tools/lsp/lsp_diagnostics.h"

#include <fmt/format.h>

namespace hudsim::lsp {

using nlohmann::json;

json range_json(const dsl::SourceFile& file, uint32_t begin, uint32_t end, PositionEncoding enc) {
  const Position a = position_of(file.text, file.line_starts, begin, enc);
  const Position b = position_of(file.text, file.line_starts, end < begin ? begin : end, enc);
  return {{"start", {{"line", a.line}, {"character", a.character}}}, {"end", {{"line", b.line}, {"character", b.character}}}};
}

namespace {
const char* note_prefix(const dsl::DiagNote& n) { return n.kind == dsl::DiagNote::Kind::Help ? "help" : "note"; }
}  // namespace

std::map<std::string, json> diagnostics_by_uri(const Workspace& workspace, const std::string& root_uri, const LintResult& lint,
                                               const DiagnosticOptions& options) {
  const dsl::SourceManager& sources = lint.session.sources;
  // The URI of each source file, looked up once.
  std::vector<std::string> uris(static_cast<size_t>(sources.size()));
  for (int i = 0; i < sources.size(); ++i) uris[static_cast<size_t>(i)] = workspace.uri_of(sources.file(i).path);
  const Document* root = workspace.find(root_uri);
  auto located = [&](const dsl::SourceRange& r) { return r.valid() && r.file < sources.size(); };

  std::map<std::string, json> out;
  out[root_uri] = json::array();
  for (const dsl::Diagnostic* d : lint.session.diags.sorted()) {
    json item;
    std::string uri;
    if (located(d->range)) {
      const dsl::SourceFile& f = sources.file(d->range.file);
      uri = uris[static_cast<size_t>(d->range.file)];
      item["range"] = range_json(f, d->range.begin, d->range.end, options.encoding);
    } else {
      // A file that could not be read: said at the start of the file named, or of the document.
      uri = d->file.empty() || (root && d->file == root->path) ? root_uri : workspace.uri_of(d->file);
      item["range"] = {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}};
    }
    item["severity"] = d->severity == dsl::Severity::Error ? 1 : 2;
    item["code"] = d->code;
    item["source"] = "hudlint";
    std::string message = d->message;
    json related = json::array();
    for (const dsl::DiagNote& n : d->notes) {
      if (options.related_information && located(n.range)) {
        related.push_back({{"location",
                            {{"uri", uris[static_cast<size_t>(n.range.file)]},
                             {"range", range_json(sources.file(n.range.file), n.range.begin, n.range.end, options.encoding)}}},
                           {"message", fmt::format("{}: {}", note_prefix(n), n.text)}});
        continue;
      }
      message += fmt::format("\n{}: {}", note_prefix(n), n.text);
      if (located(n.range)) {
        int line = 0, col = 0;
        const dsl::SourceFile& f = sources.file(n.range.file);
        f.line_col(n.range.begin, line, col);
        message += fmt::format(" ({}:{}:{})", f.path, line, col);
      }
    }
    item["message"] = message;
    if (!related.empty()) item["relatedInformation"] = std::move(related);
    out[uri].push_back(std::move(item));
  }
  return out;
}

}  // namespace hudsim::lsp
