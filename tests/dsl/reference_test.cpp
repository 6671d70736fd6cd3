// The generated reference in dsl/REFERENCE.md matches the schema tables, and the tables are
// consistent (no duplicate keys, every key documented, defaults that check).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/dsl.h"
#include "dsl/dsl_reference.h"

TEST(Reference, UpToDate) {
  std::filesystem::path file = std::filesystem::path(HUDSIM_TESTS_DIR).parent_path() / "dsl" / "REFERENCE.md";
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in) << file;
  std::ostringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(ss.str() == hudsim::dsl::generate_reference())
      << "dsl/REFERENCE.md is stale: run `cmake --build build --target dsl_reference`";
}

TEST(Schema, TablesAreConsistent) {
  auto problems = hudsim::dsl::schema_problems();
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_TRUE(problems.empty()) << all;
}
