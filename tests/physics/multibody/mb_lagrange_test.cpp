// LoopMethod::kLagrange: the accelerations of the Lagrange-multiplier solve equal those of an
// independent one-coordinate four-bar (mb_planar_four_bar_reference.h); the penalty solve tends
// to them as alpha grows; on the four-bar the energy error of RK4 falls at fourth order
// with the step (no penalty floor).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/physics.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace {
using namespace hudsim::physics;
using hudsim::physics::testing::PlanarFourBar;

// The joint coordinates and rates of the builder's model (planar_four_bar_builder at t2_0) at
// another crank angle t2 and rate w2, from the reference's closed-form kinematics.
struct FourBarState {
  std::vector<double> q, v;
};
FourBarState state_at(const PlanarFourBar& r, double t2_0, double t2, double w2) {
  auto angles = [&](double t) {
    const PlanarFourBar::Kinematics k = r.kinematics(t);
    return std::array<double, 3>{t, std::atan2(k.u3.y, k.u3.x), std::atan2(k.u4.y, k.u4.x)};
  };
  const auto a0 = angles(t2_0), a = angles(t2);
  const PlanarFourBar::Kinematics k = r.kinematics(t2);
  auto wrap = [](double x) { return std::remainder(x, 2.0 * M_PI); };
  return {{t2 - t2_0, wrap((a[1] - a[0]) - (a0[1] - a0[0])), wrap(a[2] - a0[2])},
          {w2, (k.t3p - 1.0) * w2, k.t4p * w2}};
}

// The accelerations of the Lagrange solve at consistent states (where the Baumgarte terms
// vanish) against the independent one-coordinate four-bar: the crank's from Lagrange's equation,
// the coupler's and the rocker's from the kinematic coefficients. In the xy plane (2 dynamic
// rows) and in a plane tilted about x (3 rows, one of them redundant), with a spring and a torque.
TEST(Lagrange, AccelerationsEqualAnIndependentFourBar) {
  PlanarFourBar r;  // the four-bar: ground 1 m, crank 0.3, coupler 1, rocker 0.8, 1 kg rods
  r.stiffness = 300.0, r.sx = 0.2, r.sy = 0.9, r.sa = 0.6, r.rest = 0.3, r.torque = 2.0;
  const double t2_0 = 1.2;
  for (double tilt : {0.0, 0.7}) {
    ModelBuilder b = hudsim::physics::testing::planar_four_bar_builder(r, t2_0, 0.0, tilt, -2.0);
    b.set_loop(LoopMethod::kLagrange);
    const Model m = b.build();
    EXPECT_EQ(m.dynamic_row_count(), tilt == 0.0 ? 2 : 3);  // tilted: the axis rows stay constant, the 3 point rows remain
    Workspace ws = make_workspace(m);
    std::vector<double> x, a(m.nv);
    int checked = 0;
    for (double t2 = 0.0; t2 < 6.2; t2 += 0.5) {
      for (double w2 : {0.0, 3.0, -7.0}) {
        const FourBarState st = state_at(r, t2_0, t2, w2);
        ASSERT_TRUE(evaluate_terms(m, 0.0, st.q.data(), st.v.data(), x.data(), ws));
        ASSERT_TRUE(lagrange_dynamics(m, a.data(), ws));
        const PlanarFourBar::Kinematics k = r.kinematics(t2);
        const double t2dd = r.acceleration(t2, w2);
        const double t3dd = k.t3p * t2dd + k.t3pp * w2 * w2, t4dd = k.t4p * t2dd + k.t4pp * w2 * w2;
        const double scale = 1.0 + std::abs(t2dd);
        EXPECT_NEAR(a[0], t2dd, 1e-9 * scale) << "tilt " << tilt << " t2 " << t2 << " w2 " << w2;
        EXPECT_NEAR(a[1], t3dd - t2dd, 1e-9 * scale) << "tilt " << tilt << " t2 " << t2 << " w2 " << w2;
        EXPECT_NEAR(a[2], t4dd, 1e-9 * scale) << "tilt " << tilt << " t2 " << t2 << " w2 " << w2;
        ++checked;
      }
    }
    EXPECT_EQ(checked, 13 * 3);
  }
}

TEST(Lagrange, PenaltyAccelerationsTendToThemAsAlphaGrows) {
  PlanarFourBar r;
  const double t2_0 = 1.2, t2 = 2.0, w2 = 4.0;
  ModelBuilder b = hudsim::physics::testing::planar_four_bar_builder(r, t2_0, 0.0);
  Model m = b.build();
  Workspace ws = make_workspace(m);
  const FourBarState st = state_at(r, t2_0, t2, w2);
  std::vector<double> x, aP(m.nv);
  const double expected = r.acceleration(t2, w2);
  double previous = INFINITY;
  for (double alpha : {1e3, 1e4, 1e5}) {
    m.loop.method = LoopMethod::kPenalty;
    m.loop.alpha = alpha;
    ASSERT_TRUE(forward_dynamics(m, 0.0, st.q.data(), st.v.data(), x.data(), aP.data(), ws));
    const double d = std::abs(aP[0] - expected);
    EXPECT_LT(d, 0.2 * previous) << "alpha " << alpha;  // O(1/alpha)
    previous = d;
  }
  EXPECT_LT(previous, 1e-3 * std::abs(expected));
}

double four_bar_drift(double h) {
  examples::Simulation sim(examples::four_bar(Integrator::kRk4, LoopMethod::kLagrange, h));
  const double E0 = sim.energy();
  double dE = 0.0;
  const long n = std::lround(10.0 / h);
  for (long i = 0; i < n; ++i) {
    EXPECT_TRUE(sim.step().ok());
    if (i % 5 == 0) dE = std::max(dE, std::abs(sim.energy() - E0));
  }
  return dE;
}

TEST(Lagrange, FourBarEnergyErrorFallsAtFourthOrder) {
  const double d1 = four_bar_drift(1.3e-3), d2 = four_bar_drift(0.65e-3);
  EXPECT_LT(d1, 2e-7);       // measured 6.4e-8 J over 10 s (penalty: 2.3e-6 J)
  EXPECT_LT(d2, d1 / 8.0);   // measured 4.1e-9 J: a ratio of 16 = 2^4
}

}  // namespace
