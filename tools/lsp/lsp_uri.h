// file:// URIs <-> paths, with percent-encoding (RFC 3986). A URI of another scheme (an editor's
// unsaved "untitled:" buffer) has no path: it stands for itself.
#pragma once

#include <string>
#include <string_view>

namespace hudsim::lsp {

// "file:///home/a%20b/x.hud" -> "/home/a b/x.hud" (lexically normal); other schemes: the URI itself.
std::string uri_to_path(std::string_view uri);
// An absolute path -> "file:///...", every byte but unreserved ones and '/' percent-encoded.
// A relative path is made absolute against the current folder first.
std::string path_to_uri(std::string_view path);

}  // namespace hudsim::lsp
