#include "tools/lsp/lsp_server.h"

#include <fmt/format.h>

#include <algorithm>

#include "tools/lsp/lsp_completion.h"
#include "tools/lsp/lsp_definition.h"
#include "tools/lsp/lsp_hover.h"
#include "tools/lsp/lsp_transport.h"
#include "tools/lsp/lsp_uri.h"

namespace hudsim::lsp {

using nlohmann::json;

namespace {
// JSON-RPC and LSP error codes.
constexpr int kParseError = -32700, kInvalidRequest = -32600, kMethodNotFound = -32601, kInvalidParams = -32602,
              kInternalError = -32603, kServerNotInitialized = -32002;

struct RpcError {
  int code;
  std::string message;
};

json error_response(const json& id, int code, const std::string& message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}
json notification_message(const std::string& method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}
json log_message(int type, const std::string& text) {
  return notification_message("window/logMessage", {{"type", type}, {"message", "hudlint: " + text}});
}

Position position_param(const json& p) { return {p.at("line").get<int>(), p.at("character").get<int>()}; }

// Does the client list `value` in the array at `pointer` of its capabilities?
bool offers(const json& capabilities, const char* pointer, const char* value) {
  const json::json_pointer ptr(pointer);
  if (!capabilities.contains(ptr) || !capabilities.at(ptr).is_array()) return false;
  for (const json& v : capabilities.at(ptr))
    if (v.is_string() && v.get<std::string>() == value) return true;
  return false;
}
}  // namespace

std::vector<json> Server::handle_text(const std::string& body) {
  json message;
  try {
    message = json::parse(body);
  } catch (const json::exception& e) {
    return {error_response(nullptr, kParseError, fmt::format("malformed JSON: {}", e.what()))};
  }
  return handle(message);
}

std::vector<json> Server::handle(const json& message) {
  std::vector<json> out;
  if (!message.is_object()) {
    out.push_back(error_response(nullptr, kInvalidRequest, "a message must be a JSON object (batches are not used by the protocol)"));
    return out;
  }
  const bool has_id = message.contains("id");
  const json id = has_id ? message["id"] : json(nullptr);
  if (has_id && !id.is_number_integer() && !id.is_string() && !id.is_null()) {
    out.push_back(error_response(nullptr, kInvalidRequest, "a request id must be a number or a string"));
    return out;
  }
  if (!message.contains("method")) {
    if (!has_id) out.push_back(error_response(nullptr, kInvalidRequest, "a message without a method or an id"));
    return out;  // else a response to a request of ours: none are sent, so nothing waits for it
  }
  if (!message["method"].is_string()) {
    out.push_back(error_response(id, kInvalidRequest, "'method' must be a string"));
    return out;
  }
  const std::string method = message["method"].get<std::string>();
  const json params = message.contains("params") ? message["params"] : json::object();
  if (!has_id) {
    try {
      notification(method, params, out);
    } catch (const json::exception& e) {
      out.push_back(log_message(1, fmt::format("{}: bad parameters: {}", method, e.what())));
    } catch (const RpcError& e) {
      out.push_back(log_message(1, fmt::format("{}: {}", method, e.message)));
    } catch (const std::exception& e) {
      out.push_back(log_message(1, fmt::format("{}: internal error: {}", method, e.what())));
    }
    return out;
  }
  // A request: answer it after the lints it may depend on.
  if (initialized_ && !shutdown_)
    for (json& m : flush()) out.push_back(std::move(m));
  try {
    out.push_back({{"jsonrpc", "2.0"}, {"id", id}, {"result", request(method, params)}});
  } catch (const RpcError& e) {
    out.push_back(error_response(id, e.code, e.message));
  } catch (const json::exception& e) {
    out.push_back(error_response(id, kInvalidParams, fmt::format("{}: bad parameters: {}", method, e.what())));
  } catch (const std::exception& e) {
    out.push_back(error_response(id, kInternalError, fmt::format("{}: {}", method, e.what())));
  }
  return out;
}

json Server::request(const std::string& method, const json& params) {
  if (method == "initialize") {
    if (initialized_) throw RpcError{kInvalidRequest, "initialize was already received"};
    return initialize(params);
  }
  if (!initialized_) throw RpcError{kServerNotInitialized, fmt::format("'{}' before initialize", method)};
  if (shutdown_) throw RpcError{kInvalidRequest, fmt::format("'{}' after shutdown", method)};
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  if (method == "textDocument/hover") return hover(params);
  if (method == "textDocument/completion") return completion(params);
  if (method == "textDocument/definition") return definition(params);
  throw RpcError{kMethodNotFound, fmt::format("unknown method '{}'", method)};
}

json Server::initialize(const json& params) {
  const json capabilities = params.is_object() && params.contains("capabilities") ? params["capabilities"] : json::object();
  options_.encoding = offers(capabilities, "/general/positionEncodings", "utf-8") ? PositionEncoding::Utf8 : PositionEncoding::Utf16;
  const json::json_pointer related("/textDocument/publishDiagnostics/relatedInformation");
  options_.related_information = capabilities.contains(related) && capabilities.at(related).is_boolean() && capabilities.at(related).get<bool>();
  initialized_ = true;
  return {{"capabilities",
           {{"positionEncoding", encoding_name(options_.encoding)},
            {"textDocumentSync", {{"openClose", true}, {"change", 2}, {"save", {{"includeText", false}}}}},
            {"hoverProvider", true},
            {"definitionProvider", true},
            {"completionProvider", {{"triggerCharacters", {".", "="}}, {"resolveProvider", false}}}}},
          {"serverInfo", {{"name", "hudlint"}, {"version", "0.1"}}}};
}

Document& Server::document(const json& params) {
  const std::string uri = params.at("textDocument").at("uri").get<std::string>();
  Document* doc = workspace_.find(uri);
  if (!doc) throw RpcError{kInvalidParams, fmt::format("'{}' is not open (didOpen first)", uri)};
  return *doc;
}

void Server::notification(const std::string& method, const json& params, std::vector<json>& out) {
  if (method == "exit") {
    exit_ = true;
    return;
  }
  if (!initialized_ || shutdown_) return;  // dropped, as the protocol asks
  if (method == "textDocument/didOpen") {
    const json& td = params.at("textDocument");
    const std::string uri = td.at("uri").get<std::string>();
    workspace_.open(uri, td.at("text").get<std::string>(), td.value("version", 0));
    pending_.insert(uri);
    pending_build_.insert(uri);
    changed(workspace_.find(uri)->path);
  } else if (method == "textDocument/didChange") {
    Document& doc = document(params);
    if (params.at("textDocument").contains("version") && params["textDocument"]["version"].is_number_integer())
      doc.version = params["textDocument"]["version"].get<int>();
    for (const json& change : params.at("contentChanges")) {
      if (!change.contains("range")) {
        doc.text.assign(change.at("text").get<std::string>());
        continue;
      }
      const json& r = change.at("range");
      if (!doc.text.replace(position_param(r.at("start")), position_param(r.at("end")), change.at("text").get<std::string>(),
                            options_.encoding))
        out.push_back(log_message(2, fmt::format("{}: a change whose range ends before it starts; ignored", doc.uri)));
    }
    changed(doc.path);
  } else if (method == "textDocument/didSave") {
    Document& doc = document(params);
    if (params.contains("text") && params["text"].is_string()) doc.text.assign(params["text"].get<std::string>());
    // Files on disk may have changed with it (an editor saves all): every open document is relinted.
    for (const auto& [uri, d] : workspace_.documents()) pending_.insert(uri), pending_build_.insert(uri);
  } else if (method == "textDocument/didClose") {
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    const Document* doc = workspace_.find(uri);
    if (!doc) return;
    const std::string path = doc->path;
    workspace_.close(uri);
    pending_.erase(uri);
    pending_build_.erase(uri);
    // Its diagnostics go, except those that documents importing it still find (in its saved text).
    for (const auto& [target, list] : contributions_[uri]) stale_.insert(target);
    contributions_.erase(uri);
    changed(path);
  } else if (method == "workspace/didChangeWatchedFiles") {
    for (const auto& [uri, d] : workspace_.documents()) pending_.insert(uri), pending_build_.insert(uri);
  }
  // initialized, $/cancelRequest, $/setTrace, workspace/didChangeConfiguration and the like: nothing to do.
}

void Server::changed(const std::string& path) {
  for (const std::string& uri : workspace_.dependents(path)) pending_.insert(uri);
  for (const auto& [uri, doc] : workspace_.documents())
    if (doc.path == path) pending_.insert(uri);
}

std::vector<json> Server::flush() {
  std::vector<json> out;
  std::set<std::string> roots, targets, build;
  roots.swap(pending_);
  build.swap(pending_build_);
  targets.swap(stale_);
  for (const std::string& uri : roots) {
    const LintResult* lint = nullptr;
    if (workspace_.find(uri)) {
      try {
        lint = &workspace_.lint(uri, build.count(uri) > 0);
      } catch (const std::exception& e) {
        // The previous lint (if any) stays; the server goes on.
        out.push_back(log_message(1, fmt::format("{}: internal error while linting: {}", uri, e.what())));
        lint = workspace_.result(uri);
      }
    }
    if (!lint) continue;
    auto& slot = contributions_[uri];
    for (const auto& [target, list] : slot) targets.insert(target);
    slot = diagnostics_by_uri(workspace_, uri, *lint, options_);
    for (const auto& [target, list] : slot) targets.insert(target);
  }
  for (const std::string& target : targets) {
    json list = merged(target);
    std::string text = list.dump();
    // A relinted document is always answered (its version moved); other files only when they changed.
    if (!roots.count(target) && published_[target] == text) continue;
    published_[target] = std::move(text);
    json params = {{"uri", target}, {"diagnostics", std::move(list)}};
    if (const Document* doc = workspace_.find(target)) params["version"] = doc->version;
    out.push_back(notification_message("textDocument/publishDiagnostics", std::move(params)));
  }
  return out;
}

json Server::merged(const std::string& target) const {
  // The union over every open document's lint, without repeats, in position order.
  std::vector<json> all;
  std::set<std::string> seen;
  for (const auto& [root, by_uri] : contributions_)
    if (auto it = by_uri.find(target); it != by_uri.end())
      for (const json& d : it->second)
        if (seen.insert(d.dump()).second) all.push_back(d);
  std::stable_sort(all.begin(), all.end(), [](const json& a, const json& b) {
    const json &sa = a.at("range").at("start"), &sb = b.at("range").at("start");
    return std::pair(sa.at("line").get<int>(), sa.at("character").get<int>()) <
           std::pair(sb.at("line").get<int>(), sb.at("character").get<int>());
  });
  json list = json::array();
  for (json& d : all) list.push_back(std::move(d));
  return list;
}

json Server::hover(const json& params) {
  const Document& doc = document(params);
  const LintResult* lint = workspace_.result(doc.uri);
  if (!lint) return nullptr;
  const uint32_t offset = doc.text.offset(position_param(params.at("position")), options_.encoding);
  const auto h = hover_at(*lint, offset);
  if (!h) return nullptr;
  const Position a = doc.text.position(h->begin, options_.encoding), b = doc.text.position(h->end, options_.encoding);
  return {{"contents", {{"kind", "markdown"}, {"value", h->markdown}}},
          {"range", {{"start", {{"line", a.line}, {"character", a.character}}}, {"end", {{"line", b.line}, {"character", b.character}}}}}};
}

json Server::completion(const json& params) {
  const Document& doc = document(params);
  const LintResult* lint = workspace_.result(doc.uri);
  if (!lint) return {{"isIncomplete", false}, {"items", json::array()}};
  const uint32_t offset = doc.text.offset(position_param(params.at("position")), options_.encoding);
  return completion_at(doc, *lint, offset, options_.encoding);
}

json Server::definition(const json& params) {
  const Document& doc = document(params);
  const LintResult* lint = workspace_.result(doc.uri);
  if (!lint) return nullptr;
  const uint32_t offset = doc.text.offset(position_param(params.at("position")), options_.encoding);
  const auto target = definition_at(*lint, offset);
  if (!target) return nullptr;
  const dsl::SourceFile& file = lint->session.sources.file(target->file);
  return {{"uri", workspace_.uri_of(file.path)}, {"range", range_json(file, target->begin, target->end, options_.encoding)}};
}

int serve(std::istream& in, std::ostream& out, dsl::CheckOptions checks) {
  Server server(std::move(checks));
  auto send = [&](const std::vector<json>& messages) {
    for (const json& m : messages) write_message(out, m.dump(-1, ' ', false, json::error_handler_t::replace));
  };
  std::string body, problem;
  while (!server.exit_requested()) {
    const ReadStatus status = read_message(in, body, problem);
    if (status == ReadStatus::End) break;
    if (status == ReadStatus::Bad) {
      send({error_response(nullptr, kParseError, fmt::format("unreadable message: {}", problem))});
      continue;
    }
    send(server.handle_text(body));
    // Lint once the burst of messages already received is handled.
    if (server.has_pending() && in.rdbuf()->in_avail() <= 0) send(server.flush());
  }
  return server.exit_code();
}

}  // namespace hudsim::lsp
