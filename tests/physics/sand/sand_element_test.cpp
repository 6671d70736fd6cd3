// The sand field with the tractor in the sand yard (physics/sand/sand_element.h): digging,
// carrying and dumping, the mass balance, the sensors, determinism, no allocation.
#include "sand_support.h"

namespace hudsim::test {
namespace {

TEST(SandTractor, DigsAScoopAndHoldsIt) {
  auto m = tractor_in_yard();
  ASSERT_TRUE(m->sand);
  print_sand(*m, "start");
  DigScript s;
  ASSERT_TRUE(dig(*m, s));
  const auto t = m->sand->totals();
  EXPECT_GT(t.kg(t.in_bucket), 100.0);
  EXPECT_TRUE(m->sand->recount().balanced());
}

}  // namespace
}  // namespace hudsim::test
