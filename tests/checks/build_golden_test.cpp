// Build-check goldens: each tests/dsl/golden_build/<name>.in (the golden case format of
// tests/dsl/golden_case.h) is written to a scratch folder and loaded there through the one
// load-and-check path with the builders' check every program injects (tools/content_check.h);
// the full text of the diagnostics is compared with <name>.out. The files are real files so that
// the builders read them as they do in hudlint (a height map or an image that is text). Only
// HUDSIM_UPDATE_GOLDENS=1 rewrites the .out files (the case then reports itself skipped).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "dsl/dsl.h"
#include "dsl/dsl_check.h"
#include "dsl/golden_case.h"
#include "tools/content_check.h"

namespace fs = std::filesystem;
using namespace hudsim;

namespace {

bool updating() {
  const char* v = std::getenv("HUDSIM_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

// Runs one case in `dir` (relative paths, so the diagnostics name the case's own files).
std::string run_build_case(const std::string& text, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto files = golden::split_case(text);
  for (const auto& [path, body] : files) {
    fs::create_directories((dir / path).parent_path());
    std::ofstream(dir / path, std::ios::binary) << body;
  }
  const fs::path saved = fs::current_path();
  fs::current_path(dir);
  dsl::Session session;
  dsl::ContentTree tree;
  dsl::load_and_check(session, files.front().first, tree, tools::content_checks());
  std::string out = session.diags.render_text();
  fs::current_path(saved);
  return out;
}

}  // namespace

TEST(BuildGolden, AllCases) {
  const fs::path dir = fs::path(HUDSIM_TESTS_DIR) / "dsl" / "golden_build";
  const fs::path scratch = fs::path(HUDSIM_BUILD_DIR) / "build_golden_cases";
  std::vector<fs::path> inputs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".in") inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  std::set<std::string> codes;
  for (const auto& in : inputs) {
    const std::string actual = run_build_case(golden::slurp(in), scratch / in.stem());
    fs::path out = in;
    out.replace_extension(".out");
    if (updating()) {
      std::ofstream(out, std::ios::binary) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(out)) << out;
    EXPECT_EQ(golden::slurp(out), actual) << "build golden case " << in.filename();
    // Every case is refused: a build check that passes its defect would be a regression.
    EXPECT_NE(actual.find("error["), std::string::npos) << in.filename() << " is not refused";
    for (const auto& c : golden::codes_in(actual)) codes.insert(c);
  }
  EXPECT_GE(inputs.size(), 10u);
  if (updating()) GTEST_SKIP() << "HUDSIM_UPDATE_GOLDENS=1 rewrote " << inputs.size() << " build golden files";
  for (const char* c : {"E041", "E042", "E043", "E044", "E046"}) EXPECT_TRUE(codes.count(c)) << "no build golden case for " << c;
}

// The shipped content passes the whole check, builders included (what hudlint passes must run, and
// what runs today must still pass).
TEST(BuildGolden, ContentOfTheShippedTreeStillPasses) {
  for (const char* path : {"scenarios/default.scenario", "scenarios/compact.scenario", "machines/tractor.machine",
                           "worlds/sand_yard.world", "hud/default.hud", "mechanisms/four_bar.machine"}) {
    dsl::Session session;
    dsl::ContentTree tree;
    dsl::load_and_check(session, std::string(HUDSIM_CONTENT_DIR) + "/" + path, tree, tools::content_checks());
    EXPECT_EQ(session.diags.error_count(), 0) << path << "\n" << session.diags.render_text();
  }
}
