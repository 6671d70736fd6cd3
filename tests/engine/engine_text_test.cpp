#include "engine/engine_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace hudsim::engine {
namespace {

TEST(Text, ErrorFormat) {
  EXPECT_STREQ(TextError("a.csv", 3, 7, "bad").what(), "a.csv:3:7: error: bad");
  EXPECT_STREQ(TextError("a.csv", 3, 0, "bad").what(), "a.csv:3: error: bad");
  EXPECT_STREQ(TextError("a.csv", 0, 0, "bad").what(), "a.csv: error: bad");
}

TEST(Text, SplitFieldsKeepsColumns) {
  std::vector<TextField> f;
  split_fields("t, throttle ,,brake", ',', f);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].text, "t");
  EXPECT_EQ(f[0].col, 1);
  EXPECT_EQ(f[1].text, "throttle");
  EXPECT_EQ(f[1].col, 4);
  EXPECT_EQ(f[2].text, "");
  EXPECT_EQ(f[3].text, "brake");
  EXPECT_EQ(f[3].col, 15);
  split_words("  12  gear_up\t1", f);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].text, "gear_up");
  EXPECT_EQ(f[1].col, 7);
  EXPECT_EQ(strip_comment("1,2 # note\r"), "1,2 ");
}

// A carriage return is blank anywhere in a line, as at its end (found by recording_fuzz: a plugin
// name "a\r" followed by a tab was written back as "a\r\n" and read back as "a").
TEST(Text, ACarriageReturnInsideALineIsBlank) {
  std::vector<TextField> f;
  split_words("plugin enca\363t\r\t", f);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].text, "enca\363t");
  split_words("0\rgear_up 1\r", f);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].text, "gear_up");
  EXPECT_EQ(f[1].col, 3);
  split_fields("t,\r throttle\r,brake\r", ',', f);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].text, "throttle");
  EXPECT_EQ(f[2].text, "brake");
}

TEST(Text, NumbersRoundTripExactly) {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 10000; ++i) {
    std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    auto back = parse_double(format_exact(v));
    ASSERT_TRUE(back) << format_exact(v);
    EXPECT_EQ(std::memcmp(&v, &*back, sizeof v), 0) << format_exact(v);
  }
  EXPECT_TRUE(std::signbit(*parse_double(format_exact(-0.0))));
  EXPECT_EQ(*parse_double("0x1.8p1"), 3.0);
  EXPECT_EQ(*parse_double("+2.5"), 2.5);
  EXPECT_FALSE(parse_double(""));
  EXPECT_FALSE(parse_double("1.5x"));
  EXPECT_FALSE(parse_double("--1"));
  EXPECT_FALSE(parse_double("+-1"));
  EXPECT_FALSE(parse_double(" 1"));
  EXPECT_EQ(*parse_int("-12"), -12);
  EXPECT_FALSE(parse_int("1.0"));
  EXPECT_FALSE(parse_int("99999999999999999999"));
}

TEST(Text, DidYouMean) {
  std::vector<std::string_view> names{"throttle", "brake", "steering"};
  EXPECT_EQ(closest_match("throtle", names), "throttle");
  EXPECT_EQ(closest_match("brak", names), "brake");
  EXPECT_FALSE(closest_match("xyz", names));
  EXPECT_FALSE(closest_match("brake", names));  // exact: nothing to suggest
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace hudsim::engine
