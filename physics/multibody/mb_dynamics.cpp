#include "physics/multibody/mb_dynamics.h"

#include <algorithm>
#include <cmath>

#include "physics/multibody/mb_articulated.h"
#include "physics/multibody/mb_forces.h"
#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_ldlt.h"
#include "physics/multibody/mb_loop_closure.h"
#include "physics/multibody/mb_mass_matrix.h"

namespace hudsim::physics {

bool evaluate_terms(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws) {
  fwd_position_base_to_tip(m, q, ws);
  fwd_velocity_base_to_tip(m, v, ws);
  if (!applied_loads(m, t, q, v, x, ws)) return false;
  mass_matrix_tip_to_base(m, ws);
  if (!m.dynamic_rows.empty()) closure_terms(m, ws, ClosureRows::kDynamic);
  return true;
}

void add_constraint_stiffness(const Model& m, double s, const double* Pz, double* A) {
  // upper triangle only: that is what ldlt_factor reads
  const int nv = m.nv, nc = m.dynamic_row_count();
  for (int r = 0; r < nc; ++r) {
    const double* row = Pz + r * nv;
    for (int i = 0; i < nv; ++i) {
      const double ri = s * row[i];
      if (ri == 0.0) continue;  // sparse rows: most columns are off the loop
      double* Ai = A + i * nv;
      for (int k = i; k < nv; ++k) Ai[k] += ri * row[k];
    }
  }
}

void add_constraint_force(const Model& m, double s, const double* Pz, const double* c, double* y) {
  const int nv = m.nv, nc = m.dynamic_row_count();
  for (int r = 0; r < nc; ++r) {
    const double sc = s * c[r];
    const double* row = Pz + r * nv;
    for (int i = 0; i < nv; ++i) y[i] += sc * row[i];
  }
}

static bool factor_and_solve(const Model& m, Workspace& ws, double* a) {
  const int bad = ldlt_factor(ws.A.data(), m.nv, ws.tmp.data());
  if (bad >= 0) {
    ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, 0.0};
    return false;
  }
  ldlt_solve(ws.A.data(), m.nv, a);
  return true;
}

namespace {
// Penalty solve with the size known at compile time (mechanisms of up to 8 coordinates): the
// matrix assembly, factorisation and solve unroll completely; same arithmetic, same order.
template <int N>
bool penalty_fixed(const Model& m, double* a, Workspace& ws) {
  double* A = ws.A.data();
  const double* Mz = ws.Mz.data();
  for (int i = 0; i < N; ++i)
    for (int k = i; k < N; ++k) A[i * N + k] = Mz[i * N + k];
  double y[N];
  for (int i = 0; i < N; ++i) y[i] = ws.Qz[i];
  const int nc = m.dynamic_row_count();
  const double alpha = m.loop.alpha, c1 = 2.0 * m.loop.xi * m.loop.omega, c0 = m.loop.omega * m.loop.omega;
  for (int r = 0; r < nc; ++r) {
    const double* row = ws.Phi_z.data() + r * N;
    const double tr = alpha * (ws.bias[r] + c1 * ws.phidot[r] + c0 * ws.phi[r]);
    for (int i = 0; i < N; ++i) {
      const double ri = alpha * row[i];
      y[i] -= tr * row[i];
      for (int k = i; k < N; ++k) A[i * N + k] += ri * row[k];
    }
  }
  const int bad = detail::ldlt_factor_fixed<N>(A);
  if (bad >= 0) {
    ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, 0.0};
    return false;
  }
  detail::ldlt_solve_fixed<N>(A, y);
  for (int i = 0; i < N; ++i) a[i] = y[i];
  return true;
}
}  // namespace

bool penalty_dynamics(const Model& m, double* a, Workspace& ws) {
  const int nv = m.nv;
  if (nv >= 1 && nv <= detail::kFixedMax)
    return detail::with_fixed_size(nv, [&](auto N) { return penalty_fixed<decltype(N)::value>(m, a, ws); });
  std::copy(ws.Mz.begin(), ws.Mz.end(), ws.A.begin());
  for (int i = 0; i < nv; ++i) a[i] = ws.Qz[i];
  const int nc = m.dynamic_row_count();
  if (nc > 0) {
    const double alpha = m.loop.alpha, xi = m.loop.xi, om = m.loop.omega;
    add_constraint_stiffness(m, alpha, ws.Phi_z.data(), ws.A.data());
    for (int r = 0; r < nc; ++r) ws.tmp_c[r] = ws.bias[r] + 2.0 * xi * om * ws.phidot[r] + om * om * ws.phi[r];
    add_constraint_force(m, -alpha, ws.Phi_z.data(), ws.tmp_c.data(), a);
  }
  return factor_and_solve(m, ws, a);
}

