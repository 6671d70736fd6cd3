// Editor support: the entry path and schema key at an offset, the expression under it, key forms,
// dimensions and units, and lint_one_file as hudlint lints one file.
#include "dsl/dsl_editor.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {

const std::string kHud = R"(hudsim 1 hud
hud "Editor" {
  gauge tach analog {
    source = engine.speed  at = (0.1, 0.8)  size = 0.2
    range = 0..2500 rpm
  }

}
)";

struct Parsed {
  Session session;
  int index = -1;
  const File& ast() const { return session.loaded(index).ast; }
};
void parse(Parsed& p, const std::string& text) {
  p.session.set_filesystem(false);
  p.session.add_virtual_file("editor.hud", text);
  p.index = p.session.load("editor.hud");
  ASSERT_GE(p.index, 0);
}
uint32_t offset_of(const std::string& text, const std::string& word, size_t skip = 0) {
  return static_cast<uint32_t>(text.find(word) + skip);
}

TEST(DslEditor, EntryPathFollowsTheBlocksToTheKeyUnderTheOffset) {
  Parsed p;
  parse(p, kHud);
  EntryPath path = entry_path_at(p.ast(), offset_of(kHud, "size", 2));
  ASSERT_EQ(path.entries.size(), 3u);
  EXPECT_EQ(path.entries[0]->key, "hud");
  EXPECT_EQ(path.entries[1]->key, "gauge");
  EXPECT_EQ(path.entries[2]->key, "size");
  EXPECT_TRUE(path.on_key);
  EXPECT_EQ(path.block_path, "hud.gauge");
  ASSERT_NE(path.keys[2], nullptr);
  EXPECT_EQ(path.keys[2]->name, "size");
  EXPECT_EQ(path.keys[2], path.section->find("size"));  // the key comes from the gauge's section
  // The empty line inside the hud block: no entry, the hud's keys.
  path = entry_path_at(p.ast(), offset_of(kHud, "\n\n}", 1));
  ASSERT_EQ(path.entries.size(), 1u);
  EXPECT_EQ(path.block_path, "hud");
  ASSERT_NE(path.section, nullptr);
  EXPECT_NE(path.section->find("gauge"), nullptr);
  EXPECT_EQ(path.siblings->size(), 1u);
  // Before the top-level block: the file's keys (import and the kind's block).
  path = entry_path_at(p.ast(), 0);
  ASSERT_NE(path.section, nullptr);
  EXPECT_NE(path.section->find("import"), nullptr);
  EXPECT_TRUE(path.block_path.empty());
}

TEST(DslEditor, ExprAtFindsTheInnermostExpression) {
  Parsed p;
  parse(p, kHud);
  const uint32_t at = offset_of(kHud, "engine.speed", 3);
  const EntryPath path = entry_path_at(p.ast(), at);
  ASSERT_FALSE(path.entries.empty());
  EXPECT_FALSE(path.on_key);
  const Expr* x = expr_at(*path.entries.back(), at);
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->kind, ExprKind::Name);
  EXPECT_EQ(x->text, "engine.speed");
  // In a range: the end under the offset, with its unit.
  const uint32_t end = offset_of(kHud, "2500", 1);
  x = expr_at(*entry_path_at(p.ast(), end).entries.back(), end);
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->kind, ExprKind::Number);
  EXPECT_EQ(x->written, 2500);
  EXPECT_EQ(x->text, "rpm");
  EXPECT_EQ(expr_at(*path.entries.back(), offset_of(kHud, "size")), nullptr);  // another entry's key
}

TEST(DslEditor, KeyFormsDimensionsAndUnits) {
  const Section& hud = kind_section(Kind::Hud);
  const Key* gauge = hud.find("gauge");
  ASSERT_NE(gauge, nullptr);
  EXPECT_EQ(key_form(*gauge).substr(0, 6), "gauge ");
  EXPECT_EQ(key_form(*gauge).substr(key_form(*gauge).size() - 8), " { ... }");
  EXPECT_EQ(key_cardinality(*gauge), "any number");
  const Key* scenario_time = kind_section(Kind::Scenario).find("time_limit");
  ASSERT_NE(scenario_time, nullptr);
  EXPECT_EQ(key_form(*scenario_time), "time_limit = <value>");
  Dim d;
  ASSERT_TRUE(key_dimension(*scenario_time, d));
  EXPECT_EQ(d, dims::time);
  EXPECT_FALSE(key_dimension(*gauge, d));
  std::vector<std::string> names;
  for (const UnitEntry* u : units_of(dims::time)) names.push_back(std::string(u->name));
  EXPECT_EQ(names, (std::vector<std::string>{"s", "ms", "min", "h"}));
}

TEST(DslEditor, LintOneFileRunsTheLintsOnlyOnAFileThatLoads) {
  // An unknown key: the load's error, and no lint runs.
  Session bad;
  ContentTree bad_tree;
  const std::string path = std::string(HUDSIM_CONTENT_DIR) + "/hud/editor_test.hud";
  bad.add_virtual_file(path, "hudsim 1 hud\nimport \"../machines/tractor.machine\"\nhud \"x\" { colour = 1 }\n");
  EXPECT_GE(lint_one_file(bad, path, bad_tree), 0);
  ASSERT_EQ(bad.diags.error_count(), 1);
  EXPECT_EQ(bad.diags.all()[0].code, "E012");
  // A file that loads: the lints run (a gauge outside the area: W107), and an allow comment silences.
  Session ok;
  ContentTree ok_tree;
  ok.add_virtual_file(path,
                      "hudsim 1 hud\nimport \"../machines/tractor.machine\"\nhud \"x\" {\n"
                      "  gauge g digital { source = engine.speed  at = (1.2, 0.5)  size = 0.1 }\n}\n");
  EXPECT_GE(lint_one_file(ok, path, ok_tree), 0);
  std::vector<std::string> codes;
  for (const Diagnostic& d : ok.diags.all()) codes.push_back(d.code);
  EXPECT_NE(std::find(codes.begin(), codes.end(), "W107"), codes.end()) << ok.diags.render_text();
  Session quiet;
  ContentTree quiet_tree;
  quiet.add_virtual_file(path,
                         "hudsim 1 hud\nimport \"../machines/tractor.machine\"\nhud \"x\" {\n"
                         "  gauge g digital { source = engine.speed  at = (1.2, 0.5)  size = 0.1 }  // hudlint: allow W107\n}\n");
  EXPECT_GE(lint_one_file(quiet, path, quiet_tree), 0);
  for (const Diagnostic& d : quiet.diags.all()) EXPECT_NE(d.code, "W107");
  // A file that does not exist: -1 and E001.
  Session none;
  ContentTree none_tree;
  EXPECT_EQ(lint_one_file(none, "/nonexistent/x.hud", none_tree), -1);
  EXPECT_EQ(none.diags.all().at(0).code, "E001");
}

}  // namespace
