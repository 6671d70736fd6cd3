// The small dense LDL^T of the solver (fixed-size kernels up to 8, run-time size above) against
// Eigen's LLT on random symmetric positive definite systems of every size 1..14, and its report
// of the first non-positive pivot.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "physics/multibody/mb_ldlt.h"

namespace {
using namespace hudsim::physics;

TEST(Ldlt, SolvesRandomSpdSystemsOfEverySize) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 14; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd G(n, n);
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) G(i, k) = u(rng);
      const Eigen::MatrixXd M = G * G.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
      Eigen::VectorXd b(n);
      for (int i = 0; i < n; ++i) b(i) = u(rng);
      const Eigen::VectorXd ref = M.llt().solve(b);
      std::vector<double> A(n * n), x(b.data(), b.data() + n);
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) A[i * n + k] = M(i, k);  // row-major
      ASSERT_EQ(ldlt_factor(A.data(), n), -1) << n;
      ldlt_solve(A.data(), n, x.data());
      for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], ref(i), 1e-9 * (1.0 + std::abs(ref(i)))) << "n " << n;
    }
  }
}

TEST(Ldlt, ReportsTheFirstNonPositivePivot) {
  for (int n : {3, 12}) {
    std::vector<double> A(n * n, 0.0);
    for (int i = 0; i < n; ++i) A[i * n + i] = 1.0;
    A[2 * n + 2] = -1.0;  // third pivot negative
    EXPECT_EQ(ldlt_factor(A.data(), n), 2) << n;
    std::fill(A.begin(), A.end(), 0.0);
    for (int i = 0; i < n; ++i) A[i * n + i] = 1.0;
    A[1] = A[n] = 1.0;  // rows 0 and 1 equal: the second pivot is zero
    EXPECT_EQ(ldlt_factor(A.data(), n), 1) << n;
  }
}

}  // namespace