namespace {
// The Lagrange-multiplier solve; N > 0: the number of coordinates known at compile time (the
// loops over coordinates unroll), N = 0: run time.
template <int N>
bool lagrange_solve(const Model& m, double* a, Workspace& ws) {
  const int nv = N > 0 ? N : m.nv, nc = m.dynamic_row_count();
  double* A = ws.A.data();
  std::copy(ws.Mz.begin(), ws.Mz.end(), ws.A.begin());
  int bad;
  if constexpr (N > 0) bad = detail::ldlt_factor_fixed<N>(A);
  else bad = ldlt_factor(A, nv);
  if (bad >= 0) {
    ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, 0.0};
    return false;
  }
  auto solve = [&](double* x) {
    if constexpr (N > 0) detail::ldlt_solve_fixed<N>(A, x);
    else ldlt_solve(A, nv, x);
  };
  // a0 = Mz^-1 Qz;  MinvPt row r = Mz^-1 (row r of Phi_z)
  for (int i = 0; i < nv; ++i) a[i] = ws.Qz[i];
  solve(a);
  for (int r = 0; r < nc; ++r) {
    double* y = ws.MinvPt.data() + r * nv;
    for (int i = 0; i < nv; ++i) y[i] = ws.Phi_z[r * nv + i];
    solve(y);
  }
  // S lambda = Phi_z a0 + bias + 2 xi om Phidot + om^2 Phi, so that a = a0 - Y^T lambda gives
  // Phi_z a = -(bias + 2 xi om Phidot + om^2 Phi).
  const double c1 = 2.0 * m.loop.xi * m.loop.omega, c0 = m.loop.omega * m.loop.omega;
  double smax = 0.0;
  for (int r = 0; r < nc; ++r) {
    const double* pr = ws.Phi_z.data() + r * nv;
    double s0 = ws.bias[r] + c1 * ws.phidot[r] + c0 * ws.phi[r];
    for (int i = 0; i < nv; ++i) s0 += pr[i] * a[i];
    ws.tmp_c[r] = s0;
    for (int k = r; k < nc; ++k) {
      const double* yk = ws.MinvPt.data() + k * nv;
      double s = 0.0;
      for (int i = 0; i < nv; ++i) s += pr[i] * yk[i];
      ws.S[r * nc + k] = s;
    }
    smax = std::max(smax, ws.S[r * nc + r]);
  }
  // Redundant rows make S singular: a relative regularisation keeps it positive definite; the
  // multiplier it leaves in a null direction n of S does not act (Phi_z^T n = 0).
  for (int r = 0; r < nc; ++r) ws.S[r * nc + r] += 1e-12 * smax + 1e-300;
  if (ldlt_factor(ws.S.data(), nc) >= 0) {
    ws.status = Status{Status::kSingular, -1, -1, -1, 0.0};
    return false;
  }
  ldlt_solve(ws.S.data(), nc, ws.tmp_c.data());
  for (int r = 0; r < nc; ++r) {
    const double l = ws.tmp_c[r];
    const double* y = ws.MinvPt.data() + r * nv;
    for (int i = 0; i < nv; ++i) a[i] -= l * y[i];
  }
  return true;
}
}  // namespace

bool lagrange_dynamics(const Model& m, double* a, Workspace& ws) {
  if (m.nv >= 1 && m.nv <= detail::kFixedMax)
    return detail::with_fixed_size(m.nv, [&](auto N) { return lagrange_solve<decltype(N)::value>(m, a, ws); });
  return lagrange_solve<0>(m, a, ws);
}

