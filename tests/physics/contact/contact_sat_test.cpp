// The 15-axis separating-axis test against an exact brute-force reference (edge-box clipping)
// on random box pairs, plus depth, normal and contact point checks and closed-form cases.
#include "physics/contact/contact_sat.h"

#include "physics/contact/contact_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hudsim::physics::contact {
namespace {

using testing::projected_overlap;
using testing::random_rotation;
using testing::reference_overlap;

// Random pair: 80 % general, 10 % equal orientations (all edges parallel), 10 % a shared
// rotation axis (some edges parallel). Centres in a cube sized so about half the pairs overlap.
std::pair<Obb, Obb> random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ext(0.05, 1.0), pos(-1.1, 1.1), kind(0.0, 1.0), ang(-3.2, 3.2);
  Obb a, b;
  a.h = Vec3(ext(rng), ext(rng), ext(rng));
  b.h = Vec3(ext(rng), ext(rng), ext(rng));
  a.p = Vec3(pos(rng), pos(rng), pos(rng));
  b.p = Vec3(pos(rng), pos(rng), pos(rng));
  a.R = random_rotation(rng);
  const double k = kind(rng);
  if (k < 0.8) {
    b.R = random_rotation(rng);
  } else if (k < 0.9) {
    b.R = a.R;
  } else {
    b.R = a.R * Eigen::AngleAxisd(ang(rng), Vec3::Unit(static_cast<int>(rng() % 3))).toRotationMatrix();
  }
  return {a, b};
}

