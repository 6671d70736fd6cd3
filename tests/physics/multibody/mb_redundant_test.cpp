// Redundant closed loops: two identical planar four-bars side by side (planes z = 0 and z = w)
// sharing the input link (crank) and the output link (rocker), like the two parallel linkages of a
// front loader. Tree: crank, rocker and two couplers (4 coordinates); two cut revolutes give 10
// constraint rows of which only 3 are independent (rank of Phi_z), so the mechanism keeps 1 DOF.
// Both loop methods must run through the redundant constraints conserving energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/physics.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace hudsim::physics {
namespace {
using testing::cut_at;
using testing::joint_at;
using testing::rod;

// Intersection (upper one, larger y) of the circles |x - c0| = r0 and |x - c1| = r1 in the plane z = 0.
Vec3 circle_intersection(const Vec3& c0, double r0, const Vec3& c1, double r1) {
  const Vec3 d = c1 - c0;
  const double L = d.norm();
  const double a = (r0 * r0 - r1 * r1 + L * L) / (2.0 * L);
  const double hgt = std::sqrt(r0 * r0 - a * a);
  const Vec3 e = d / L, n(-e.y(), e.x(), 0.0);
  const Vec3 p = c0 + a * e + hgt * n;
  return n.y() >= 0 ? p : c0 + a * e - hgt * n;
}

Model parallel_four_bars(LoopMethod loop) {
  const double w = 0.25;  // distance between the two linkage planes, m
  const Vec3 A(0, 0, 0), D(1.0, 0, 0), B(0, 0.3, 0);
  const Vec3 C = circle_intersection(B, 1.0, D, 0.8);
  const Vec3 dz(0, 0, w);
  ModelBuilder b("parallel_four_bars");
  const int crank = rod(b, "crank", A, B, 1.0);
  const int rocker = rod(b, "rocker", D, C, 1.0);
  const int coupler1 = rod(b, "coupler1", B, C, 1.0);
  const int coupler2 = rod(b, "coupler2", B + dz, C + dz, 1.0);
  joint_at(b, "crank_pivot", JointType::kRevolute, 0, crank, A, Vec3::UnitZ(), {}, {2.0});
  joint_at(b, "rocker_pivot", JointType::kRevolute, 0, rocker, D, Vec3::UnitZ());
  joint_at(b, "crank_coupler1", JointType::kRevolute, crank, coupler1, B, Vec3::UnitZ());
  joint_at(b, "crank_coupler2", JointType::kRevolute, crank, coupler2, B + dz, Vec3::UnitZ());
  cut_at(b, "coupler1_rocker", JointType::kRevolute, coupler1, rocker, C, Vec3::UnitZ());
  cut_at(b, "coupler2_rocker", JointType::kRevolute, coupler2, rocker, C + dz, Vec3::UnitZ());
  b.set_gravity(Vec3(0, -9.81, 0));
  b.set_integrator(loop == LoopMethod::kAli3p ? Integrator::kTrapezoidal : Integrator::kRk4);
  b.set_loop(loop);
  return b.build();
}

TEST(Redundant, ParallelFourBarsSharingInputAndOutputLinksKeepOneDof) {
  for (LoopMethod loop : {LoopMethod::kPenalty, LoopMethod::kAli3p, LoopMethod::kLagrange}) {
    examples::Simulation sim(parallel_four_bars(loop));
    EXPECT_EQ(sim.model().nv, 4);
    EXPECT_EQ(sim.model().constraint_count(), 10);
    EXPECT_EQ(degrees_of_freedom(sim.model(), sim.state(), sim.workspace()), 1) << "loop " << static_cast<int>(loop);
    const Model& m = sim.model();
    const int crank = m.joints[m.find_joint("crank_pivot")].q_start;
    const int c1 = m.joints[m.find_joint("crank_coupler1")].q_start;
    const int c2 = m.joints[m.find_joint("crank_coupler2")].q_start;
    const double crank0 = sim.state().q[crank];
    const double E0 = sim.energy();
    double dE = 0.0, err = 0.0, turned = 0.0, split = 0.0;
    for (int i = 0; i < 7692; ++i) {  // 10 s
      ASSERT_TRUE(sim.step().ok()) << describe(sim.model(), sim.step());
      if (i % 10 == 0) {
        dE = std::max(dE, std::abs(sim.energy() - E0));
        err = std::max(err, sim.closure_error());
      }
      const State& s = sim.state();
      turned = std::max(turned, std::abs(s.q[crank] - crank0));
      // the two couplers stay parallel (same relative angle to the crank)
      split = std::max(split, std::abs(s.q[c1] - s.q[c2]));
    }
    std::printf("parallel four-bars, loop %d: dE %.3g J, closure %.3g m, coupler split %.3g rad\n", static_cast<int>(loop), dE, err, split);
    EXPECT_GT(turned, 0.5) << "the mechanism moves";
    EXPECT_LT(split, 1e-6) << "loop " << static_cast<int>(loop);
    EXPECT_LT(dE, loop == LoopMethod::kPenalty ? 1e-4 : 5e-2) << "loop " << static_cast<int>(loop);
    EXPECT_LT(err, 1e-6) << "loop " << static_cast<int>(loop);
  }
}

}  // namespace
}  // namespace hudsim::physics
