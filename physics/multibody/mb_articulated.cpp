#include "physics/multibody/mb_articulated.h"

#include "physics/multibody/joint_dispatch.h"
#include "physics/multibody/mb_ldlt.h"
#include "physics/multibody/mb_v3.h"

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

// Two doubles in one SSE register (GCC/Clang vector extension; any target). The 6 x 6 inertias
// are column-major, so a column is three pairs and U = IA b, IA - U Ut^T are pair operations.
typedef double Pair __attribute__((vector_size(16), __may_alias__));
inline Pair splat(double x) { return Pair{x, x}; }
inline Pair* pairs(Mat6& M) { return reinterpret_cast<Pair*>(M.data()); }
inline const Pair* pairs(const Mat6& M) { return reinterpret_cast<const Pair*>(M.data()); }
inline Pair* pairs(Vec6& v) { return reinterpret_cast<Pair*>(v.data()); }
inline const Pair* pairs(const Vec6& v) { return reinterpret_cast<const Pair*>(v.data()); }
inline double hsum(Pair a) { return a[0] + a[1]; }

using v3::V3;
using v3::cross;
// symmetric 3 x 3 (j00 j01 j02 j11 j12 j22) times a vector
inline V3 sym3(const double* J, V3 a) {
  return V3{J[0] * a.x + J[1] * a.y + J[2] * a.z, J[1] * a.x + J[3] * a.y + J[4] * a.z,
            J[2] * a.x + J[4] * a.y + J[5] * a.z};
}

// The workspace arrays as raw pointers, read once: stores through Pair (which may alias
// anything) would otherwise make the compiler reload every std::vector's data pointer.
struct Arrays {
  const Body* bodies;
  const BodyKinematics* body;
  const Vec6* D;
  const Vec6* b;
  const double* Qjoint;
  const int* child_start;
  const int* children;
  Mat6* IA;
  Vec6* PA;
  Vec6* Ut;
  double* aw;
  const Vec6* W;  // applied wrenches about O
  V3 g;
};

Status singular(const Model& m, int k) { return Status{Status::kSingular, m.v_body[k], m.v_body[k] - 1, -1, 0.0}; }

// The body's own terms: Mbar_j (column pairs) and the residual wrench Q~_j (pairs).
inline void body_terms(const Arrays ws, int j, Pair* M, Pair* P) {
  const Body& B = ws.bodies[j];
  const BodyKinematics& K = ws.body[j];
  const double mass = B.mass;
  const V3 p = v3::load(K.p_WBcm.data());
  // inertia about the centre of mass in world axes, J_W = R I R^T (upper triangle)
  double J[6];
  if (B.inertia_diagonal) {
    const double* R = K.R_WB.data();  // column-major: R(r, k) = R[3 k + r]
    const double I0 = B.I_Bcm_B(0, 0), I1 = B.I_Bcm_B(1, 1), I2 = B.I_Bcm_B(2, 2);
    int n = 0;
#pragma GCC unroll 3
    for (int r = 0; r < 3; ++r) {
      const double a = I0 * R[r], b = I1 * R[3 + r], c = I2 * R[6 + r];
#pragma GCC unroll 3
      for (int k = r; k < 3; ++k) J[n++] = a * R[k] + b * R[3 + k] + c * R[6 + k];
    }
  } else {
    const Mat3 RI = K.R_WB * B.I_Bcm_B;
    const Mat3 JW = RI * K.R_WB.transpose();
    J[0] = JW(0, 0), J[1] = JW(0, 1), J[2] = JW(0, 2), J[3] = JW(1, 1), J[4] = JW(1, 2), J[5] = JW(2, 2);
  }
  // residual wrench about O with Zdot = D (as mass_matrix_tip_to_base's QA terms)
  const double* D = ws.D[j].data();
  const V3 Dl = v3::load(D), Da = v3::load(D + 3);
  const V3 w = v3::load(K.w_WB.data());
  const V3 v_G = v3::load(K.v_WO.data()) + cross(w, p);
  const V3 a_G = Dl + cross(Da, p) + cross(w, v_G);
  const V3 f_G = mass * (ws.g - a_G);
  const V3 n = cross(p, f_G) - sym3(J, Da) - cross(w, sym3(J, w));
  const Pair* Wp = pairs(ws.W[j]);
  P[0] = Wp[0] + Pair{f_G.x, f_G.y};
  P[1] = Wp[1] + Pair{f_G.z, n.x};
  P[2] = Wp[2] + Pair{n.y, n.z};

  // Mbar_j = [m 1, -[h]x; [h]x, J_O], h = m p, J_O = J_W + m (|p|^2 1 - p p^T), as column pairs
  const double hx = mass * p.x, hy = mass * p.y, hz = mass * p.z;
  const double J00 = J[0] + hy * p.y + hz * p.z, J01 = J[1] - hx * p.y, J02 = J[2] - hx * p.z;
  const double J11 = J[3] + hx * p.x + hz * p.z, J12 = J[4] - hy * p.z, J22 = J[5] + hx * p.x + hy * p.y;
  const Pair Mb[18] = {{mass, 0.0}, {0.0, 0.0}, {hz, -hy},  {0.0, mass}, {0.0, -hz}, {0.0, hx},
                       {0.0, 0.0},  {mass, hy}, {-hx, 0.0}, {0.0, -hz},  {hy, J00},  {J01, J02},
                       {hz, 0.0},   {-hx, J01}, {J11, J12}, {-hy, hx},   {0.0, J02}, {J12, J22}};
#pragma GCC unroll 18
  for (int k = 0; k < 18; ++k) M[k] = Mb[k];
}

