// ODE broadphase: the pairs from dSpaceCollide equal the brute-force AABB pairs on random
// scenes (hash space and sweep-and-prune), after moves, with static-static pairs excluded.
#include "physics/contact/contact_broadphase.h"

#include "physics/contact/contact_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace hudsim::physics::contact {
namespace {

struct Scene {
  std::vector<Obb> boxes;
  std::unique_ptr<bool[]> is_static;
};

Scene random_scene(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(-10.0, 10.0), ext(0.05, 1.5), u(0.0, 1.0);
  Scene s;
  s.is_static = std::make_unique<bool[]>(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Obb b{Vec3(pos(rng), pos(rng), 0.3 * pos(rng)), testing::random_rotation(rng), Vec3(ext(rng), ext(rng), ext(rng))};
    if (u(rng) < 0.05) b.h *= 4.0;  // a few large boxes
    s.boxes.push_back(b);
    s.is_static[static_cast<std::size_t>(i)] = u(rng) < 0.2;
  }
  return s;
}

std::vector<ProxyPair> brute_force(const Scene& s) {
  std::vector<ProxyPair> out;
  for (std::size_t i = 0; i < s.boxes.size(); ++i)
    for (std::size_t j = i + 1; j < s.boxes.size(); ++j) {
      if (s.is_static[i] && s.is_static[j]) continue;
      const Vec3 d = (s.boxes[i].p - s.boxes[j].p).cwiseAbs(), r = s.boxes[i].aabb_half() + s.boxes[j].aabb_half();
      if ((d.array() <= r.array()).all()) out.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  return out;
}

void check_kind(Broadphase::Kind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int scene = 0; scene < 5; ++scene) {
    Scene s = random_scene(rng, 300);
    Broadphase bp(std::span<const bool>(s.is_static.get(), s.boxes.size()), kind);
    std::vector<ProxyPair> pairs;
    pairs.reserve(4096);
    for (int move = 0; move < 3; ++move) {
      for (std::size_t i = 0; i < s.boxes.size(); ++i) bp.set_aabb(i, s.boxes[i].p, s.boxes[i].aabb_half());
      bp.collide(pairs);
      const auto expected = brute_force(s);
      EXPECT_GT(expected.size(), 50u);
      EXPECT_EQ(pairs, expected) << "scene " << scene << " move " << move;
      // Move the dynamic boxes.
      std::normal_distribution<double> step(0.0, 0.8);
      for (std::size_t i = 0; i < s.boxes.size(); ++i)
        if (!s.is_static[i]) s.boxes[i].p += Vec3(step(rng), step(rng), step(rng));
    }
  }
}

TEST(ContactBroadphase, HashSpacePairsEqualBruteForce) { check_kind(Broadphase::Kind::kHash, 11); }
TEST(ContactBroadphase, SweepAndPrunePairsEqualBruteForce) { check_kind(Broadphase::Kind::kSweepAndPrune, 12); }

TEST(ContactBroadphase, OdeIsInitialisedOnceWhileHeldAndAgainAfterClose) {
  auto a = OdeLibrary::acquire();
  auto b = OdeLibrary::acquire();
  EXPECT_EQ(a.get(), b.get());  // one library instance while held
  a.reset();
  b.reset();                    // dCloseODE here
  const bool flags[2] = {false, false};
  Broadphase bp(flags);         // dInitODE2 again
  bp.set_aabb(0, Vec3::Zero(), Vec3::Constant(1.0));
  bp.set_aabb(1, Vec3(1.5, 0, 0), Vec3::Constant(1.0));
  std::vector<ProxyPair> pairs;
  bp.collide(pairs);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], ProxyPair(0, 1));
  bp.set_aabb(1, Vec3(2.5, 0, 0), Vec3::Constant(1.0));
  bp.collide(pairs);
  EXPECT_TRUE(pairs.empty());
}

}  // namespace
}  // namespace hudsim::physics::contact
