#include "tools/lsp/lsp_transport.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

namespace hudsim::lsp {

namespace {
// One header line without its line break; false at the end of the stream.
bool read_line(std::istream& in, std::string& line) {
  line.clear();
  int c;
  while ((c = in.get()) != std::char_traits<char>::eof()) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    if (line.size() < 4096) line += static_cast<char>(c);  // header lines are short; a flood is cut
  }
  return !line.empty();
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}
}  // namespace

ReadStatus read_message(std::istream& in, std::string& body, std::string& problem) {
  body.clear();
  problem.clear();
  std::string line;
  bool have_length = false, any_header = false;
  size_t length = 0;
  // Headers up to the empty line (empty lines before the first header are skipped).
  while (true) {
    if (!read_line(in, line)) return ReadStatus::End;
    if (line.empty()) {
      if (!any_header) continue;
      break;
    }
    any_header = true;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) {
      problem = fmt::format("a header line without ':' ('{}')", line.substr(0, 80));
      continue;
    }
    const std::string_view name = trim(std::string_view(line).substr(0, colon));
    const std::string_view value = trim(std::string_view(line).substr(colon + 1));
    if (!iequals(name, "Content-Length")) continue;  // Content-Type and others are not needed
    size_t n = 0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size()) {
      problem = fmt::format("Content-Length '{}' is not a byte count", value.substr(0, 40));
      continue;
    }
    have_length = true;
    length = n;
  }
  if (!have_length) {
    if (problem.empty()) problem = "a message without a Content-Length header";
    return ReadStatus::Bad;
  }
  if (length > kMaxMessageBytes) {
    // Read past the body so that the next message is found.
    char chunk[65536];
    for (size_t left = length; left > 0;) {
      const size_t n = std::min(left, sizeof chunk);
      in.read(chunk, static_cast<std::streamsize>(n));
      if (static_cast<size_t>(in.gcount()) != n) return ReadStatus::End;
      left -= n;
    }
    problem = fmt::format("a message of {} bytes, more than the limit of {} MB", length, kMaxMessageBytes >> 20);
    return ReadStatus::Bad;
  }
  body.resize(length);
  in.read(body.data(), static_cast<std::streamsize>(length));
  if (static_cast<size_t>(in.gcount()) != length) return ReadStatus::End;
  return ReadStatus::Message;
}

std::string frame(std::string_view body) { return fmt::format("Content-Length: {}\r\n\r\n{}", body.size(), body); }

void write_message(std::ostream& out, std::string_view body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n";
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  out.flush();
}

}  // namespace hudsim::lsp
