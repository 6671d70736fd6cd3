#include "physics/multibody/mb_dynamics.h"
#include "physics/multibody/mb_integrators.h"
#include "physics/multibody/mb_kinematics.h"

namespace hudsim::physics {

namespace {
// Derivatives of the stage (q, v, x) into stage slot k.
inline bool stage(const Model& m, double t, const double* q, const double* v, const double* x, Workspace& ws, int k) {
  position_derivative(m, q, v, ws.kq[k].data());
  if (!forward_dynamics(m, t, q, v, x, ws.kv[k].data(), ws)) return false;
  for (int i = 0; i < m.nx; ++i) ws.kx[k][i] = ws.xdot[i];
  return true;
}
inline void axpy(int n, const double* y0, double c, const double* k, double* out) {
  for (int i = 0; i < n; ++i) out[i] = y0[i] + c * k[i];
}
}  // namespace

bool integrate_rk4(const Model& m, State& s, Workspace& ws, double h) {
  const int nq = m.nq, nv = m.nv, nx = m.nx;
  const double t = s.t;
  double* q = s.q.data();
  double* v = s.v.data();
  double* x = s.x.data();
  if (!stage(m, t, q, v, x, ws, 0)) return false;
  const double c[3] = {0.5 * h, 0.5 * h, h};
  for (int k = 1; k < 4; ++k) {
    axpy(nq, q, c[k - 1], ws.kq[k - 1].data(), ws.q_stage.data());
    axpy(nv, v, c[k - 1], ws.kv[k - 1].data(), ws.v_stage.data());
    axpy(nx, x, c[k - 1], ws.kx[k - 1].data(), ws.x_stage.data());
    if (!stage(m, t + c[k - 1], ws.q_stage.data(), ws.v_stage.data(), ws.x_stage.data(), ws, k)) return false;
  }
  const double w = h / 6.0;
  for (int i = 0; i < nq; ++i) q[i] += w * (ws.kq[0][i] + 2.0 * (ws.kq[1][i] + ws.kq[2][i]) + ws.kq[3][i]);
  for (int i = 0; i < nv; ++i) v[i] += w * (ws.kv[0][i] + 2.0 * (ws.kv[1][i] + ws.kv[2][i]) + ws.kv[3][i]);
  for (int i = 0; i < nx; ++i) x[i] += w * (ws.kx[0][i] + 2.0 * (ws.kx[1][i] + ws.kx[2][i]) + ws.kx[3][i]);
  normalize_positions(m, q);
  for (int i = 0; i < nv; ++i) s.a[i] = ws.kv[3][i];
  s.derivatives_valid = false;
  return true;
}

}  // namespace hudsim::physics
