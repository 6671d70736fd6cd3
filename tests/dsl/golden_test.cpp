// Golden diagnostics: each tests/dsl/golden/<name>.in is one or more content files; the full text
// of the diagnostics is compared with <name>.out. A case file holds its files after lines
// `--- path` (the first file is the one loaded). Only HUDSIM_UPDATE_GOLDENS=1 rewrites the .out
// files (and the case reports itself skipped, as the HUD snapshots do, never passed); any other
// value, 0 included, compares.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dsl/dsl.h"
#include "dsl/dsl_lint.h"
#include "dsl/golden_case.h"

namespace fs = std::filesystem;
using namespace hudsim::dsl;
using hudsim::golden::slurp;
using hudsim::golden::split_case;

namespace {

// A deliberately incomplete fragment (test binary only, name starts with "test_" so the reference
// leaves it out): its lowering reads `probe.kept` but never `probe.legacy`.
const Section probe_section{"probe", "test only", {prop("kept", number(), "read"), prop("legacy", number(), "never read")}};
void lower_probe(Block& root, WorldDesc&) {
  Block probe = root.child("probe");
  if (probe.present()) (void)probe.number("kept");
}
const bool probe_registered = register_schema<WorldDesc>(
    "test_probe", "test only", {block("probe", {}, probe_section, "test only: a buggy fragment")}, &lower_probe);

}  // namespace

bool updating_goldens() {
  const char* v = std::getenv("HUDSIM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

std::string run_golden_case(const std::string& text) {
  Session session;
  session.set_filesystem(false);
  auto files = split_case(text);
  // `--- load: PATH` names the file to load without providing it (unreadable input).
  std::string first = files.front().first;
  if (first.rfind("load: ", 0) == 0) {
    first = first.substr(6);
    files.erase(files.begin());
  }
  for (const auto& [path, body] : files) session.add_virtual_file(path, body);
  ContentTree tree;
  // The one load-and-check path of every program (dsl/dsl_check.h), here without the builders'
  // check (it needs the physics: tests/checks/build_golden_test.cpp). The lints run over a tree
  // that loaded without errors, and `// hudlint: allow W...` comments apply, as in hudlint.
  load_and_check(session, first, tree, CheckOptions{});
  return session.diags.render_text();
}

TEST(Golden, OnlyTheValueOneUpdates) {
  const char* saved = std::getenv("HUDSIM_UPDATE_GOLDENS");
  const std::string restore = saved ? saved : "";
  for (const char* v : {"0", "", "yes", "true", "01"}) {
    setenv("HUDSIM_UPDATE_GOLDENS", v, 1);
    EXPECT_FALSE(updating_goldens()) << "HUDSIM_UPDATE_GOLDENS='" << v << "'";
  }
  setenv("HUDSIM_UPDATE_GOLDENS", "1", 1);
  EXPECT_TRUE(updating_goldens());
  if (saved) setenv("HUDSIM_UPDATE_GOLDENS", restore.c_str(), 1);
  else unsetenv("HUDSIM_UPDATE_GOLDENS");
}

TEST(Golden, AllCases) {
  fs::path dir = fs::path(HUDSIM_TESTS_DIR) / "dsl" / "golden";
  const bool update = updating_goldens();
  int cases = 0;
  std::set<std::string> codes_seen;
  std::vector<fs::path> inputs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".in") inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  for (const auto& in : inputs) {
    ++cases;
    std::string actual = run_golden_case(slurp(in));
    fs::path out = in;
    out.replace_extension(".out");
    if (update) {
      std::ofstream(out, std::ios::binary) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(out)) << out;
    EXPECT_EQ(slurp(out), actual) << "golden case " << in.filename();
    for (const auto& c : hudsim::golden::codes_in(actual)) codes_seen.insert(c);
  }
  // The builders' codes (E041-E046) need the physics: their cases are tests/dsl/golden_build/,
  // run by checks_tests (tests/checks/build_golden_test.cpp) with the injected build check.
  for (const auto& e : fs::directory_iterator(fs::path(HUDSIM_TESTS_DIR) / "dsl" / "golden_build"))
    if (e.path().extension() == ".out")
      for (const auto& c : hudsim::golden::codes_in(slurp(e.path()))) codes_seen.insert(c);
  EXPECT_GE(cases, 40);
  if (update) GTEST_SKIP() << "HUDSIM_UPDATE_GOLDENS=1 rewrote " << cases << " golden files; run again without it";
  // Every error code the loader can report has at least one golden case (W1xx: hudlint tests).
  for (const auto& c : diagnostic_codes()) {
    if (c.code[0] == 'E') {
      EXPECT_TRUE(codes_seen.count(c.code)) << "no golden case for " << c.code << " " << c.title;
    }
  }
}
