#include "tools/lsp/lsp_workspace.h"

#include <chrono>

#include "dsl/dsl_check.h"
#include "tools/lsp/lsp_uri.h"

namespace hudsim::lsp {

void Workspace::open(const std::string& uri, std::string text, int version) {
  Document& d = documents_[uri];
  d.uri = uri;
  d.path = uri_to_path(uri);
  d.text.assign(std::move(text));
  d.version = version;
}

Document* Workspace::find(const std::string& uri) {
  auto it = documents_.find(uri);
  return it == documents_.end() ? nullptr : &it->second;
}

const Document* Workspace::find(const std::string& uri) const {
  auto it = documents_.find(uri);
  return it == documents_.end() ? nullptr : &it->second;
}

bool Workspace::close(const std::string& uri) {
  results_.erase(uri);
  return documents_.erase(uri) > 0;
}

const LintResult& Workspace::lint(const std::string& uri, bool build) {
  const auto start = std::chrono::steady_clock::now();
  auto result = std::make_unique<LintResult>();
  const Document& doc = documents_.at(uri);
  for (const auto& [other_uri, other] : documents_) result->session.add_virtual_file(other.path, other.text.str());
  result->index = dsl::load_and_check(result->session, doc.path, result->tree, build ? checks_ : dsl::CheckOptions{});
  for (int i = 0; i < result->session.sources.size(); ++i) result->paths.insert(result->session.sources.file(i).path);
  result->paths.insert(doc.path);
  result->milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  auto& slot = results_[uri];
  slot = std::move(result);
  return *slot;
}

const LintResult* Workspace::result(const std::string& uri) const {
  auto it = results_.find(uri);
  return it == results_.end() ? nullptr : it->second.get();
}

std::vector<std::string> Workspace::dependents(const std::string& path) const {
  std::vector<std::string> out;
  for (const auto& [uri, result] : results_)
    if (result->paths.count(path)) out.push_back(uri);
  return out;
}

std::string Workspace::uri_of(const std::string& path) const {
  for (const auto& [uri, doc] : documents_)
    if (doc.path == path) return uri;
  return path_to_uri(path);
}

}  // namespace hudsim::lsp
