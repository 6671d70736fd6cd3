#include "tools/lsp/lsp_uri.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

namespace hudsim::lsp {

namespace fs = std::filesystem;

namespace {
int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

std::string uri_to_path(std::string_view uri) {
  constexpr std::string_view scheme = "file://";
  if (uri.substr(0, scheme.size()) != scheme) return std::string(uri);
  std::string_view rest = uri.substr(scheme.size());
  // "file://host/path": only the local host (empty or "localhost") names a path here.
  const size_t slash = rest.find('/');
  if (slash == std::string_view::npos) return std::string(uri);
  if (slash > 0 && rest.substr(0, slash) != "localhost") return std::string(uri);
  rest = rest.substr(slash);
  std::string path;
  for (size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() && hex(rest[i + 1]) >= 0 && hex(rest[i + 2]) >= 0) {
      path += static_cast<char>(hex(rest[i + 1]) * 16 + hex(rest[i + 2]));
      i += 2;
    } else if (rest[i] == '?' || rest[i] == '#') {
      break;  // a query or fragment is no part of the path
    } else {
      path += rest[i];
    }
  }
  return fs::path(path).lexically_normal().string();
}

std::string path_to_uri(std::string_view path) {
  fs::path p{std::string(path)};
  if (!p.is_absolute()) {
    std::error_code ec;
    fs::path absolute = fs::absolute(p, ec);
    if (!ec) p = absolute;
  }
  const std::string text = p.lexically_normal().generic_string();
  std::string uri = "file://";
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/')
      uri += static_cast<char>(c);
    else
      uri += fmt::format("%{:02X}", c);
  }
  return uri;
}

}  // namespace hudsim::lsp
