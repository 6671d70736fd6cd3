// A lock-free triple buffer between one writer thread and one reader thread: the writer fills its
// own slot and publishes it with one atomic exchange; the reader takes the latest published slot
// with one atomic exchange. Neither ever waits for the other (the physics thread publishes its
// snapshots this way, and the main thread its device states), and a slot is never read while written.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace hudsim::play {

template <class T>
class TripleBuffer {
 public:
  // The writer's slot: fill it, then publish().
  T& write_slot() { return slots_[write_]; }
  void publish() {
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = old & kIndex;
  }
  // The reader's slot after taking the latest published one (false: nothing new since the last take).
  bool take() {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    return true;
  }
  const T& read_slot() const { return slots_[read_]; }
  T& read_slot() { return slots_[read_]; }
  // Every slot, to size buffers before the threads start.
  std::array<T, 3>& slots() { return slots_; }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0, read_ = 1;
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace hudsim::play
