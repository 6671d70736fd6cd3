// hudlint's language server (`hudlint --lsp`): the Language Server Protocol 3.17 over a byte
// stream, for live diagnostics, hover and completion in the author's editor.
//
// Lifecycle: initialize (the position encoding is negotiated: utf-8 when the client offers it, else
// utf-16), initialized, ..., shutdown, exit (exit code 0 after shutdown, 1 without).
// Documents: didOpen, didChange (full or incremental), didSave, didClose; each open document is
// linted as hudlint lints a file given to it, from the editor's text of every open document (an
// open import's unsaved text wins over the disk). A change relints the open documents that read the
// changed file, then publishDiagnostics goes to each file whose diagnostics changed (an import's
// diagnostics go to the imported file's URI; a file linted by several open documents gets the union).
// Requests: textDocument/hover, textDocument/completion, textDocument/definition (lsp_hover.h,
// lsp_completion.h, lsp_definition.h).
// Robustness: malformed JSON answers -32700, a request without a method -32600, an unknown method
// -32601, bad parameters -32602, a request before initialize -32002, and after shutdown -32600;
// an exception in a handler answers -32603; nothing a client sends stops the server but `exit`.
#pragma once

#include <istream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "tools/lsp/lsp_diagnostics.h"
#include "tools/lsp/lsp_workspace.h"

namespace hudsim::lsp {

class Server {
 public:
  // `checks`: the builders' checks (tools/content_check.h), run when a document is opened or saved.
  explicit Server(dsl::CheckOptions checks = {}) { workspace_.set_checks(std::move(checks)); }
  // Handles one message; returns what to send, in order. Lints caused by document notifications
  // wait for flush() (a request flushes first), so that a burst of changes is linted once.
  std::vector<nlohmann::json> handle(const nlohmann::json& message);
  // Handles one message body: JSON text (malformed: a -32700 error).
  std::vector<nlohmann::json> handle_text(const std::string& body);
  // Lints the documents changed since the last flush and returns their publishDiagnostics.
  std::vector<nlohmann::json> flush();
  bool has_pending() const { return !pending_.empty() || !stale_.empty(); }

  bool exit_requested() const { return exit_; }
  int exit_code() const { return shutdown_ ? 0 : 1; }
  const Workspace& workspace() const { return workspace_; }
  PositionEncoding encoding() const { return options_.encoding; }

 private:
  using json = nlohmann::json;
  json request(const std::string& method, const json& params);
  void notification(const std::string& method, const json& params, std::vector<json>& out);
  json initialize(const json& params);
  json hover(const json& params);
  json completion(const json& params);
  json definition(const json& params);
  void changed(const std::string& path);  // relint the open documents that read `path`
  json merged(const std::string& uri) const;  // the diagnostics of `uri` over every open document's lint
  Document& document(const json& params);

  Workspace workspace_;
  DiagnosticOptions options_;
  bool initialized_ = false, shutdown_ = false, exit_ = false;
  std::set<std::string> pending_;  // open documents to relint
  std::set<std::string> pending_build_;  // ... of them, those to check with the builders too (opened, saved)
  std::set<std::string> stale_;    // URIs to publish again (a closed document's lint reported on them)
  // What each open document's lint says about each URI, and what was last published per URI.
  std::map<std::string, std::map<std::string, json>> contributions_;
  std::map<std::string, std::string> published_;
};

// Reads framed messages from `in` and writes the answers to `out` until `exit` or the end of the
// input; returns the exit code (0 after shutdown, 1 otherwise).
int serve(std::istream& in, std::ostream& out, dsl::CheckOptions checks = {});

}  // namespace hudsim::lsp
