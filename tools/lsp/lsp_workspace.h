// The language server's view of the author's files: the documents open in the editor (their
// unsaved text wins over the disk, also when another file imports them) and, per open document, the
// result of linting it as hudlint would (its Session, with every file it pulled in).
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dsl/dsl_check.h"
#include "dsl/dsl_session.h"
#include "tools/lsp/lsp_text.h"

namespace hudsim::lsp {

struct Document {
  std::string uri;
  std::string path;  // uri_to_path(uri): what imports resolve to and diagnostics name
  Text text;
  int version = 0;
};

// One open document linted as the root of its tree (a scenario with its machine, world and HUD).
struct LintResult {
  dsl::Session session;
  dsl::ContentTree tree;
  int index = -1;              // session.loaded index of the document (-1: not read)
  std::set<std::string> paths;  // every file the lint read (the document's and its imports)
  double milliseconds = 0.0;    // how long the lint took
};

class Workspace {
 public:
  // Opening (or reopening: the text is replaced), finding and closing (false: it was not open).
  void open(const std::string& uri, std::string text, int version);
  Document* find(const std::string& uri);
  const Document* find(const std::string& uri) const;
  bool close(const std::string& uri);
  const std::map<std::string, Document>& documents() const { return documents_; }

  // Lints an open document afresh (from the open documents' text, the rest from disk) as hudlint
  // does; with `build`, the builders' checks too (set_checks; they assemble the machine and read the
  // images, ~80 ms a tree: the server runs them when a document is opened or saved, not per keystroke).
  const LintResult& lint(const std::string& uri, bool build = false);
  void set_checks(dsl::CheckOptions checks) { checks_ = std::move(checks); }
  // The last lint of an open document (null before the first).
  const LintResult* result(const std::string& uri) const;
  // The open documents whose last lint read `path` (the document itself included).
  std::vector<std::string> dependents(const std::string& path) const;

  // The URI that diagnostics in `path` go to: the open document's, else a file:// URI.
  std::string uri_of(const std::string& path) const;

 private:
  std::map<std::string, Document> documents_;             // by URI
  std::map<std::string, std::unique_ptr<LintResult>> results_;  // by URI
  dsl::CheckOptions checks_;
};

}  // namespace hudsim::lsp
