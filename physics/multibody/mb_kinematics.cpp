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
    const Vec3 p_WFo = P.p_WBcm + P.R_WB * J.p_PcmF_P;
    const double* qj = q + J.q_start;
    if (J.type == JointType::kRevolute) {
      // The most common joint, written out: M's origin stays at F's, R_WM = R_WF Rz(theta),
      // b = [o x u; u] with u = F's z axis in W.
      double s, c;
      angle_sincos(qj[0], s, c);
      const Vec3 u = R_WF.col(2);
      const Vec3 x = c * R_WF.col(0) + s * R_WF.col(1);
      const Vec3 y = c * R_WF.col(1) - s * R_WF.col(0);
      if (J.R_CM_identity) {
        C.R_WB.col(0) = x;
        C.R_WB.col(1) = y;
        C.R_WB.col(2) = u;
      } else {
        Mat3 R_WM;
        R_WM << x, y, u;
        C.R_WB.noalias() = R_WM * J.R_MC;
      }
      C.p_WBcm = p_WFo - C.R_WB * J.p_CcmM_C;
      ws.p_WFo[j] = p_WFo;
      Vec6& b = ws.b[J.v_start];
      b.head<3>() = p_WFo.cross(u);
      b.tail<3>() = u;
      continue;
    }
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
      // Written on locals: the parent's and child's entries share arrays, so stores through one
      // would force reloads of the other.
      // Plain scalars (mb_v3.h): Eigen's Vec3 temporaries here stalled store-to-load forwarding.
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
