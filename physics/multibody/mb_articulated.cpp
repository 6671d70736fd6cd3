#include "physics/multibody/mb_articulated.h"

#include "physics/multibody/joint_dispatch.h"
#include "physics/multibody/mb_ldlt.h"

namespace hudsim::physics {

void articulated_workspace(const Model& m, Workspace& ws) {
  const std::size_t nb = m.bodies.size(), nv = m.nv;
  ws.IA.assign(nb, Mat6::Zero());
  ws.PA.assign(nb, Vec6::Zero());
  ws.Y.assign(nb, Vec6::Zero());  // Y[0] (ground) stays zero
  ws.Ut.assign(nv, Vec6::Zero());
  ws.aw.assign(nv, 0.0);
  ws.child_start.assign(nb + 1, 0);
  ws.children.assign(m.joints.size(), 0);
  for (const Joint& J : m.joints) ++ws.child_start[J.parent + 1];
  for (std::size_t i = 0; i < nb; ++i) ws.child_start[i + 1] += ws.child_start[i];
  std::vector<int> next(ws.child_start.begin(), ws.child_start.end() - 1);
  for (const Joint& J : m.joints) ws.children[next[J.parent]++] = J.child;
}

namespace {

Status singular(const Model& m, int k) { return Status{Status::kSingular, m.v_body[k], m.v_body[k] - 1, -1, 0.0}; }

// IA_j = Mbar_j + sum_c Ia_c and P_j = Q~_j + sum_c Pa_c (the children's slots hold what they pass on).
inline void body_terms(const Model& m, Workspace& ws, int j, const Vec6& W) {
  const Body& B = m.bodies[j];
  const BodyKinematics& K = ws.body[j];
  const double mass = B.mass;
  const Vec3& p = K.p_WBcm;
  // inertia about the centre of mass in world axes, J_W = R I R^T
  Mat3 J_W;
  if (B.inertia_diagonal) {
    const Mat3& R = K.R_WB;
    const double I0 = B.I_Bcm_B(0, 0), I1 = B.I_Bcm_B(1, 1), I2 = B.I_Bcm_B(2, 2);
    for (int r = 0; r < 3; ++r) {
      const double a = I0 * R(r, 0), b = I1 * R(r, 1), c = I2 * R(r, 2);
      for (int k = r; k < 3; ++k) {
        const double v = a * R(k, 0) + b * R(k, 1) + c * R(k, 2);
        J_W(r, k) = v;
        J_W(k, r) = v;
      }
    }
  } else {
    const Mat3 RI = K.R_WB * B.I_Bcm_B;
    J_W.noalias() = RI * K.R_WB.transpose();
  }
  // residual wrench about O with Zdot = D (as mass_matrix_tip_to_base's QA terms)
  const Vec6& D = ws.D[j];
  const Vec3 w = K.w_WB;
  const Vec3 v_G = K.v_WO + w.cross(p);
  const Vec3 ma_G = mass * (D.head<3>() + D.tail<3>().cross(p) + w.cross(v_G));
  const Vec3 f_G = mass * m.gravity_W - ma_G;
  Vec6& P = ws.PA[j];
  P.head<3>() = W.head<3>() + f_G;
  P.tail<3>() = W.tail<3>() + p.cross(f_G) - J_W * D.tail<3>() - w.cross(J_W * w);

  Mat6& I = ws.IA[j];
  const int c0 = ws.child_start[j], c1 = ws.child_start[j + 1];
  if (c0 == c1) {
    I.setZero();
  } else {
    I = ws.IA[ws.children[c0]];
    P += ws.PA[ws.children[c0]];
    for (int c = c0 + 1; c < c1; ++c) {
      I += ws.IA[ws.children[c]];
      P += ws.PA[ws.children[c]];
    }
  }
  // + Mbar_j = [m 1, -[h]x; [h]x, J_O], h = m p, J_O = J_W + m (|p|^2 1 - p p^T)
  const double hx = mass * p.x(), hy = mass * p.y(), hz = mass * p.z();
  I(0, 0) += mass;
  I(1, 1) += mass;
  I(2, 2) += mass;
  I(0, 4) += hz;
  I(0, 5) -= hy;
  I(1, 3) -= hz;
  I(1, 5) += hx;
  I(2, 3) += hy;
  I(2, 4) -= hx;
  I(4, 0) += hz;
  I(5, 0) -= hy;
  I(3, 1) -= hz;
  I(5, 1) += hx;
  I(3, 2) += hy;
  I(4, 2) -= hx;
  const double px = p.x(), py = p.y(), pz = p.z();
  const double J01 = J_W(0, 1) - hx * py, J02 = J_W(0, 2) - hx * pz, J12 = J_W(1, 2) - hy * pz;
  I(3, 3) += J_W(0, 0) + hy * py + hz * pz;
  I(4, 4) += J_W(1, 1) + hx * px + hz * pz;
  I(5, 5) += J_W(2, 2) + hx * px + hy * py;
  I(3, 4) += J01;
  I(4, 3) += J01;
  I(3, 5) += J02;
  I(5, 3) += J02;
  I(4, 5) += J12;
  I(5, 4) += J12;
}

// One velocity coordinate (revolute, prismatic): U = IA b, d = b.U.
inline bool one_dof(const Model& m, const Joint& J, Workspace& ws, Mat6& I, Vec6& P) {
  const int k = J.v_start;
  const Vec6& b = ws.b[k];
  const Vec6 U = I * b;
  const double d = b.dot(U);
  if (!(d > 0.0) || !(d < 1e300)) {
    ws.status = singular(m, k);
    return false;
  }
  const double inv = 1.0 / d;
  const double w = (ws.Qjoint[k] + b.dot(P)) * inv;
  ws.aw[k] = w;
  if (J.parent > 0) {
    const Vec6 Ut = U * inv;
    ws.Ut[k] = Ut;
    I.noalias() -= U * Ut.transpose();
    P.noalias() -= U * w;
  }
  return true;
}

// Any number of coordinates: D = B^T IA B factorised (LDL^T, N x N).
template <int N>
bool multi_dof(const Model& m, const Joint& J, Workspace& ws, Mat6& I, Vec6& P) {
  const int k0 = J.v_start;
  const Vec6* b = ws.b.data() + k0;
  Vec6 U[N];
  for (int i = 0; i < N; ++i) U[i].noalias() = I * b[i];
  double Dm[N * N];
  for (int i = 0; i < N; ++i)
    for (int k = i; k < N; ++k) Dm[i * N + k] = b[i].dot(U[k]);
  const int bad = detail::ldlt_factor_fixed<N>(Dm);
  if (bad >= 0) {
    ws.status = singular(m, k0 + bad);
    return false;
  }
  double w[N];
  for (int i = 0; i < N; ++i) w[i] = ws.Qjoint[k0 + i] + b[i].dot(P);
  detail::ldlt_solve_fixed<N>(Dm, w);
  for (int i = 0; i < N; ++i) ws.aw[k0 + i] = w[i];
  if (J.parent > 0) {
    // Ut = U D^-1: row r of Ut solves D x = (row r of U)
    Vec6 Ut[N];
    for (int r = 0; r < 6; ++r) {
      double x[N];
      for (int i = 0; i < N; ++i) x[i] = U[i](r);
      detail::ldlt_solve_fixed<N>(Dm, x);
      for (int i = 0; i < N; ++i) Ut[i](r) = x[i];
    }
    for (int i = 0; i < N; ++i) {
      ws.Ut[k0 + i] = Ut[i];
      I.noalias() -= U[i] * Ut[i].transpose();
      P.noalias() -= U[i] * w[i];
    }
  }
  return true;
}

// Floating joint, B = [R, [o]x R; 0, R] square and invertible: Ia = 0 exactly, the child's Y
// solves IA Y = P + f with f = B^-T tau, and the parent receives Pa = -f. Factorises the 6 x 6
// IA instead of B^T IA B.
inline bool floating(const Model& m, int j, Workspace& ws, Mat6& I, Vec6& P) {
  const Joint& J = m.joints[j];
  const int k0 = J.v_start;
  const Mat3& R = ws.R_WF[j];
  const Vec3& o = ws.p_WFo[j];
  const double* tau = ws.Qjoint.data() + k0;
  Vec6 f;
  f.head<3>() = R * Vec3(tau[0], tau[1], tau[2]);
  f.tail<3>() = R * Vec3(tau[3], tau[4], tau[5]) + o.cross(f.head<3>());
  double A[36];
  for (int i = 0; i < 36; ++i) A[i] = I.data()[i];  // symmetric: column-major = row-major
  const int bad = detail::ldlt_factor_fixed<6>(A);
  if (bad >= 0) {
    ws.status = singular(m, k0 + bad);
    return false;
  }
  double y[6];
  for (int i = 0; i < 6; ++i) y[i] = P(i) + f(i);
  detail::ldlt_solve_fixed<6>(A, y);
  ws.Y[J.child] = Eigen::Map<const Vec6>(y);
  I.setZero();
  P = -f;
  return true;
}

}  // namespace

bool articulated_dynamics(const Model& m, double* a, Workspace& ws) {
  const int nb = m.body_count();
  const auto wrenches = ws.loads.wrenches();
  for (int j = nb - 1; j >= 1; --j) {
    body_terms(m, ws, j, wrenches[static_cast<std::size_t>(j)]);
    const Joint& J = m.joints[j - 1];
    Mat6& I = ws.IA[j];
    Vec6& P = ws.PA[j];
    bool ok = true;
    switch (J.type) {
      case JointType::kRevolute:
      case JointType::kPrismatic: ok = one_dof(m, J, ws, I, P); break;
      case JointType::kFloating: ok = floating(m, j - 1, ws, I, P); break;
      case JointType::kFixed: break;
      default:
        ok = joint::dispatch(J.type, [&](auto jt) {
          constexpr int N = decltype(jt)::nv;
          if constexpr (N >= 1) return multi_dof<N>(m, J, ws, I, P);
          else return true;
        });
    }
    if (!ok) return false;
  }
  // base to tip: zddot_j = w - Ut^T Y_parent, Y_j = Y_parent + B_j zddot_j
  const int nj = static_cast<int>(m.joints.size());
  for (int j = 0; j < nj; ++j) {
    const Joint& J = m.joints[j];
    const Vec6& Yp = ws.Y[J.parent];
    Vec6& Yc = ws.Y[J.child];
    const int k0 = J.v_start;
    if (J.type == JointType::kFloating) {
      // Yc is set by the backward pass: zddot = B^-1 (Yc - Yp)
      const Mat3& R = ws.R_WF[j];
      const Vec6 dY = Yc - Yp;
      const Vec3 ar = R.transpose() * dY.tail<3>();
      const Vec3 at = R.transpose() * (dY.head<3>() - ws.p_WFo[j].cross(dY.tail<3>()));
      for (int i = 0; i < 3; ++i) {
        a[k0 + i] = at(i);
        a[k0 + 3 + i] = ar(i);
      }
      continue;
    }
    Vec6 y = Yp;
    for (int k = k0; k < k0 + J.nv; ++k) {
      const double ak = J.parent > 0 ? ws.aw[k] - ws.Ut[k].dot(Yp) : ws.aw[k];
      a[k] = ak;
      y.noalias() += ws.b[k] * ak;
    }
    Yc = y;
  }
  return true;
}

}  // namespace hudsim::physics