TEST(ContactSat, VerdictEqualsExactReferenceOn100kRandomPairs) {
  std::mt19937_64 rng(20261213);
  int overlaps = 0, near_touching = 0, mismatches = 0, early_out_mismatches = 0;
  constexpr int kPairs = 100000;
  for (int n = 0; n < kPairs; ++n) {
    const auto [a, b] = random_pair(rng);
    const BoxContact c = sat_collide(a, b);
    if (sat_overlap(a, b) != c.overlap) ++early_out_mismatches;
    if (std::abs(c.depth) < 1e-9) {  // touching within rounding: either verdict is right
      ++near_touching;
      continue;
    }
    const bool ref = reference_overlap(a, b);
    if (ref != c.overlap) ++mismatches;
    overlaps += ref;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(early_out_mismatches, 0);
  EXPECT_LE(near_touching, 5);
  // Both verdicts well represented.
  EXPECT_GT(overlaps, kPairs / 4);
  EXPECT_LT(overlaps, 3 * kPairs / 4);
}

TEST(ContactSat, DepthNormalAndPointAreExactOn100kRandomPairs) {
  std::mt19937_64 rng(77);
  // Directions for the minimality check (Fibonacci sphere).
  std::vector<Vec3> dirs;
  constexpr int kDirs = 400;
  for (int i = 0; i < kDirs; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kDirs, r = std::sqrt(1.0 - z * z), phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    dirs.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  int checked = 0, bad_shift = 0, bad_min = 0, bad_point = 0, bad_normal = 0;
  for (int n = 0; n < 100000; ++n) {
    const auto [a, b] = random_pair(rng);
    const BoxContact c = sat_collide(a, b);
    if (!c.overlap || c.depth < 1e-6) continue;
    ++checked;
    if (std::abs(c.n.norm() - 1.0) > 1e-12) ++bad_normal;
    // Exact along n: B moved by (depth + tol) n is separated, by (depth - tol) n still overlaps.
    const double tol = 1e-9;
    Obb moved = b;
    moved.p = b.p + (c.depth + tol) * c.n;
    const bool separated = !reference_overlap(a, moved);
    moved.p = b.p + (c.depth - tol) * c.n;
    const bool still = reference_overlap(a, moved);
    if (!separated || !still) ++bad_shift;
    // Minimal: no direction separates with a shorter move (sampled on 1 in 10 pairs).
    if (n % 10 == 0)
      for (const Vec3& L : dirs)
        if (projected_overlap(a, b, L) < c.depth - 1e-12) {
          ++bad_min;
          break;
        }
    // The contact point lies in both boxes grown by the depth.
    if (!a.contains(c.p, c.depth + 1e-12) || !b.contains(c.p, c.depth + 1e-12)) ++bad_point;
  }
  EXPECT_GT(checked, 30000);
  EXPECT_EQ(bad_normal, 0);
  EXPECT_EQ(bad_shift, 0);
  EXPECT_EQ(bad_min, 0);
  EXPECT_EQ(bad_point, 0);
}

TEST(ContactSat, BoxOnGroundFaceContact) {
  Obb ground{Vec3(0, 0, -1), Mat3::Identity(), Vec3(5, 5, 1)};
  Obb box{Vec3(1, 2, 0.2 - 0.01), Mat3::Identity(), Vec3(0.5, 0.3, 0.2)};
  const BoxContact c = sat_collide(ground, box);
  ASSERT_TRUE(c.overlap);
  EXPECT_EQ(c.axis, 2);
  EXPECT_NEAR(c.depth, 0.01, 1e-14);
  EXPECT_NEAR((c.n - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.p - Vec3(1, 2, -0.005)).norm(), 0.0, 1e-14);
  // Swapped roles: normal flips, the axis is now a face of B.
  const BoxContact s = sat_collide(box, ground);
  EXPECT_TRUE(s.axis == 2 || s.axis == 5);  // equal overlaps on both z faces: A's face wins the tie
  EXPECT_NEAR(s.depth, 0.01, 1e-14);
  EXPECT_NEAR((s.n + Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.p - Vec3(1, 2, -0.005)).norm(), 0.0, 1e-14);
}

TEST(ContactSat, BoxOnItsEdgeTouchesAlongTheEdge) {
  const double r2 = std::sqrt(0.5);
  Obb ground{Vec3(0, 0, -1), Mat3::Identity(), Vec3(5, 5, 1)};
  Obb box{Vec3(0.3, 0.0, r2 - 0.01), Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()).toRotationMatrix(),
          Vec3(0.5, 0.5, 0.5)};
  const BoxContact c = sat_collide(ground, box);
  ASSERT_TRUE(c.overlap);
  EXPECT_EQ(c.axis, 2);
  EXPECT_NEAR(c.depth, 0.01, 1e-12);
  // Mid-point of the lowest edge, half the depth below the surface.
  EXPECT_NEAR((c.p - Vec3(0.3, 0.0, -0.005)).norm(), 0.0, 1e-12);
}

TEST(ContactSat, CrossedEdgesGiveAnEdgeEdgeAxis) {
  const double r2 = std::sqrt(0.5);
  Obb a{Vec3::Zero(), Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY()).toRotationMatrix(), Vec3::Constant(0.5)};
  Obb b{Vec3(0, 0, 2 * r2 - 0.02), Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()).toRotationMatrix(),
        Vec3::Constant(0.5)};
  const BoxContact c = sat_collide(a, b);
  ASSERT_TRUE(c.overlap);
  EXPECT_GE(c.axis, 6);
  EXPECT_NEAR(c.depth, 0.02, 1e-12);
  EXPECT_NEAR((c.n - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.p - Vec3(0, 0, r2 - 0.01)).norm(), 0.0, 1e-12);
}

TEST(ContactSat, SeparatedBoxesReportTheGap) {
  Obb a{Vec3::Zero(), Mat3::Identity(), Vec3::Constant(0.5)};
  Obb b{Vec3(1.3, 0.1, 0), Mat3::Identity(), Vec3::Constant(0.5)};
  const BoxContact c = sat_collide(a, b);
  EXPECT_FALSE(c.overlap);
  EXPECT_FALSE(sat_overlap(a, b));
  EXPECT_NEAR(c.depth, -0.3, 1e-14);
}

}  // namespace
}  // namespace hudsim::physics::contact
