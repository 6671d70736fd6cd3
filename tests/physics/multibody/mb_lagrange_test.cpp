// LoopMethod::kLagrange: the accelerations of the Lagrange-multiplier solve satisfy the
// constraint accelerations of Baumgarte's stabilisation exactly and the equations of motion with
// a constraint force in the range of Phi_z^T; the penalty solve tends to them as alpha grows; on
// the four-bar the energy error of RK4 falls at fourth order with the step (no penalty
// floor).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/physics.h"

namespace {
using namespace hudsim::physics;

Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> rows(const std::vector<double>& v,
                                                                                              int r, int c) {
  return {v.data(), r, c};
}

TEST(Lagrange, AccelerationsSatisfyTheConstraintsAndTheEquationsOfMotion) {
  Model m = examples::four_bar(Integrator::kRk4, LoopMethod::kLagrange);
  Workspace ws = make_workspace(m);
  State s = make_state(m);
  examples::Simulation sim(m);  // an assembled state to start from
  s = sim.state();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const int nv = m.nv, nc = m.dynamic_row_count();
  for (int trial = 0; trial < 10; ++trial) {
    for (double& q : s.q) q += 1e-3 * g(rng);  // off the manifold: the Baumgarte terms act
    for (double& v : s.v) v = 2.0 * g(rng);
    std::vector<double> a(nv);
    ASSERT_TRUE(evaluate_terms(m, 0.0, s.q.data(), s.v.data(), s.x.data(), ws));
    ASSERT_TRUE(lagrange_dynamics(m, a.data(), ws));
    const Eigen::Map<const Eigen::VectorXd> av(a.data(), nv);
    const auto P = rows(ws.Phi_z, nc, nv);
    const auto M = rows(ws.Mz, nv, nv);
    const double xi = m.loop.xi, om = m.loop.omega;
    for (int r = 0; r < nc; ++r) {
      const double target = -(ws.bias[r] + 2 * xi * om * ws.phidot[r] + om * om * ws.phi[r]);
      EXPECT_NEAR(P.row(r).dot(av), target, 1e-9 * (1.0 + std::abs(target))) << "row " << r;
    }
    // Mz a - Qz = -Phi_z^T lambda: the residual has no part outside the range of Phi_z^T.
    const Eigen::VectorXd res = M * av - Eigen::Map<const Eigen::VectorXd>(ws.Qz.data(), nv);
    const Eigen::VectorXd lambda = P.transpose().colPivHouseholderQr().solve(res);
    EXPECT_LT((P.transpose() * lambda - res).norm(), 1e-9 * (1.0 + res.norm()));
    EXPECT_GT(res.norm(), 1e-3);  // the constraint force is there
  }
}

TEST(Lagrange, PenaltyAccelerationsTendToThemAsAlphaGrows) {
  examples::Simulation sim(examples::four_bar(Integrator::kRk4, LoopMethod::kLagrange));
  Model m = sim.model();
  Workspace ws = make_workspace(m);
  State s = sim.state();
  s.v = {1.0, -0.5, 0.7};  // not consistent: the penalty and Baumgarte terms both act
  std::vector<double> aL(m.nv), aP(m.nv);
  ASSERT_TRUE(forward_dynamics(m, 0.0, s.q.data(), s.v.data(), s.x.data(), aL.data(), ws));
  double previous = INFINITY;
  for (double alpha : {1e5, 1e6, 1e7}) {
    m.loop.method = LoopMethod::kPenalty;
    m.loop.alpha = alpha;
    ASSERT_TRUE(forward_dynamics(m, 0.0, s.q.data(), s.v.data(), s.x.data(), aP.data(), ws));
    double d = 0.0;
    for (int i = 0; i < m.nv; ++i) d = std::max(d, std::abs(aP[i] - aL[i]));
    EXPECT_LT(d, 0.2 * previous) << "alpha " << alpha;  // O(1/alpha)
    previous = d;
  }
  EXPECT_LT(previous, 1e-4);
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
