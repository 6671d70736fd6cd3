#include "engine/engine_hash.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hudsim::engine {
namespace {

TEST(StateHasher, KnownValueAndBitSensitivity) {
  StateHasher empty;
  EXPECT_EQ(empty.value(), 0xcbf29ce484222325ull);  // FNV-1a offset basis
  StateHasher a;
  a.add(std::string_view("a"));  // the byte 'a', then the length as 8 bytes
  std::uint64_t ref = (StateHasher::kOffset ^ 'a') * StateHasher::kPrime;
  EXPECT_EQ(ref, 0xaf63dc4c8601ec8cull);  // the published FNV-1a 64 of "a"
  for (int i = 0; i < 8; ++i) ref = (ref ^ (i == 0 ? 1u : 0u)) * StateHasher::kPrime;
  EXPECT_EQ(a.value(), ref);
  EXPECT_EQ(a.value(), 0xdedf9f982e43402dull);  // the same bytes ("a", then 1 as 8 bytes) hashed in Python

  auto h = [](double v) {
    StateHasher s;
    s.add(v);
    return s.value();
  };
  EXPECT_NE(h(0.0), h(-0.0));                      // bitwise, not ==
  EXPECT_NE(h(1.0), h(std::nextafter(1.0, 2.0)));  // one ulp
  // FNV-1a 64 of the little-endian bytes of the doubles, computed outside the code under test
  // (Python: struct.pack('<d', x), then h = (h ^ byte) * prime mod 2^64 from the offset basis):
  // 0.3 = 0x3fd3333333333333 and 0.1 + 0.2 = 0x3fd3333333333334, one ulp apart.
  EXPECT_EQ(h(0.3), 0x442e32c967561889ull);
  EXPECT_EQ(h(0.1 + 0.2), 0x51f84393cec55ed6ull);
  StateHasher x, y;
  x.add(1.0);
  x.add(2.0);
  y.add(2.0);
  y.add(1.0);
  EXPECT_NE(x.value(), y.value());  // order matters
}

TEST(StateHasher, Fnv1aOfBytes) {
  // FNV-1a 64 of the 8 little-endian bytes of 1 is a fixed number.
  StateHasher s;
  s.add_u64(1);
  std::uint64_t ref = StateHasher::kOffset;
  for (int i = 0; i < 8; ++i) {
    ref ^= (i == 0 ? 1u : 0u);
    ref *= StateHasher::kPrime;
  }
  EXPECT_EQ(s.value(), ref);
}

}  // namespace
}  // namespace hudsim::engine
