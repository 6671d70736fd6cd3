#include "physics/multibody/mb_loop_closure.h"

#include <algorithm>
#include <cmath>

#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_mass_matrix.h"

namespace hudsim::physics {

namespace {
inline Vec3 accel_bias(const Workspace& ws, int b, const Vec3& p_WP) {
  const Vec6& D = ws.D[b];
  const BodyKinematics& K = ws.body[b];
  return D.head<3>() + D.tail<3>().cross(p_WP) + K.w_WB.cross(K.point_velocity(p_WP));
}
inline Vec6 wrench_dir(const Vec3& s, const Vec3& w) {
  Vec6 g;
  g(0) = s.x(), g(1) = s.y(), g(2) = s.z(), g(3) = w.x(), g(4) = w.y(), g(5) = w.z();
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
// The same for a subset of the axes (rows r0, r0 + nv, ... hold axes axis[0..n)).
inline void add_point_path_axes(const Model& m, const Workspace& ws, int body, const Vec3& p, double sign,
                                const int* axis, int n, double* r0, int nv) {
  for (int b = body; b > 0; b = m.joints[b - 1].parent) {
    const Joint& J = m.joints[b - 1];
    for (int c = J.v_start; c < J.v_start + J.nv; ++c) {
      const Vec6& bc = ws.b[c];
      const Vec3 v = bc.head<3>() + bc.tail<3>().cross(p);
      for (int k = 0; k < n; ++k) r0[k * nv + c] += sign * v[axis[k]];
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

void closure_terms(const Model& m, Workspace& ws, ClosureRows which) {
  const std::vector<ClosureRow>& rows = which == ClosureRows::kAll ? m.rows : m.dynamic_rows;
  const int nc = static_cast<int>(rows.size());
  const int nv = m.nv;
  double* Pz = ws.Phi_z.data();
  std::fill(Pz, Pz + nc * nv, 0.0);
  for (int r = 0; r < nc; ++r) {
    const ClosureRow& row = rows[r];
    const BodyKinematics& A = ws.body[row.body_a];
    const BodyKinematics& B = ws.body[row.body_b];
    switch (row.kind) {
      case ClosureRow::kPoint: {
        // A cut's point rows (up to three world axes, consecutive) are evaluated together.
        int n = 1;
        while (n < 3 && r + n < nc && rows[r + n].kind == ClosureRow::kPoint && rows[r + n].cut == row.cut) ++n;
        const Vec3 pF = A.point_position(row.p_AcmF_A);
        const Vec3 pM = B.point_position(row.p_BcmM_B);
        const Vec3 dp = pF - pM;
        const Vec3 dv = A.point_velocity(pF) - B.point_velocity(pM);
        const Vec3 da = accel_bias(ws, row.body_a, pF) - accel_bias(ws, row.body_b, pM);
        int axis[3] = {0, 1, 2};
        for (int k = 0; k < n; ++k) {
          axis[k] = rows[r + k].axis;
          ws.phi[r + k] = dp[axis[k]];
          ws.phidot[r + k] = dv[axis[k]];
          ws.bias[r + k] = da[axis[k]];
        }
        double* r0 = Pz + r * nv;
        if (n == 3) {
          add_point_path(m, ws, row.body_a, pF, 1.0, r0, r0 + nv, r0 + 2 * nv);
          add_point_path(m, ws, row.body_b, pM, -1.0, r0, r0 + nv, r0 + 2 * nv);
        } else {
          add_point_path_axes(m, ws, row.body_a, pF, 1.0, axis, n, r0, nv);
          add_point_path_axes(m, ws, row.body_b, pM, -1.0, axis, n, r0, nv);
        }
        r += n - 1;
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

namespace {
// How the joints let a body move relative to the ground (world directions).
struct Motion {
  enum Kind { kFixed, kLine, kPlanar, kSpatial } kind = kFixed;
  Vec3 n = Vec3::Zero();  // kLine: the direction of translation; kPlanar: the plane normal
};
constexpr double kAlign = 1e-12;
bool parallel(const Vec3& a, const Vec3& b) { return a.cross(b).norm() < kAlign; }
bool normal_to(const Vec3& a, const Vec3& b) { return std::abs(a.dot(b)) < kAlign; }
Motion planar(const Vec3& n) { return Motion{Motion::kPlanar, n}; }
const Motion kSpatialMotion{Motion::kSpatial, Vec3::Zero()};

// Motion of a body reached from a parent moving as P through a joint whose F z axis is z (W).
Motion child_motion(const Motion& P, JointType type, const Vec3& z) {
  switch (type) {
    case JointType::kFixed: return P;
    case JointType::kRevolute:
    case JointType::kPlanar:  // rotation about z and translations normal to it
      if (P.kind == Motion::kFixed) return planar(z);
      if (P.kind == Motion::kLine && normal_to(P.n, z)) return planar(z);
      if (P.kind == Motion::kPlanar && parallel(P.n, z)) return P;
      return kSpatialMotion;
    case JointType::kPrismatic:
      if (P.kind == Motion::kFixed) return Motion{Motion::kLine, z};
      if (P.kind == Motion::kLine) return parallel(P.n, z) ? P : planar(P.n.cross(z).normalized());
      if (P.kind == Motion::kPlanar && normal_to(P.n, z)) return P;
      return kSpatialMotion;
    default: return kSpatialMotion;
  }
}
// A plane normal n that both motions keep (false when there is none or it is not unique).
bool common_plane(const Motion& a, const Motion& b, Vec3& n) {
  if (a.kind == Motion::kSpatial || b.kind == Motion::kSpatial) return false;
  const Motion& p = a.kind == Motion::kPlanar ? a : b;
  const Motion& o = a.kind == Motion::kPlanar ? b : a;
  if (p.kind != Motion::kPlanar) return false;
  n = p.n;
  if (o.kind == Motion::kPlanar) return parallel(o.n, n);
  if (o.kind == Motion::kLine) return normal_to(o.n, n);
  return true;  // fixed
}
}  // namespace

void select_dynamic_rows(Model& m) {
  m.dynamic_rows.clear();
  if (m.rows.empty()) return;
  // Joint axes at the initial coordinates: under planar motion they stay parallel to (or normal
  // to) the plane normal at every configuration, so one evaluation decides.
  Workspace ws = make_workspace(m);
  fwd_position_base_to_tip(m, m.q0.data(), ws);
  std::vector<Motion> motion(m.bodies.size());
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const Joint& J = m.joints[j];
    motion[J.child] = child_motion(motion[J.parent], J.type, ws.R_WF[j].col(2));
  }
  for (const ClosureRow& row : m.rows) {
    Vec3 n;
    bool constant = false;
    if (common_plane(motion[row.body_a], motion[row.body_b], n)) {
      const Vec3 ua = ws.body[row.body_a].R_WB * row.u_A, ub = ws.body[row.body_b].R_WB * row.u_B;
      switch (row.kind) {
        case ClosureRow::kPoint: constant = parallel(Vec3::Unit(row.axis), n); break;
        case ClosureRow::kDot:
          constant = (parallel(ua, n) && normal_to(ub, n)) || (normal_to(ua, n) && parallel(ub, n));
          break;
        case ClosureRow::kLine: constant = parallel(ua, n); break;
      }
    }
    if (!constant) m.dynamic_rows.push_back(row);
  }
}

double loop_mass_scale(const Model& m) {
  const int nc = m.dynamic_row_count(), nv = m.nv;
  if (nc == 0) return 0.0;
  Workspace ws = make_workspace(m);
  const std::vector<double> v0(nv, 0.0);  // the mass matrix depends on the positions only
  fwd_position_base_to_tip(m, m.q0.data(), ws);
  fwd_velocity_base_to_tip(m, v0.data(), ws);
  mass_matrix_tip_to_base(m, ws);
  closure_terms(m, ws, ClosureRows::kDynamic);
  double m_min = 0.0;
  for (int r = 0; r < nc; ++r) {
    double s = 0.0;  // ~ (Phi_z Mz^-1 Phi_z^T)_rr
    for (int i = 0; i < nv; ++i) {
      const double p = ws.Phi_z[r * nv + i], d = ws.Mz[i * nv + i];
      if (p != 0.0 && d > 0.0) s += p * p / d;
    }
    if (s > 0.0 && (m_min == 0.0 || 1.0 / s < m_min)) m_min = 1.0 / s;
  }
  return m_min;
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