// Tip to base, IA_j = Mbar_j + sum_c Ia_c and PA_j = Q~_j + sum_c Pa_c are accumulated in the
// parent's slots: the first child to pass on (the highest-numbered one) writes the parent's own
// terms with its contribution, the others add theirs. A leaf writes its own terms.
inline bool is_leaf(const Arrays ws, int j) { return ws.child_start[j] == ws.child_start[j + 1]; }
inline bool first_child(const Arrays ws, int p, int j) { return ws.children[ws.child_start[p + 1] - 1] == j; }

// Passes O = Ia_j and Pa_j on to the parent p (> 0).
inline void pass_on(const Arrays ws, int p, bool first, const Pair* O, const Pair* Pa) {
  Pair* Ip = pairs(ws.IA[p]);
  Pair* Pp = pairs(ws.PA[p]);
  if (first) body_terms(ws, p, Ip, Pp);
#pragma GCC unroll 18
  for (int k = 0; k < 18; ++k) Ip[k] += O[k];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) Pp[i] += Pa[i];
}

// One velocity coordinate (revolute, prismatic): U = IA b, d = b.U; Ia = IA - U Ut^T written
// straight into the parent's slot.
inline bool one_dof(const Model& m, const Joint& J, Workspace& wsp, const Arrays ws) {
  const int k = J.v_start;
  const double* b = ws.b[k].data();
  const Pair* Ip = pairs(ws.IA[J.child]);
  const Pair* bp = pairs(ws.b[k]);
  Pair U[3];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
    U[i] = ((Ip[i] * splat(b[0]) + Ip[3 + i] * splat(b[1])) + (Ip[6 + i] * splat(b[2]) + Ip[9 + i] * splat(b[3]))) +
           (Ip[12 + i] * splat(b[4]) + Ip[15 + i] * splat(b[5]));
  const double d = hsum((U[0] * bp[0] + U[1] * bp[1]) + U[2] * bp[2]);
  if (!(d > 0.0) || !(d < 1e300)) {
    wsp.status = singular(m, k);
    return false;
  }
  const double inv = 1.0 / d;
  const Pair* P = pairs(ws.PA[J.child]);
  const double w = (ws.Qjoint[k] + hsum((P[0] * bp[0] + P[1] * bp[1]) + P[2] * bp[2])) * inv;
  ws.aw[k] = w;
  const int p = J.parent;
  if (p == 0) return true;
  const Pair vi = splat(inv), vw = splat(w);
  Pair* Ut = pairs(ws.Ut[k]);
  Pair Pa[3];
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i) {
    Ut[i] = U[i] * vi;
    Pa[i] = P[i] - U[i] * vw;
  }
  Pair* O = pairs(ws.IA[p]);
  Pair* Pp = pairs(ws.PA[p]);
  if (first_child(ws, p, J.child)) {
    Pair Mp[18], Qp[3];
    body_terms(ws, p, Mp, Qp);
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
      const Pair s = splat(Ut[c / 2][c % 2]);
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) O[3 * c + i] = Mp[3 * c + i] + (Ip[3 * c + i] - U[i] * s);
    }
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) Pp[i] = Qp[i] + Pa[i];
  } else {
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
      const Pair s = splat(Ut[c / 2][c % 2]);
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) O[3 * c + i] += Ip[3 * c + i] - U[i] * s;
    }
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) Pp[i] += Pa[i];
  }
  return true;
}

// Any number of coordinates: D = B^T IA B factorised (LDL^T, N x N).
template <int N>
bool multi_dof(const Model& m, const Joint& J, Workspace& ws, const Mat6& I, Mat6& out, Vec6& P) {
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
    for (int r = 0; r < 6; ++r) {
      double x[N];
      for (int i = 0; i < N; ++i) x[i] = U[i](r);
      detail::ldlt_solve_fixed<N>(Dm, x);
      for (int i = 0; i < N; ++i) ws.Ut[k0 + i](r) = x[i];
    }
    out = I;
    for (int i = 0; i < N; ++i) {
      out.noalias() -= U[i] * ws.Ut[k0 + i].transpose();
      P.noalias() -= U[i] * w[i];
    }
  }
  return true;
}

