#include "physics/multibody/mb_kinematics.h"

#include "physics/multibody/joint_dispatch.h"
#include "physics/multibody/mb_v3.h"

namespace hudsim::physics {

void fwd_position_base_to_tip(const Model& m, const double* q, Workspace& ws) {
  ws.body[0] = BodyKinematics{};
  const int nj = static_cast<int>(m.joints.size());
  for (int j = 0; j < nj; ++j) {
    const Joint& J = m.joints[j];
    const BodyKinematics& P = ws.body[J.parent];
    BodyKinematics& C = ws.body[J.child];
    Mat3& R_WF = ws.R_WF[j];
    if (J.R_PF_identity) R_WF = P.R_WB;
    else R_WF.noalias() = P.R_WB * J.R_PF;
    const double* qj = q + J.q_start;
    if (J.type == JointType::kRevolute && J.R_CM_identity) {
      // The most common joint, written out on locals: M's origin stays at F's,
      // R_WB = R_WF Rz(theta), b = [o x u; u] with u = F's z axis in W.
      const Mat3& RP = P.R_WB;
      const Vec3& f = J.p_PcmF_P;
      const double ox = P.p_WBcm.x() + RP(0, 0) * f.x() + RP(0, 1) * f.y() + RP(0, 2) * f.z();
      const double oy = P.p_WBcm.y() + RP(1, 0) * f.x() + RP(1, 1) * f.y() + RP(1, 2) * f.z();
      const double oz = P.p_WBcm.z() + RP(2, 0) * f.x() + RP(2, 1) * f.y() + RP(2, 2) * f.z();
      double s, c;
      angle_sincos(qj[0], s, c);
      const Mat3& F = R_WF;
      const double x0 = c * F(0, 0) + s * F(0, 1), x1 = c * F(1, 0) + s * F(1, 1), x2 = c * F(2, 0) + s * F(2, 1);
      const double y0 = c * F(0, 1) - s * F(0, 0), y1 = c * F(1, 1) - s * F(1, 0), y2 = c * F(2, 1) - s * F(2, 0);
      const double u0 = F(0, 2), u1 = F(1, 2), u2 = F(2, 2);
      Mat3& R = C.R_WB;
      R(0, 0) = x0, R(1, 0) = x1, R(2, 0) = x2;
      R(0, 1) = y0, R(1, 1) = y1, R(2, 1) = y2;
      R(0, 2) = u0, R(1, 2) = u1, R(2, 2) = u2;
      const Vec3& g = J.p_CcmM_C;
      C.p_WBcm = Vec3(ox - (x0 * g.x() + y0 * g.y() + u0 * g.z()), oy - (x1 * g.x() + y1 * g.y() + u1 * g.z()),
                      oz - (x2 * g.x() + y2 * g.y() + u2 * g.z()));
      ws.p_WFo[j] = Vec3(ox, oy, oz);
      Vec6& b = ws.b[J.v_start];
      b(0) = oy * u2 - oz * u1, b(1) = oz * u0 - ox * u2, b(2) = ox * u1 - oy * u0;
      b(3) = u0, b(4) = u1, b(5) = u2;
      continue;
    }
    const Vec3 p_WFo = P.p_WBcm + P.R_WB * J.p_PcmF_P;
    joint::dispatch(J.type, [&](auto jt) {
      Vec3 p_FMo_W;
      if (J.R_CM_identity) {
        jt.pose_W(qj, R_WF, C.R_WB, p_FMo_W);
      } else {
        Mat3 R_WM;
        jt.pose_W(qj, R_WF, R_WM, p_FMo_W);
        C.R_WB.noalias() = R_WM * J.R_MC;
      }
      const Vec3 p_WMo = p_WFo + p_FMo_W;
      C.p_WBcm = p_WMo - C.R_WB * J.p_CcmM_C;
      ws.p_WFo[j] = p_WMo;
      jt.columns(qj, R_WF, p_WMo, ws.b.data() + J.v_start);
    });
  }
}

void fwd_velocity_base_to_tip(const Model& m, const double* v, Workspace& ws) {
  ws.Z[0].setZero();
  ws.D[0].setZero();
  const int nj = static_cast<int>(m.joints.size());
  for (int j = 0; j < nj; ++j) {
    const Joint& J = m.joints[j];
    const Vec6* b = ws.b.data() + J.v_start;
    const double* vj = v + J.v_start;
    const Vec3 o = ws.p_WFo[j];
    if (J.type == JointType::kRevolute) {
      // b = [o x u; u]: w_rel = u thetadot, bias = [odot x w_rel + o x (w_i x w_rel); w_i x w_rel].
      // On locals (the parent's and child's entries share arrays, so stores through one would
      // force reloads of the other) and plain scalars (mb_v3.h: Eigen's Vec3 temporaries here
      // stalled store-to-load forwarding).
      using v3::V3;
      const BodyKinematics& P = ws.body[J.parent];
      const V3 v_i = v3::load(P.v_WO.data()), w_i = v3::load(P.w_WB.data()), oo = v3::load(o.data());
      const double qd = vj[0];
      const V3 w_rel = qd * v3::load(b[0].data() + 3);
      const V3 v_rel = qd * v3::load(b[0].data());
      const V3 odot = v_i + v3::cross(w_i, oo);
      const V3 bias_w = v3::cross(w_i, w_rel);
      const V3 bias_s = v3::cross(odot, w_rel) + v3::cross(oo, bias_w);
      const double* D_i = ws.D[J.parent].data();
      const V3 vc = v_i + v_rel, wc = w_i + w_rel;
      const V3 Ds = v3::load(D_i) + bias_s, Dw = v3::load(D_i + 3) + bias_w;
      BodyKinematics& C = ws.body[J.child];
      v3::store(vc, C.v_WO.data());
      v3::store(wc, C.w_WB.data());
      double* Zc = ws.Z[J.child].data();
      v3::store(vc, Zc);
      v3::store(wc, Zc + 3);
      double* Dc = ws.D[J.child].data();
      v3::store(Ds, Dc);
      v3::store(Dw, Dc + 3);
      continue;
    }
    const Vec6& Zi = ws.Z[J.parent];
    const Vec3 w_i = Zi.tail<3>();
    Vec6 dZ;
    Vec3 bias_w, bias_s;
    {
      dZ.setZero();
      for (int k = 0; k < J.nv; ++k) dZ += b[k] * vj[k];
      const Vec3 w_rel = dZ.tail<3>();
      const Vec3 v_rel = dZ.head<3>() - o.cross(w_rel);  // relative translational velocity of o
      const Vec3 odot = Zi.head<3>() + w_i.cross(o) + v_rel;
      // bdot zdot for axes fixed in the parent's frame (see joint_common.h)
      bias_w = w_i.cross(w_rel);
      bias_s = w_i.cross(v_rel) + odot.cross(w_rel) + o.cross(bias_w);
      if (J.type == JointType::kUniversal) {  // the second axis also turns with the first
        const Vec3 extra = (b[0].tail<3>() * vj[0]).cross(b[1].tail<3>() * vj[1]);
        bias_w += extra;
        bias_s += o.cross(extra);
      }
    }
    ws.Z[J.child] = Zi + dZ;
    Vec6& Dj = ws.D[J.child];
    Dj.head<3>() = ws.D[J.parent].head<3>() + bias_s;
    Dj.tail<3>() = ws.D[J.parent].tail<3>() + bias_w;
    BodyKinematics& C = ws.body[J.child];
    C.v_WO = ws.Z[J.child].head<3>();
    C.w_WB = ws.Z[J.child].tail<3>();
  }
}

void body_accelerations(const Model& m, const double* a, const Workspace& ws, Vec6* Zdot) {
  Zdot[0].setZero();
  for (const Joint& J : m.joints) {
    Vec6 z = Zdot[J.parent] - ws.D[J.parent] + ws.D[J.child];
    for (int k = 0; k < J.nv; ++k) z += ws.b[J.v_start + k] * a[J.v_start + k];
    Zdot[J.child] = z;
  }
}

void position_derivative(const Model& m, const double* q, const double* v, double* qdot) {
  for (const Joint& J : m.joints)
    joint::dispatch(J.type, [&](auto jt) { jt.qdot(q + J.q_start, v + J.v_start, qdot + J.q_start); });
}

void advance_positions(const Model& m, double* q, const double* dv) {
  for (const Joint& J : m.joints) joint::dispatch(J.type, [&](auto jt) { jt.advance(q + J.q_start, dv + J.v_start); });
}

void normalize_positions(const Model& m, double* q) {
  for (const Joint& J : m.joints) joint::dispatch(J.type, [&](auto jt) { jt.normalize(q + J.q_start); });
}

}  // namespace hudsim::physics
