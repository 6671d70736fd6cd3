// In-place LDL^T of a small dense symmetric positive definite matrix (row-major). Only the upper
// triangle is read; on return it holds L^T (unit diagonal implied) above the diagonal and 1/D on
// the diagonal (so the solve multiplies). Right-looking: every update is a contiguous row operation (no reduction chains), so the
// compiler vectorises it. No allocation.
#pragma once

#include <type_traits>

namespace hudsim::physics {

namespace detail {
// The same factorisation and solve with the size known at compile time: fully unrolled, no loop
// control, for the small systems of mechanisms (a four-bar's 3 x 3 costs less than half of the
// run-time-sized version).
template <int N>
inline int ldlt_factor_fixed(double* A) {
  for (int j = 0; j < N; ++j) {
    double* Aj = A + j * N;
    const double d = Aj[j];
    if (!(d > 0.0) || !(d < 1e300)) return j;
    const double inv = 1.0 / d;
    for (int i = j + 1; i < N; ++i) {
      const double f = Aj[i] * inv;
      double* Ai = A + i * N;
      for (int k = i; k < N; ++k) Ai[k] -= f * Aj[k];
    }
    for (int i = j + 1; i < N; ++i) Aj[i] *= inv;
    Aj[j] = inv;
  }
  return -1;
}
template <int N>
inline void ldlt_solve_fixed(const double* A, double* x) {
  for (int k = 0; k < N; ++k)
    for (int i = k + 1; i < N; ++i) x[i] -= A[k * N + i] * x[k];
  for (int i = 0; i < N; ++i) x[i] *= A[i * N + i];
  for (int i = N - 1; i >= 0; --i)
    for (int k = i + 1; k < N; ++k) x[i] -= A[i * N + k] * x[k];
}
constexpr int kFixedMax = 8;
template <class Fn>
inline decltype(auto) with_fixed_size(int n, Fn&& fn) {
  switch (n) {
    case 1: return fn(std::integral_constant<int, 1>{});
    case 2: return fn(std::integral_constant<int, 2>{});
    case 3: return fn(std::integral_constant<int, 3>{});
    case 4: return fn(std::integral_constant<int, 4>{});
    case 5: return fn(std::integral_constant<int, 5>{});
    case 6: return fn(std::integral_constant<int, 6>{});
    case 7: return fn(std::integral_constant<int, 7>{});
    default: return fn(std::integral_constant<int, 8>{});
  }
}
}  // namespace detail

// Returns -1 on success, else the index of the first non-positive (or non-finite) pivot.
inline int ldlt_factor(double* A, int n, double* /*scratch, unused*/ = nullptr) {
  if (n >= 1 && n <= detail::kFixedMax)
    return detail::with_fixed_size(n, [A](auto N) { return detail::ldlt_factor_fixed<decltype(N)::value>(A); });
  for (int j = 0; j < n; ++j) {
    double* Aj = A + j * n;
    const double d = Aj[j];
    if (!(d > 0.0) || !(d < 1e300)) return j;
    const double inv = 1.0 / d;
    // Rows i and i + 1 together: one pass over row j feeds both (half the loop overhead and loads
    // for the short rows of these small matrices). A zero factor leaves its row unchanged.
    int i = j + 1;
    for (; i + 1 < n; i += 2) {
      const double f0 = Aj[i] * inv, f1 = Aj[i + 1] * inv;
      if (f0 == 0.0 && f1 == 0.0) continue;  // tree sparsity: no coupling between branches
      double* __restrict A0 = A + i * n;
      double* __restrict A1 = A0 + n;
      const double* __restrict Ajr = Aj;
      A0[i] -= f0 * Ajr[i];
      for (int k = i + 1; k < n; ++k) {
        const double a = Ajr[k];
        A0[k] -= f0 * a;
        A1[k] -= f1 * a;
      }
    }
    if (i < n) {
      const double f = Aj[i] * inv;
      if (f != 0.0) A[i * n + i] -= f * Aj[i];
    }
    for (int i = j + 1; i < n; ++i) Aj[i] *= inv;
    Aj[j] = inv;
  }
  return -1;
}

// Solves (L D L^T) x = b in place (x holds b on entry).
inline void ldlt_solve(const double* A, int n, double* x) {
  if (n >= 1 && n <= detail::kFixedMax)
    return detail::with_fixed_size(n, [A, x](auto N) { detail::ldlt_solve_fixed<decltype(N)::value>(A, x); });
  for (int k = 0; k < n; ++k) {
    const double xk = x[k];
    const double* Ak = A + k * n;
    for (int i = k + 1; i < n; ++i) x[i] -= Ak[i] * xk;
  }
  for (int i = 0; i < n; ++i) x[i] *= A[i * n + i];
  for (int i = n - 1; i >= 0; --i) {
    const double* Ai = A + i * n;
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= Ai[k] * x[k];
    x[i] = s;
  }
}

}  // namespace hudsim::physics