bool ali3p_start_dynamics(const Model& m, double* a, Workspace& ws) {
  const int nv = m.nv, nc = m.dynamic_row_count();
  const double alpha_a = 0.25 * m.h * m.h * m.loop.alpha;
  std::copy(ws.Mz.begin(), ws.Mz.end(), ws.A.begin());
  add_constraint_stiffness(m, alpha_a, ws.Phi_z.data(), ws.A.data());
  const int bad = ldlt_factor(ws.A.data(), nv, ws.tmp.data());
  if (bad >= 0) {
    ws.status = Status{Status::kSingular, m.v_body[bad], m.v_body[bad] - 1, -1, 0.0};
    return false;
  }
  double* lambda = ws.tmp_c.data();
  for (int c = 0; c < nc; ++c) lambda[c] = 0.0;
  for (int i = 0; i < nv; ++i) a[i] = 0.0;
  // The multiplier error contracts by 1 / (1 + alpha_a mu) per pass (mu: the nonzero eigenvalues
  // of Phi_z Mz^-1 Phi_z^T, ~1 / m_loop and larger): a few passes reach round-off.
  double prev = INFINITY;
  for (int it = 0; it < 100; ++it) {
    for (int i = 0; i < nv; ++i) ws.rhs[i] = ws.Qz[i];
    // rhs = Qz - Phi_z^T (lambda + alpha_a bias)
    for (int r = 0; r < nc; ++r) {
      const double f = lambda[r] + alpha_a * ws.bias[r];
      const double* row = ws.Phi_z.data() + r * nv;
      for (int i = 0; i < nv; ++i) ws.rhs[i] -= f * row[i];
    }
    ldlt_solve(ws.A.data(), nv, ws.rhs.data());
    double da = 0.0, amax = 0.0;
    for (int i = 0; i < nv; ++i) {
      da = std::max(da, std::abs(ws.rhs[i] - a[i]));
      amax = std::max(amax, std::abs(ws.rhs[i]));
      a[i] = ws.rhs[i];
    }
    for (int r = 0; r < nc; ++r) {
      const double* row = ws.Phi_z.data() + r * nv;
      double c = ws.bias[r];
      for (int i = 0; i < nv; ++i) c += row[i] * a[i];
      lambda[r] += alpha_a * c;
    }
    // converged to round-off, or no longer contracting at the level of round-off
    if (da <= 1e-15 * amax || (it > 2 && da >= 0.5 * prev && da <= 1e-10 * amax)) break;
    prev = da;
  }
  return true;
}

bool closed_loop_dynamics(const Model& m, double* a, Workspace& ws) {
  if (m.dynamic_row_count() > 0) {
    if (m.loop.method == LoopMethod::kLagrange) return lagrange_dynamics(m, a, ws);
    if (m.loop.method == LoopMethod::kAli3p) return ali3p_start_dynamics(m, a, ws);
  }
  return penalty_dynamics(m, a, ws);
}

bool forward_dynamics(const Model& m, double t, const double* q, const double* v, const double* x, double* a,
                      Workspace& ws) {
  if (m.rows.empty()) {  // open tree: O(n) articulated-body recursion, no Mz
    fwd_position_base_to_tip(m, q, ws);
    fwd_velocity_base_to_tip(m, v, ws);
    if (!applied_loads(m, t, q, v, x, ws)) return false;
    return articulated_dynamics(m, a, ws);
  }
  if (!evaluate_terms(m, t, q, v, x, ws)) return false;
  return closed_loop_dynamics(m, a, ws);
}

double mechanical_energy(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws) {
  fwd_position_base_to_tip(m, q, ws);
  fwd_velocity_base_to_tip(m, v, ws);
  double E = 0.0;
  for (int j = 1; j < m.body_count(); ++j) {
    const BodyKinematics& K = ws.body[j];
    const Body& B = m.bodies[j];
    const Vec3 vG = K.point_velocity(K.p_WBcm);
    const Vec3 w_B = K.R_WB.transpose() * K.w_WB;
    E += 0.5 * B.mass * vG.squaredNorm() + 0.5 * w_B.dot(B.I_Bcm_B * w_B) - B.mass * m.gravity_W.dot(K.p_WBcm);
  }
  for (const Spring& s : m.springs) {
    const Vec3 d = ws.body[s.body_b].point_position(s.p_BcmB_B) - ws.body[s.body_a].point_position(s.p_AcmA_A);
    const double e = d.norm() - s.rest_length;
    E += 0.5 * s.stiffness * e * e;
  }
  if (!m.elements.empty()) {
    const ElementContext ctx = element_context(m, t, q, v, ws);
    for (std::size_t e = 0; e < m.elements.size(); ++e) {
      const std::size_t n = m.elements[e]->state_count();
      E += m.elements[e]->stored_energy(ctx, std::span<const double>(x + m.element_state_start[e], n));
    }
  }
  return E;
}

double mechanical_energy(const Model& m, const State& s, Workspace& ws) {
  return mechanical_energy(m, s.t, s.q.data(), s.v.data(), s.x.data(), ws);
}

}  // namespace hudsim::physics
