#include "tools/lsp/lsp_text.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tools/lsp/lsp_transport.h"
#include "tools/lsp/lsp_uri.h"

using namespace hudsim::lsp;

namespace {

// "é" is 2 bytes and 1 UTF-16 unit; "😀" (U+1F600) is 4 bytes and 2 UTF-16 units (a surrogate pair).
const std::string kText = "ab\n// é😀x\nlast";

TEST(LspText, Utf16PositionsCountCodeUnits) {
  const auto starts = line_starts(kText);
  const uint32_t x = static_cast<uint32_t>(kText.find('x'));
  EXPECT_EQ(position_of(kText, starts, x, PositionEncoding::Utf16), (Position{1, 6}));  // "// " 3, é 1, 😀 2
  EXPECT_EQ(position_of(kText, starts, x, PositionEncoding::Utf8), (Position{1, 9}));   // 3 + 2 + 4 bytes
  EXPECT_EQ(offset_of(kText, starts, {1, 6}, PositionEncoding::Utf16), x);
  EXPECT_EQ(offset_of(kText, starts, {1, 9}, PositionEncoding::Utf8), x);
}

TEST(LspText, PositionsPastTheEndClamp) {
  const auto starts = line_starts(kText);
  // A character past the line's end is the line's end (before '\n'), a line past the end the text's end.
  EXPECT_EQ(offset_of(kText, starts, {0, 99}, PositionEncoding::Utf16), 2u);
  EXPECT_EQ(offset_of(kText, starts, {9, 0}, PositionEncoding::Utf16), kText.size());
  EXPECT_EQ(offset_of(kText, starts, {-1, 5}, PositionEncoding::Utf16), 0u);
  // Inside the surrogate pair: the emoji's start.
  const uint32_t emoji = static_cast<uint32_t>(kText.find("\xF0"));
  EXPECT_EQ(offset_of(kText, starts, {1, 5}, PositionEncoding::Utf16), emoji);
  EXPECT_EQ(position_of(kText, starts, 999, PositionEncoding::Utf16), (Position{2, 4}));
}

TEST(LspText, InvalidUtf8CountsOneUnitPerByte) {
  const std::string bad = "a\xFF\xC3z";  // a stray byte and a truncated sequence
  const auto starts = line_starts(bad);
  EXPECT_EQ(position_of(bad, starts, 4, PositionEncoding::Utf16), (Position{0, 4}));
  EXPECT_EQ(offset_of(bad, starts, {0, 3}, PositionEncoding::Utf16), 3u);
}

TEST(LspText, ReplaceKeepsTheLineIndex) {
  Text t(kText);
  ASSERT_TRUE(t.replace({1, 6}, {1, 7}, "y\nz", PositionEncoding::Utf16));  // x -> y, line break, z
  EXPECT_EQ(t.str(), "ab\n// é😀y\nz\nlast");
  EXPECT_EQ(t.starts(), line_starts(t.str()));
  ASSERT_TRUE(t.replace({0, 0}, {3, 0}, "", PositionEncoding::Utf16));
  EXPECT_EQ(t.str(), "last");
  EXPECT_EQ(t.starts(), std::vector<uint32_t>{0});
  EXPECT_FALSE(t.replace({0, 3}, {0, 1}, "?", PositionEncoding::Utf16));
}

TEST(LspUri, FileUrisRoundTripWithPercentEncoding) {
  EXPECT_EQ(uri_to_path("file:///home/a%20b/x%C3%A9.hud"), "/home/a b/xé.hud");
  EXPECT_EQ(path_to_uri("/home/a b/xé.hud"), "file:///home/a%20b/x%C3%A9.hud");
  EXPECT_EQ(uri_to_path(path_to_uri("/tmp/dir/../x#1.scenario")), "/tmp/x#1.scenario");
  EXPECT_EQ(uri_to_path("file://localhost/etc/x.hud"), "/etc/x.hud");
  EXPECT_EQ(uri_to_path("untitled:Untitled-1"), "untitled:Untitled-1");
}

TEST(LspTransport, ReadsFramedMessagesAndReadsPastBadOnes) {
  std::istringstream in(frame(R"({"a":1})") + "Content-Type: application/vscode-jsonrpc\r\n\r\n" +
                        "Content-Length: 2\r\nContent-Type: x\r\n\r\n[]" + "Content-Length: 10\r\n\r\nshort");
  std::string body, problem;
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::Message);
  EXPECT_EQ(body, R"({"a":1})");
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::Bad);  // a header block without Content-Length
  EXPECT_EQ(problem, "a message without a Content-Length header");
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::Message);  // the next one is found
  EXPECT_EQ(body, "[]");
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::End);  // a body cut short
}

TEST(LspTransport, RefusesAnUnreadableLength) {
  std::istringstream in("Content-Length: 12abc\r\n\r\n" + frame("{}"));
  std::string body, problem;
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::Bad);
  EXPECT_EQ(problem, "Content-Length '12abc' is not a byte count");
  EXPECT_EQ(read_message(in, body, problem), ReadStatus::Message);
  EXPECT_EQ(body, "{}");
}

}  // namespace
