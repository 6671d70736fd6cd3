// NameIndex (dsl/name_index.h): every name inserted is found with its index, a second insertion of
// a name is refused, absent names are absent, and the names may live in a vector that grows.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dsl/name_index.h"

using hudsim::dsl::NameIndex;

TEST(NameIndex, FindsEveryNameAndRefusesARepeat) {
  std::vector<std::string> names;  // grows while the index is filled: the index keeps no views
  NameIndex index;                 // and no reserve: it grows as well
  auto name_of = [&](std::size_t i) -> std::string_view { return names[i]; };
  for (int i = 0; i < 50000; ++i) {
    names.push_back("b" + std::to_string(i));
    ASSERT_TRUE(index.insert(names.back(), names.size() - 1, name_of));
  }
  EXPECT_EQ(index.size(), 50000u);
  for (std::size_t i = 0; i < names.size(); ++i) ASSERT_EQ(index.find(names[i], name_of), i);
  EXPECT_FALSE(index.insert("b123", 7, name_of));  // a repeat keeps its first index
  EXPECT_EQ(index.find("b123", name_of), 123u);
  EXPECT_EQ(index.size(), 50000u);
  EXPECT_EQ(index.find("b50000", name_of), NameIndex::kAbsent);
  EXPECT_EQ(index.find("", name_of), NameIndex::kAbsent);
  EXPECT_EQ(index.find("b12 ", name_of), NameIndex::kAbsent);
}

TEST(NameIndex, EqualHashesAreToldApartByTheName) {
  // Names are compared whenever the hashes match: an index whose name_of disagrees with the
  // inserted name (as if two names had one hash) finds nothing.
  std::vector<std::string> names = {"arm", "boom"};
  NameIndex index(2);
  auto name_of = [&](std::size_t i) -> std::string_view { return names[i]; };
  ASSERT_TRUE(index.insert("arm", 0, name_of));
  ASSERT_TRUE(index.insert("boom", 1, name_of));
  names[0] = "other";  // the stored hash is arm's, the name behind it is not
  EXPECT_EQ(index.find("arm", name_of), NameIndex::kAbsent);
  EXPECT_EQ(index.find("boom", name_of), 1u);
}
