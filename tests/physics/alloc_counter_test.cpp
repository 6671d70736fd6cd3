// The counting global allocator shared by every no-allocation test of physics_tests, and a check
// that it really counts (so that those tests cannot pass with a dead counter).
#include "alloc_counter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

long hudsim::test::allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

TEST(AllocationCounter, CountsEveryOperatorNew) {
  const long before = hudsim::test::allocation_count();
  auto a = std::make_unique<int>(1);
  auto b = std::make_unique<double[]>(8);
  EXPECT_EQ(hudsim::test::allocation_count() - before, 2);
}