// Solves A y = r in place (y holds r) for the symmetric positive definite 6 x 6 A (column-major)
// by LDL^T, unrolled. Returns -1, or the index of the first non-positive pivot.
inline int ldlt6_solve(const Mat6& A, double* y) {
  double L[36];
#pragma GCC unroll 36
  for (int i = 0; i < 36; ++i) L[i] = A.data()[i];
  // right-looking on the lower triangle: L(r, c) at 6 c + r; D^-1 ends on the diagonal
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) {
    const double d = L[7 * k];
    if (!(d > 0.0) || !(d < 1e300)) return k;
    const double inv = 1.0 / d;
#pragma GCC unroll 6
    for (int i = k + 1; i < 6; ++i) {
      const double f = L[6 * k + i] * inv;
#pragma GCC unroll 6
      for (int r = i; r < 6; ++r) L[6 * i + r] -= f * L[6 * k + r];
    }
#pragma GCC unroll 6
    for (int i = k + 1; i < 6; ++i) L[6 * k + i] *= inv;
    L[7 * k] = inv;
  }
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k)
#pragma GCC unroll 6
    for (int i = k + 1; i < 6; ++i) y[i] -= L[6 * k + i] * y[k];
#pragma GCC unroll 6
  for (int k = 0; k < 6; ++k) y[k] *= L[7 * k];
#pragma GCC unroll 6
  for (int k = 4; k >= 0; --k)
#pragma GCC unroll 6
    for (int i = k + 1; i < 6; ++i) y[k] -= L[6 * k + i] * y[i];
  return -1;
}

// Floating joint, B = [R, [o]x R; 0, R] square and invertible: Ia = 0 exactly, the child's Y
// solves IA Y = P + f with f = B^-T tau, and the parent receives Pa = -f. Factorises the 6 x 6
// IA instead of B^T IA B.
inline bool floating(const Model& m, int j, Workspace& ws, const Mat6& I, Mat6& out, Vec6& P) {
  const Joint& J = m.joints[j];
  const int k0 = J.v_start;
  const Mat3& R = ws.R_WF[j];
  const Vec3& o = ws.p_WFo[j];
  const double* tau = ws.Qjoint.data() + k0;
  Vec6 f;
  f.head<3>() = R * Vec3(tau[0], tau[1], tau[2]);
  f.tail<3>() = R * Vec3(tau[3], tau[4], tau[5]) + o.cross(f.head<3>());
  double y[6];
  for (int i = 0; i < 6; ++i) y[i] = P(i) + f(i);
  const int bad = ldlt6_solve(I, y);
  if (bad >= 0) {
    ws.status = singular(m, k0 + bad);
    return false;
  }
  ws.Y[J.child] = Eigen::Map<const Vec6>(y);
  out.setZero();
  P = -f;
  return true;
}

}  // namespace

bool articulated_dynamics(const Model& m, double* a, Workspace& ws) {
  const int nb = m.body_count();
  const Arrays arr{m.bodies.data(), ws.body.data(), ws.D.data(),  ws.b.data(),  ws.Qjoint.data(),
                   ws.child_start.data(), ws.children.data(), ws.IA.data(), ws.PA.data(), ws.Ut.data(),
                   ws.aw.data(), ws.loads.wrenches().data(), v3::load(m.gravity_W.data())};
  for (int j = nb - 1; j >= 1; --j) {
    if (is_leaf(arr, j)) body_terms(arr, j, pairs(arr.IA[j]), pairs(arr.PA[j]));
    const Joint& J = m.joints[j - 1];
    if (J.type == JointType::kRevolute || J.type == JointType::kPrismatic) {
      if (!one_dof(m, J, ws, arr)) return false;
      continue;
    }
    // the other joints: Ia and Pa into locals, then into the parent's slots
    const Mat6& I = arr.IA[j];
    Mat6 O;
    Vec6 P = arr.PA[j];
    bool ok = true;
    switch (J.type) {
      case JointType::kFloating: ok = floating(m, j - 1, ws, I, O, P); break;
      case JointType::kFixed: O = I; break;
      default:
        ok = joint::dispatch(J.type, [&](auto jt) {
          constexpr int N = decltype(jt)::nv;
          if constexpr (N >= 1) return multi_dof<N>(m, J, ws, I, O, P);
          else return true;
        });
    }
    if (!ok) return false;
    if (J.parent > 0) pass_on(arr, J.parent, first_child(arr, J.parent, j), pairs(O), pairs(P));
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
