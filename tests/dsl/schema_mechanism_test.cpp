// The mechanism schema at scale: a chain of many bodies lowers in linear time (names by hash), and
// the documented limits (bodies; coordinates of a mechanism with loops) are located errors.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {

// N bodies in a chain of revolute joints; `cut`: one more joint closing the chain to the ground.
std::string chain(int n, bool cut) {
  std::string t = "hudsim 1 machine\nmachine \"chain\" {\n  mechanism {\n";
  for (int i = 0; i < n; ++i) t += fmt::format("    body b{} {{ mass = 1 kg inertia = (1, 1, 1) kg m^2 }}\n", i);
  for (int i = 0; i < n; ++i)
    t += fmt::format("    joint j{} revolute {{ parent = {}  child = b{}  parent_at = (0.1, 0, 0) m }}\n", i,
                     i == 0 ? std::string("ground") : fmt::format("b{}", i - 1), i);
  if (cut) t += fmt::format("    joint close revolute {{ parent = b{}  child = ground  cut = on }}\n", n - 1);
  t += "  }\n}\n";
  return t;
}

std::string load(const std::string& text, MachineDesc& m) {
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("chain.machine", text);
  load_machine(s, "chain.machine", m);
  return s.diags.render_text();
}

TEST(SchemaMechanism, ALongChainLowersWithoutErrors) {
  MachineDesc m;
  EXPECT_EQ(load(chain(20000, false), m), "");
  ASSERT_EQ(m.mechanism.bodies.size(), 20000u);
  EXPECT_EQ(m.mechanism.joints.back().parent, "b19998");
}

TEST(SchemaMechanism, DuplicatesAndUnknownBodiesAreStillFound) {
  MachineDesc m;
  std::string text = chain(3, false);
  text.insert(text.find("    joint j0"), "    body b1 { mass = 1 kg inertia = (1, 1, 1) kg m^2 }\n"
                                          "    joint j1 fixed { parent = b7  child = b2 }\n");
  const std::string out = load(text, m);
  EXPECT_NE(out.find("error[E027]: body 'b1' defined twice"), std::string::npos) << out;
  EXPECT_NE(out.find("error[E027]: joint 'j1' defined twice"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown body 'b7'"), std::string::npos) << out;
}

TEST(SchemaMechanism, LoopsInAMechanismBeyondTheCoordinateLimitAreRefused) {
  MachineDesc at_limit, over, tree;
  EXPECT_EQ(load(chain(kMaxLoopCoordinates, true), at_limit), "");
  const std::string out = load(chain(kMaxLoopCoordinates + 1, true), over);
  EXPECT_NE(out.find(fmt::format("chain.machine:{}:11: error[E026]: a mechanism with cut joints may have at most {} velocity "
                                 "coordinates, this one has {}",
                                 4 + 2 * (kMaxLoopCoordinates + 1), kMaxLoopCoordinates, kMaxLoopCoordinates + 1)),
            std::string::npos)
      << out.substr(0, 2000);
  // Without the cut joint the same tree is fine: open trees are solved in linear time.
  EXPECT_EQ(load(chain(kMaxLoopCoordinates + 1, false), tree), "");
}

TEST(SchemaMechanism, MoreBodiesThanTheLimitAreRefused) {
  std::string t = "hudsim 1 machine\nmachine \"many\" {\n  mechanism {\n";
  for (int i = 0; i <= kMaxBodies; ++i) t += fmt::format("    body b{} {{ mass = 1 kg inertia = (1, 1, 1) kg m^2 }}\n", i);
  t += "  }\n}\n";
  MachineDesc m;
  const std::string out = load(t, m);
  EXPECT_NE(out.find(fmt::format("chain.machine:{}:10: error[E026]: too many bodies: {}, limit {} in one mechanism",
                                 4 + kMaxBodies, kMaxBodies + 1, kMaxBodies)),
            std::string::npos)
      << out.substr(0, 2000);
}

}  // namespace
