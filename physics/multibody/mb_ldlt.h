// In-place LDL^T of a small dense symmetric positive definite matrix (row-major, lower triangle
// used; L unit lower triangular stored below the diagonal, D on the diagonal). No allocation.
#pragma once

namespace hudsim::physics {

// Returns -1 on success, else the index of the first non-positive (or non-finite) pivot.
// w: scratch of n doubles.
inline int ldlt_factor(double* A, int n, double* w) {
  for (int i = 0; i < n; ++i) {
    double* Ai = A + i * n;
    for (int j = 0; j < i; ++j) {
      const double* Aj = A + j * n;
      double s = Ai[j];
      for (int k = 0; k < j; ++k) s -= w[k] * Aj[k];
      w[j] = s;            // L(i,j) D(j)
      Ai[j] = s / Aj[j];   // L(i,j)
    }
    double d = Ai[i];
    for (int k = 0; k < i; ++k) d -= w[k] * Ai[k];
    if (!(d > 0.0)) return i;
    Ai[i] = d;
  }
  return -1;
}

// Solves (L D L^T) x = b in place (x holds b on entry).
inline void ldlt_solve(const double* A, int n, double* x) {
  for (int i = 0; i < n; ++i) {
    const double* Ai = A + i * n;
    double s = x[i];
    for (int k = 0; k < i; ++k) s -= Ai[k] * x[k];
    x[i] = s;
  }
  for (int i = 0; i < n; ++i) x[i] /= A[i * n + i];
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= A[k * n + i] * x[k];
    x[i] = s;
  }
}

}  // namespace hudsim::physics
