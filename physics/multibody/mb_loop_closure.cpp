#include "physics/multibody/mb_loop_closure.h"

#include <cmath>

namespace hudsim::physics {

namespace {
inline Vec3 accel_bias(const Workspace& ws, int b, const Vec3& p_WP) {
  const Vec6& D = ws.D[b];
  const BodyKinematics& K = ws.body[b];
  return D.head<3>() + D.tail<3>().cross(p_WP) + K.w_WB.cross(K.point_velocity(p_WP));
}
inline Vec6 wrench_dir(const Vec3& s, const Vec3& w) {
  Vec6 g;
  g << s, w;
  return g;
}
}  // namespace

void closure_terms(const Model& m, Workspace& ws) {
  const int nc = m.constraint_count();
  const int nv = m.nv;
  for (int r = 0; r < nc; ++r) {
    const ClosureRow& row = m.rows[r];
    const BodyKinematics& A = ws.body[row.body_a];
    const BodyKinematics& B = ws.body[row.body_b];
    switch (row.kind) {
      case ClosureRow::kPoint: {
        // Point rows come in threes (axes 0, 1, 2): evaluate them together.
        const Vec3 pF = A.point_position(row.p_AcmF_A);
        const Vec3 pM = B.point_position(row.p_BcmM_B);
        const Vec3 dp = pF - pM;
        const Vec3 dv = A.point_velocity(pF) - B.point_velocity(pM);
        const Vec3 da = accel_bias(ws, row.body_a, pF) - accel_bias(ws, row.body_b, pM);
        for (int k = 0; k < 3; ++k) {
          const Vec3 e = Vec3::Unit(k);
          ws.phi[r + k] = dp[k];
          ws.phidot[r + k] = dv[k];
          ws.bias[r + k] = da[k];
          ws.G_a[r + k] = wrench_dir(e, pF.cross(e));
          ws.G_b[r + k] = -wrench_dir(e, pM.cross(e));
        }
        r += 2;
        break;
      }
      case ClosureRow::kDot: {
        const Vec3 ua = A.R_WB * row.u_A, ub = B.R_WB * row.u_B;
        const Vec3 wa = A.w_WB, wb = B.w_WB;
        const Vec3 c = ua.cross(ub);
        const Vec3 ua_d = wa.cross(ua), ub_d = wb.cross(ub);
        const Vec3 ua_dd = ws.D[row.body_a].tail<3>().cross(ua) + wa.cross(ua_d);
        const Vec3 ub_dd = ws.D[row.body_b].tail<3>().cross(ub) + wb.cross(ub_d);
        ws.phi[r] = ua.dot(ub);
        ws.phidot[r] = c.dot(wa - wb);
        ws.bias[r] = ua_dd.dot(ub) + 2.0 * ua_d.dot(ub_d) + ua.dot(ub_dd);
        ws.G_a[r] = wrench_dir(Vec3::Zero(), c);
        ws.G_b[r] = wrench_dir(Vec3::Zero(), -c);
        break;
      }
      case ClosureRow::kLine: {
        const Vec3 n = A.R_WB * row.u_A;
        const Vec3 pF = A.point_position(row.p_AcmF_A);
        const Vec3 pM = B.point_position(row.p_BcmM_B);
        const Vec3 d = pM - pF;
        const Vec3 n_d = A.w_WB.cross(n);
        const Vec3 n_dd = ws.D[row.body_a].tail<3>().cross(n) + A.w_WB.cross(n_d);
        const Vec3 d_d = B.point_velocity(pM) - A.point_velocity(pF);
        const Vec3 d_dd = accel_bias(ws, row.body_b, pM) - accel_bias(ws, row.body_a, pF);
        ws.phi[r] = n.dot(d);
        ws.phidot[r] = n_d.dot(d) + n.dot(d_d);
        ws.bias[r] = n_dd.dot(d) + 2.0 * n_d.dot(d_d) + n.dot(d_dd);
        ws.G_a[r] = wrench_dir(-n, n.cross(d) - pF.cross(n));
        ws.G_b[r] = wrench_dir(n, pM.cross(n));
        break;
      }
    }
  }
  // Jacobian rows: G . b_c for every column on the path of body a (and body b) to the root.
  double* Pz = ws.Phi_z.data();
  for (int r = 0; r < nc; ++r) {
    double* row = Pz + r * nv;
    for (int c = 0; c < nv; ++c) row[c] = 0.0;
    const ClosureRow& cr = m.rows[r];
    for (int b = cr.body_a; b > 0; b = m.joints[b - 1].parent) {
      const Joint& J = m.joints[b - 1];
      for (int c = J.v_start; c < J.v_start + J.nv; ++c) row[c] += ws.G_a[r].dot(ws.b[c]);
    }
    for (int b = cr.body_b; b > 0; b = m.joints[b - 1].parent) {
      const Joint& J = m.joints[b - 1];
      for (int c = J.v_start; c < J.v_start + J.nv; ++c) row[c] += ws.G_b[r].dot(ws.b[c]);
    }
  }
}

double closure_error(const Model& m, const Workspace& ws) {
  double e = 0.0;
  for (int r = 0; r < m.constraint_count(); ++r) e = std::max(e, std::abs(ws.phi[r]));
  return e;
}

double closure_norm(const Model& m, const Workspace& ws) {
  double e = 0.0;
  for (int r = 0; r < m.constraint_count(); ++r) e += ws.phi[r] * ws.phi[r];
  return std::sqrt(e);
}

}  // namespace hudsim::physics
