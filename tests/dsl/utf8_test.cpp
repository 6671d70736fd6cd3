// UTF-8 helpers of the content language: sequence lengths (RFC 3629), replacement of invalid bytes,
// and JSON string bodies that are valid for any input.
#include "dsl/dsl_utf8.h"

#include <gtest/gtest.h>

using namespace hudsim::dsl;

namespace {

TEST(Utf8, SequencesFollowRfc3629) {
  std::uint32_t cp = 0;
  EXPECT_EQ(utf8_sequence("a", 0, cp), 1u);
  EXPECT_EQ(utf8_sequence("\xc2\xb5", 0, cp), 2u);
  EXPECT_EQ(cp, 0xb5u);
  EXPECT_EQ(utf8_sequence("\xef\xbb\xbf", 0, cp), 3u);
  EXPECT_EQ(cp, 0xfeffu);
  EXPECT_EQ(utf8_sequence("\xf0\x9f\x9a\x9c", 0, cp), 4u);
  EXPECT_EQ(utf8_sequence("\xc0\xaf", 0, cp), 0u);      // overlong
  EXPECT_EQ(utf8_sequence("\xed\xa0\x80", 0, cp), 0u);  // a surrogate
  EXPECT_EQ(utf8_sequence("\xf4\x90\x80\x80", 0, cp), 0u);  // above U+10FFFF
  EXPECT_EQ(utf8_sequence("\xe2\x82", 0, cp), 0u);      // cut short
  EXPECT_EQ(utf8_sequence("\x80", 0, cp), 0u);          // a lone continuation byte
}

TEST(Utf8, InvalidBytesBecomeReplacementCharacters) {
  EXPECT_EQ(valid_utf8("caf\xe9!"), "caf\xef\xbf\xbd!");
  EXPECT_EQ(valid_utf8("\xc2\xb5s"), "\xc2\xb5s");
}

TEST(Utf8, JsonEscapeIsValidJsonForAnyBytes) {
  EXPECT_EQ(json_escape(std::string("a\"b\\c\n\t\r\b\f\x01\x1f\x7f", 13)), "a\\\"b\\\\c\\n\\t\\r\\b\\f\\u0001\\u001f\\u007f");
  EXPECT_EQ(json_escape(std::string("nul\0here", 8)), "nul\\u0000here");
  EXPECT_EQ(json_escape("\xff\xfe ok \xc3\xa9"), "\xef\xbf\xbd\xef\xbf\xbd ok \xc3\xa9");
}

}  // namespace
