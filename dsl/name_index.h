// NameIndex: the names of a mechanism (bodies, joints) by hash, in one flat array.
//
// Why not std::unordered_map: lowering and building a 20,000-body machine make 160,000 lookups and
// insertions of names, and with the syntax tree streaming through the caches each one of
// unordered_map's cost ~200 ns: a bucket, the node before the chain, the node, then the key, each
// a cache miss (18 ms of hudlint's run on the 20k chain, the same again in the physics builder).
// Here a slot holds the name's hash and the caller's index, 16 bytes side by side (open addressing,
// linear probing): one miss finds the slot, and the name itself is compared only when the hashes
// match. The caller keeps the names: `name_of(index)` returns the name stored under an index, so
// they may live in a vector that grows, and nothing is copied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

namespace hudsim::dsl {

class NameIndex {
 public:
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);

  explicit NameIndex(std::size_t expected = 0) { reserve(expected); }

  // Room for `count` names without growing.
  void reserve(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity < 2 * count) capacity *= 2;  // at most half full: short probe runs
    if (capacity > slots_.size()) rehash(capacity);
  }

  // The index stored under `name`, or kAbsent. NameOf: std::string_view(std::size_t index).
  template <class NameOf>
  std::size_t find(std::string_view name, const NameOf& name_of) const {
    const std::uint64_t h = hash(name);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.index == kAbsent) return kAbsent;
      if (s.hash == h && name_of(s.index) == name) return s.index;
    }
  }

  // Stores `index` under `name` and returns true, or returns false (and stores nothing) when the
  // name is there already.
  template <class NameOf>
  bool insert(std::string_view name, std::size_t index, const NameOf& name_of) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    const std::uint64_t h = hash(name);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.index == kAbsent) {
        s = {h, index};
        ++size_;
        return true;
      }
      if (s.hash == h && name_of(s.index) == name) return false;
    }
  }

  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    std::size_t index = kAbsent;
  };
  static std::uint64_t hash(std::string_view name) { return std::hash<std::string_view>{}(name); }

  void rehash(std::size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    mask_ = capacity - 1;
    for (const Slot& s : old) {
      if (s.index == kAbsent) continue;
      std::size_t i = s.hash & mask_;
      while (slots_[i].index != kAbsent) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace hudsim::dsl
