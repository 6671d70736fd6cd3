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

// Adds s * G . b_c to row r of Phi_z for every column c on the path from body to the root.
inline void add_path(const Model& m, const Workspace& ws, int body, const Vec6& G, double* row) {
  for (int b = body; b > 0; b = m.joints[b - 1].parent) {
    const Joint& J = m.joints[b - 1];
    for (int c = J.v_start; c < J.v_start + J.nv; ++c) row[c] += G.dot(ws.b[c]);
  }
}
// Point rows r..r+2: column c gets +-(b_s + b_w x p), the velocity of point p for a unit rate of c.
inline void add_point_path(const Model& m, const Workspace& ws, int body, const Vec3& p, double sign, double* r0,
                           double* r1, double* r2) {
  for (int b = body; b > 0; b = m.joints[b - 1].parent) {
    const Joint& J = m.joints[b - 1];
    for (int c = J.v_start; c < J.v_start + J.nv; ++c) {
      const Vec6& bc = ws.b[c];
      const Vec3 v = bc.head<3>() + bc.tail<3>().cross(p);
      r0[c] += sign * v.x();
      r1[c] += sign * v.y();
      r2[c] += sign * v.z();
    }
  }
}
// Dot rows: column c gets +-(c_vec . b_w).
inline void add_rotation_path(const Model& m, const Workspace& ws, int body, const Vec3& cv, double* row) {
  for (int b = body; b > 0; b = m.joints[b - 1].parent) {
    const Joint& J = m.joints[b - 1];
    for (int c = J.v_start; c < J.v_start + J.nv; ++c) row[c] += cv.dot(ws.b[c].tail<3>());
  }
}

void closure_terms(const Model& m, Workspace& ws) {
  const int nc = m.constraint_count();
  const int nv = m.nv;
  double* Pz = ws.Phi_z.data();
  for (int i = 0; i < nc * nv; ++i) Pz[i] = 0.0;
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
          ws.phi[r + k] = dp[k];
          ws.phidot[r + k] = dv[k];
          ws.bias[r + k] = da[k];
        }
        double* r0 = Pz + r * nv;
        add_point_path(m, ws, row.body_a, pF, 1.0, r0, r0 + nv, r0 + 2 * nv);
        add_point_path(m, ws, row.body_b, pM, -1.0, r0, r0 + nv, r0 + 2 * nv);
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
        add_rotation_path(m, ws, row.body_a, c, Pz + r * nv);
        add_rotation_path(m, ws, row.body_b, -c, Pz + r * nv);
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
        add_path(m, ws, row.body_a, wrench_dir(-n, n.cross(d) - pF.cross(n)), Pz + r * nv);
        add_path(m, ws, row.body_b, wrench_dir(n, pM.cross(n)), Pz + r * nv);
        break;
      }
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
