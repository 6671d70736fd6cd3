// The ready-made models: assembled consistently, energy conserved and loops closed over a run,
// for each integrator and loop-closure method.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/physics.h"

namespace hudsim::physics::examples {
namespace {

struct Case {
  Integrator integrator;
  LoopMethod loop;
  const char* name;
  double energy_tol;   // J over 2 s
  double closure_tol;  // m
};

class FourBar : public ::testing::TestWithParam<Case> {};

TEST_P(FourBar, ConservesEnergyAndClosesOverTwoSeconds) {
  Simulation sim(four_bar(GetParam().integrator, GetParam().loop));
  // Assembly: crank kept at 90 degrees, C at the closed-form intersection of the two circles.
  const State& s = sim.state();
  EXPECT_NEAR(s.q[0], FourBarSpec::crank_angle0, 1e-12);
  EXPECT_LT(sim.closure_error(), 1e-11);
  const double E0 = sim.energy();
  double max_err = 0.0, max_dE = 0.0;
  for (int i = 0; i < 1538; ++i) {  // 2 s
    ASSERT_TRUE(sim.step().ok()) << describe(sim.model(), sim.step());
    max_err = std::max(max_err, sim.closure_error());
    max_dE = std::max(max_dE, std::abs(sim.energy() - E0));
  }
  EXPECT_LT(max_dE, GetParam().energy_tol) << GetParam().name;
  EXPECT_LT(max_err, GetParam().closure_tol) << GetParam().name;
  // the crank has moved (the mechanism falls under gravity)
  EXPECT_GT(std::abs(sim.state().q[0] - FourBarSpec::crank_angle0), 0.5);
}

INSTANTIATE_TEST_SUITE_P(Methods, FourBar,
                         // the targets of issue 3 (1e-5 J, 1e-7 m) for RK4; the second-order trapezoidal
                         // rule is looser in energy, and ALI3-P closes the loops to the Newton tolerance
                         ::testing::Values(Case{Integrator::kRk4, LoopMethod::kPenalty, "rk4_penalty", 1e-5, 1e-7},
                                           Case{Integrator::kTrapezoidal, LoopMethod::kPenalty, "trap_penalty", 1e-3, 5e-5},
                                           Case{Integrator::kTrapezoidal, LoopMethod::kAli3p, "trap_ali3p", 1e-3, 1e-9}),
                         [](const auto& info) { return std::string(info.param.name); });

// The free chain whips its light base up to ~110 rad/s: RK4's energy error at h = 1.3 ms is ~1e-2 J
// over 2 s and falls with the fourth power of h (the continuous dynamics conserve energy exactly).
TEST(Chain13, Rk4EnergyErrorIsFourthOrder) {
  double dE[2];
  for (int k = 0; k < 2; ++k) {
    const double h = 1.3e-3 / (1 << k);
    Simulation sim(chain13(Integrator::kRk4, h));
    EXPECT_EQ(sim.model().nv, 18);
    EXPECT_EQ(sim.model().body_count(), 14);  // ground + 13
    const double E0 = sim.energy();
    const int n = static_cast<int>(std::lround(1.0 / h));
    for (int i = 0; i < n; ++i) ASSERT_TRUE(sim.step().ok());
    dE[k] = std::abs(sim.energy() - E0);
  }
  EXPECT_LT(dE[0], 2e-2);
  EXPECT_GT(dE[0] / dE[1], 10.0);  // 16 for a fourth-order method
  EXPECT_LT(dE[0] / dE[1], 25.0);
}

TEST(Tree13ThreeLoops, AssemblesWithSevenDofAndStaysClosed) {
  Simulation sim(tree13_three_loops());
  EXPECT_EQ(degrees_of_freedom(sim.model(), sim.state(), sim.workspace()), 7);
  const double E0 = sim.energy();
  double max_err = 0.0;
  for (int i = 0; i < 770; ++i) {
    ASSERT_TRUE(sim.step().ok());
    max_err = std::max(max_err, sim.closure_error());
  }
  EXPECT_LT(max_err, 1e-6);
  EXPECT_LT(std::abs(sim.energy() - E0), 1e-4);
}

}  // namespace
}  // namespace hudsim::physics::examples
