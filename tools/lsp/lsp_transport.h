// The protocol's framing over a byte stream: each message is a header block ("Content-Length: N",
// optionally "Content-Type: ...", each line ending in "\r\n"), an empty line, then N bytes of JSON.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

namespace hudsim::lsp {

// Larger messages are read past and refused (a document is at most the language's 64 MB, which
// JSON-escaping can grow up to six times).
inline constexpr size_t kMaxMessageBytes = size_t{512} << 20;

enum class ReadStatus {
  Message,  // `body` holds one message
  Bad,      // a header block without a usable Content-Length (or too large): `problem` says why; read on
  End,      // the stream ended (possibly inside a message)
};
ReadStatus read_message(std::istream& in, std::string& body, std::string& problem);

// "Content-Length: N\r\n\r\n" + body.
std::string frame(std::string_view body);
void write_message(std::ostream& out, std::string_view body);

}  // namespace hudsim::lsp
