// Diagnostics: repeats are dropped, a pass run again takes its reports back, and the "did you
// mean" search gives the nearest candidate.
#include <gtest/gtest.h>

#include "dsl/dsl_diag.h"

using namespace hudsim::dsl;

TEST(Diagnostics, ARepeatIsDroppedAndTheRestKept) {
  SourceManager sources;
  int f = sources.add("a.world", "hudsim 1 world\n");
  Diagnostics diags(sources);
  for (int round = 0; round < 2; ++round)
    for (uint32_t i = 0; i < 2000; ++i) diags.error("E012", {f, i, i + 1}, "unknown key");
  diags.warning("E012", {f, 0, 1}, "unknown key").note("dropped");  // a repeat, whatever its severity
  diags.error("E012", {f, 0, 2}, "unknown key");                    // another range
  diags.error("E013", {f, 0, 1}, "unknown key");                    // another code
  diags.error("E012", {f, 0, 1}, "unknown name");                   // another message
  EXPECT_EQ(diags.error_count(), 2003);
  EXPECT_EQ(diags.warning_count(), 0);
  EXPECT_EQ(diags.all().size(), 2003u);
}

// A pass that is run again (the parser, when the lexer met an error) takes its reports back: they
// leave the counts and may be reported anew, while the ones before the mark stay and stay unique.
TEST(Diagnostics, RollingBackForgetsTheLaterReports) {
  SourceManager sources;
  int f = sources.add("a.world", "hudsim 1 world\n");
  Diagnostics diags(sources);
  diags.error("E005", {f, 0, 1}, "stray byte");
  const std::size_t mark = diags.all().size();
  diags.error("E009", {f, 2, 3}, "expected a key");
  diags.warning("W101", {f, 4, 5}, "never true");
  EXPECT_EQ(diags.error_count(), 2);
  diags.roll_back(mark);
  EXPECT_EQ(diags.error_count(), 1);
  EXPECT_EQ(diags.warning_count(), 0);
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].code, "E005");
  diags.error("E009", {f, 2, 3}, "expected a key");  // reported again: not a repeat any more
  diags.error("E005", {f, 0, 1}, "stray byte");      // still a repeat
  EXPECT_EQ(diags.error_count(), 2);
  ASSERT_EQ(diags.all().size(), 2u);
  EXPECT_EQ(diags.all()[1].code, "E009");
  diags.roll_back(5);  // beyond the end: nothing to take back
  EXPECT_EQ(diags.all().size(), 2u);
}

TEST(Diagnostics, NearestIsTheClosestPlausibleCandidate) {
  EXPECT_EQ(nearest("wrold", {"word", "world", "w", "a_very_long_candidate_name"}), "world");  // a transposition
  EXPECT_EQ(nearest("gravty", {"gravity", "gravity_vector"}), "gravity");
  EXPECT_EQ(nearest("mass", {"inertia", "com"}), "");  // nothing near enough
  EXPECT_EQ(nearest("ab", {"abc", "abd"}), "abc");      // the first of equals
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("ca", "ac"), 1);
  const std::string long_word(70, 'x');
  EXPECT_EQ(edit_distance(long_word, "x"), 70);
}
