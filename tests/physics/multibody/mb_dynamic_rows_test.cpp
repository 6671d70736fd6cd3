// Model::dynamic_rows: the closure rows a planar structure keeps constant are left out of the
// equations of motion. Which rows are dropped (planar four-bar, slider-crank with a prismatic
// guide, a four-bar in a tilted plane, a spatial RSSR loop, a loop on a floating base), and that
// the accelerations of the penalty method are those of the full row set at random states.
#include <gtest/gtest.h>

#include <random>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_loop_closure.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace {
using namespace hudsim::physics;
using namespace hudsim::physics::testing;

// A four-bar in the plane through the origin normal to n (ground pivots A and D).
Model four_bar_in_plane(const Vec3& n, bool floating_base = false) {
  const Vec3 e1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  const Vec3 e2 = n.cross(e1);
  auto P = [&](double x, double y) { return Vec3(x * e1 + y * e2); };
  ModelBuilder b("four_bar");
  int ground = 0;
  if (floating_base) {
    ground = b.add_body("base", 5.0, Vec3::Zero(), 0.5 * Mat3::Identity());
    b.add_joint("free", JointType::kFloating, 0, {}, ground, {}, {}, {0.1, 0.0, 0.0, 0.2, 0.3, -0.1});
  }
  const Vec3 A = P(0, 0), B = P(0, 0.3), D = P(1, 0);
  // C on both circles, |C - B| = 1 and |C - D| = 0.8, in plane coordinates.
  const double bx = 0, by = 0.3, dx = 1, dy = 0;
  const double dd = std::hypot(dx - bx, dy - by);
  const double a = (1.0 - 0.64 + dd * dd) / (2 * dd), hh = std::sqrt(1.0 - a * a);
  const double mx = bx + a * (dx - bx) / dd, my = by + a * (dy - by) / dd;
  const Vec3 C = P(mx + hh * (dy - by) / dd, my - hh * (dx - bx) / dd);
  const int crank = rod(b, "crank", A, B, 1.0, 0.02);
  const int coupler = rod(b, "coupler", B, C, 1.0, 0.02);
  const int rocker = rod(b, "rocker", D, C, 1.0, 0.02);
  joint_at(b, "crank_pivot", JointType::kRevolute, ground, crank, A, n, {}, {2.0});
  joint_at(b, "crank_coupler", JointType::kRevolute, crank, coupler, B, n);
  joint_at(b, "rocker_pivot", JointType::kRevolute, ground, rocker, D, n);
  cut_at(b, "coupler_rocker", JointType::kRevolute, coupler, rocker, C, n);
  b.set_gravity(Vec3(0, -9.81, 0));
  return b.build();
}

// Penalty accelerations with the model's dynamic rows and with every row, at perturbed states.
void expect_same_dynamics(Model m) {
  Model full = m;
  full.dynamic_rows = full.rows;
  Workspace ws = make_workspace(m), wf = make_workspace(full);
  State s = make_state(m);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 0.3);
  for (int trial = 0; trial < 10; ++trial) {
    for (double& q : s.q) q += 0.01 * g(rng);  // off the constraint manifold too
    normalize_positions(m, s.q.data());
    for (double& v : s.v) v = g(rng);
    std::vector<double> a(m.nv), af(m.nv);
    ASSERT_TRUE(forward_dynamics(m, 0.0, s.q.data(), s.v.data(), s.x.data(), a.data(), ws));
    ASSERT_TRUE(forward_dynamics(full, 0.0, s.q.data(), s.v.data(), s.x.data(), af.data(), wf));
    for (int i = 0; i < m.nv; ++i) EXPECT_NEAR(a[i], af[i], 1e-9 * (1.0 + std::abs(af[i]))) << "coordinate " << i;
  }
}

TEST(DynamicRows, PlanarFourBarKeepsItsTwoInPlanePointRows) {
  const Model m = four_bar_in_plane(Vec3::UnitZ());
  ASSERT_EQ(m.constraint_count(), 5);
  ASSERT_EQ(m.dynamic_row_count(), 2);
  for (const ClosureRow& r : m.dynamic_rows) {
    EXPECT_EQ(r.kind, ClosureRow::kPoint);
    EXPECT_NE(r.axis, 2);
  }
  expect_same_dynamics(m);
  // The shipped example too.
  EXPECT_EQ(examples::four_bar().dynamic_row_count(), 2);
}

TEST(DynamicRows, TiltedPlaneDropsTheAxisRowsButKeepsEveryWorldPointRow) {
  const Model m = four_bar_in_plane(Vec3(1, 1, 1).normalized());
  EXPECT_EQ(m.dynamic_row_count(), 3);  // x, y, z point rows; the two axis rows are constant
  expect_same_dynamics(m);
}

TEST(DynamicRows, LoopOnAFloatingBaseKeepsEveryRow) {
  const Model m = four_bar_in_plane(Vec3::UnitZ(), true);
  EXPECT_EQ(m.dynamic_row_count(), m.constraint_count());
}

TEST(DynamicRows, SliderCrankWithPrismaticGuideIsPlanar) {
  ModelBuilder b("slider_crank");
  const Vec3 B(0.2, 0, 0), C(0.8, 0, 0);
  const int crank = rod(b, "crank", Vec3::Zero(), B, 1.0);
  const int conrod = rod(b, "conrod", B, C, 1.0);
  const int slider = b.add_body("slider", 0.5, C, 0.01 * Mat3::Identity());
  joint_at(b, "crank_pivot", JointType::kRevolute, 0, crank, Vec3::Zero(), Vec3::UnitZ(), {0.3}, {10.0});
  joint_at(b, "crank_pin", JointType::kRevolute, crank, conrod, B, Vec3::UnitZ());
  joint_at(b, "guide", JointType::kPrismatic, 0, slider, C, Vec3::UnitX());
  cut_at(b, "wrist_pin", JointType::kRevolute, conrod, slider, C, Vec3::UnitZ());
  b.set_gravity(Vec3(0, -9.81, 0));
  const Model m = b.build();
  EXPECT_EQ(m.dynamic_row_count(), 2);
  expect_same_dynamics(m);
}

TEST(DynamicRows, SpatialLoopKeepsEveryRow) {
  ModelBuilder b("rssr");
  add_rssr(b);
  const Model m = b.build();
  EXPECT_EQ(m.dynamic_row_count(), m.constraint_count());
}

}  // namespace
