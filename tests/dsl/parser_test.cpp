// The lexer's handling of hostile text: a run of unexpected bytes is one diagnostic, and lexer
// errors spend the same per-file budget as the parser's (a binary file gives at most 50 errors,
// not one per byte: rendering and de-duplicating thousands of diagnostics made hudlint and the
// fuzzer slow on such files).
#include <gtest/gtest.h>

#include <string>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {

struct Parsed {
  File file;
  std::vector<Diagnostic> diags;
};

Parsed parse(const std::string& text) {
  SourceManager sources;
  Diagnostics diags(sources);
  int source = sources.add("t.world", text);
  Parsed p;
  p.file = parse_file(sources, source, diags);
  p.diags.assign(diags.all().begin(), diags.all().end());
  return p;
}

TEST(Lexer, ARunOfBinaryBytesIsOneDiagnostic) {
  Parsed p = parse("hudsim 1 world\nworld \"w\" {\n  gravity = 9.81 m/s^2 " + std::string(700, '\0') + "\n}\n");
  ASSERT_EQ(p.diags.size(), 1u);
  EXPECT_EQ(p.diags[0].code, "E005");
  EXPECT_EQ(p.diags[0].message, "unexpected bytes 0x00 0x00 0x00 0x00 0x00 0x00 0x00 0x00 ... (700 bytes; a binary file?)");
  EXPECT_EQ(p.diags[0].range.end - p.diags[0].range.begin, 700u);
  EXPECT_FALSE(p.file.aborted);
  ASSERT_EQ(p.file.entries.size(), 1u);  // the world block parses around the bytes
}

TEST(Lexer, ARunOfPastedSymbolsIsOneDiagnostic) {
  Parsed p = parse("hudsim 1 world\nworld \"w\" { gravity = 9.81 m/s^2 \xe2\x82\xac\xe2\x82\xac }\n");
  ASSERT_EQ(p.diags.size(), 1u);
  EXPECT_EQ(p.diags[0].message, "unexpected characters '\xe2\x82\xac\xe2\x82\xac' (2 characters)");
}

TEST(Lexer, OneUnexpectedCharacterKeepsItsMessage) {
  Parsed p = parse("hudsim 1 world\nworld \"w\" { gravity = 9.81 m/s^2 $ }\n");
  ASSERT_EQ(p.diags.size(), 1u);
  EXPECT_EQ(p.diags[0].message, "unexpected character '$'");
  p = parse("hudsim 1 world\nworld \"w\" { gravity = 9.81 m/s^2 \x01 }\n");
  ASSERT_EQ(p.diags.size(), 1u);
  EXPECT_EQ(p.diags[0].message, "unexpected character byte 0x01");
}

TEST(Lexer, ErrorsSpendTheFileBudgetAndStop) {
  std::string text = "hudsim 1 world\nworld \"w\" {\n";
  for (int i = 0; i < 80; ++i) text += "  gravity = 9.81 m/s^2 $\n";
  text += "}\n";
  Parsed p = parse(text);
  ASSERT_EQ(p.diags.size(), 50u);  // not 80, and no parser error after the budget is spent
  for (const auto& d : p.diags) EXPECT_EQ(d.code, "E005");
  ASSERT_EQ(p.diags.back().notes.size(), 1u);
  EXPECT_EQ(p.diags.back().notes[0].text, "too many errors in this file; stopping here");
  EXPECT_TRUE(p.file.aborted);  // not checked against the schema
}

TEST(Lexer, LexerErrorsCountAgainstTheParsersBudget) {
  // 30 lexer errors, then 30 parser errors: the budget of 50 ends in the parser's part.
  std::string text = "hudsim 1 world\nworld \"w\" {\n";
  for (int i = 0; i < 30; ++i) text += "  gravity = 9.81 m/s^2 $\n";
  for (int i = 0; i < 30; ++i) text += "  gravity = = 1\n";
  text += "}\n";
  Parsed p = parse(text);
  EXPECT_EQ(p.diags.size(), 50u);
  EXPECT_TRUE(p.file.aborted);
}

// A file is parsed in one pass unless the lexer meets an error: then the parser's reports are taken
// back and the file read again, lexical errors first, as they always were.
TEST(Parser, ALexicalErrorAfterTheParsersIsStillReportedFirst) {
  Parsed p = parse("hudsim 1 world\nworld \"w\" {\n  gravity = = 1\n  gravity = 9.81 m/s^2 $\n}\n");
  ASSERT_EQ(p.diags.size(), 2u);  // once each: the first pass's E009 was taken back
  EXPECT_EQ(p.diags[0].code, "E005");
  EXPECT_EQ(p.diags[1].code, "E009");
  EXPECT_FALSE(p.file.aborted);
}

TEST(Parser, ALexicalErrorBeyondWhereTheParseStoppedIsReported) {
  std::string text = "hudsim 1 world\n";
  for (int i = 0; i < 80; ++i) text += "a {\n";  // deeper than the parser goes: it stops at the limit
  text += "gravity = 1 $\n";
  Parsed p = parse(text);
  ASSERT_GE(p.diags.size(), 2u);
  EXPECT_EQ(p.diags[0].code, "E005");  // the lexer still read the whole file
  EXPECT_EQ(p.diags[1].code, "E026");
  EXPECT_TRUE(p.file.aborted);
}

TEST(Parser, AFileWithoutLexicalErrorsIsParsedOnceWithTheSameReports) {
  Parsed p = parse("hudsim 1 world\nworld \"w\" {\n  gravity = = 1\n  b = (1, 2\n}\n");
  ASSERT_EQ(p.diags.size(), 2u);
  EXPECT_EQ(p.diags[0].code, "E009");
  EXPECT_EQ(p.diags[1].code, "E009");
  ASSERT_EQ(p.file.entries.size(), 1u);
  const Entry& world = p.file.entries[0];
  ASSERT_EQ(world.children.size(), 2u);  // both entries, broken, in their block
  EXPECT_EQ(world.children.capacity(), 2u);  // sized exactly
  EXPECT_TRUE(world.children[0].broken);
}

}  // namespace
