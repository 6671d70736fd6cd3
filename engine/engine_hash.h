// Bitwise state hashing for determinism tests and replay checks (FNV-1a, 64 bit).
// Doubles are hashed by their bit pattern: two states hash equal only when bit-identical
// (so -0.0 and +0.0 differ, as they may lead to different results).
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string_view>

namespace hudsim::engine {

class StateHasher {
 public:
  static constexpr std::uint64_t kOffset = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;

  constexpr void add_u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xffu;
      h_ *= kPrime;
    }
  }
  constexpr void add(double v) { add_u64(std::bit_cast<std::uint64_t>(v)); }
  constexpr void add(std::int64_t v) { add_u64(static_cast<std::uint64_t>(v)); }
  constexpr void add(std::int32_t v) { add_u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  constexpr void add(bool v) { add_u64(v ? 1u : 0u); }
  void add(std::span<const double> values) {
    for (double v : values) add(v);
  }
  constexpr void add(std::string_view s) {
    for (char c : s) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= kPrime;
    }
    add_u64(s.size());
  }
  constexpr std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kOffset;
};

}  // namespace hudsim::engine
