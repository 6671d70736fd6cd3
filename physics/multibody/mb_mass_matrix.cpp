#include "physics/multibody/mb_mass_matrix.h"

#include <algorithm>
#include <stdexcept>

namespace hudsim::physics {

namespace {
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}
}  // namespace

void mass_matrix_tip_to_base(const Model& m, Workspace& ws) {
  using C = Workspace::Composite;
  if (!ws.has_dense_matrices())
    throw std::logic_error("mass_matrix_tip_to_base: the workspace of a large open tree has no dense Mz");
  const int nb = m.body_count();
  const int nv = m.nv;
  const Vec6* W = ws.loads.wrenches().data();
  const double gx = m.gravity_W.x(), gy = m.gravity_W.y(), gz = m.gravity_W.z();
  // One backward pass (tip to base). Children (higher indices) add into their parent's
  // accumulators before the parent is reached; the parent then adds its own body terms.
  // Scalar code on locals: the Eigen 3-vector expressions here cost about twice as much.
  for (int j = 1; j < nb; ++j) std::fill(ws.MA[j].a, ws.MA[j].a + C::kSize, 0.0);
  double* Mz = ws.Mz.data();
  const int* v_parent = m.v_parent.data();
  const Vec6* bcol = ws.b.data();
  for (int j = nb - 1; j >= 1; --j) {
    const Body& B = m.bodies[j];
    const BodyKinematics& K = ws.body[j];
    const double mass = B.mass;
    const double px = K.p_WBcm.x(), py = K.p_WBcm.y(), pz = K.p_WBcm.z();
    const Mat3& R = K.R_WB;
    // Inertia about the centre of mass in world axes, J_W = R I R^T (symmetric).
    double jxx, jyy, jzz, jxy, jxz, jyz;
    if (B.inertia_diagonal) {
      const double I0 = B.I_Bcm_B(0, 0), I1 = B.I_Bcm_B(1, 1), I2 = B.I_Bcm_B(2, 2);
      const double a0 = I0 * R(0, 0), a1 = I1 * R(0, 1), a2 = I2 * R(0, 2);
      const double b0 = I0 * R(1, 0), b1 = I1 * R(1, 1), b2 = I2 * R(1, 2);
      jxx = a0 * R(0, 0) + a1 * R(0, 1) + a2 * R(0, 2);
      jxy = a0 * R(1, 0) + a1 * R(1, 1) + a2 * R(1, 2);
      jxz = a0 * R(2, 0) + a1 * R(2, 1) + a2 * R(2, 2);
      jyy = b0 * R(1, 0) + b1 * R(1, 1) + b2 * R(1, 2);
      jyz = b0 * R(2, 0) + b1 * R(2, 1) + b2 * R(2, 2);
      jzz = I0 * R(2, 0) * R(2, 0) + I1 * R(2, 1) * R(2, 1) + I2 * R(2, 2) * R(2, 2);
    } else {
      const Mat3 RI = R * B.I_Bcm_B;
      const Mat3 J = RI * R.transpose();
      jxx = J(0, 0), jyy = J(1, 1), jzz = J(2, 2), jxy = J(0, 1), jxz = J(0, 2), jyz = J(1, 2);
    }
    // Residual wrench of the body about the world origin with zddot = 0: gravity and the applied
    // wrench minus the inertia terms of the bias accelerations D (paper Eq 9's Q - M D).
    const double wx = K.w_WB.x(), wy = K.w_WB.y(), wz = K.w_WB.z();
    const Vec6& D = ws.D[j];
    const double dwx = D(3), dwy = D(4), dwz = D(5);
    const double vGx = K.v_WO.x() + wy * pz - wz * py;
    const double vGy = K.v_WO.y() + wz * px - wx * pz;
    const double vGz = K.v_WO.z() + wx * py - wy * px;
    const double aGx = D(0) + dwy * pz - dwz * py + wy * vGz - wz * vGy;
    const double aGy = D(1) + dwz * px - dwx * pz + wz * vGx - wx * vGz;
    const double aGz = D(2) + dwx * py - dwy * px + wx * vGy - wy * vGx;
    const double fx = mass * (gx - aGx), fy = mass * (gy - aGy), fz = mass * (gz - aGz);
    const double Jwx = jxx * wx + jxy * wy + jxz * wz;
    const double Jwy = jxy * wx + jyy * wy + jyz * wz;
    const double Jwz = jxz * wx + jyz * wy + jzz * wz;
    const double nx = py * fz - pz * fy - (jxx * dwx + jxy * dwy + jxz * dwz) - (wy * Jwz - wz * Jwy);
    const double ny = pz * fx - px * fz - (jxy * dwx + jyy * dwy + jyz * dwz) - (wz * Jwx - wx * Jwz);
    const double nz = px * fy - py * fx - (jxz * dwx + jyz * dwy + jzz * dwz) - (wx * Jwy - wy * Jwx);
    double* c = ws.MA[j].a;
    const double mpx = mass * px, mpy = mass * py, mpz = mass * pz;
    c[C::kM] += mass;
    c[C::kH + 0] += mpx;
    c[C::kH + 1] += mpy;
    c[C::kH + 2] += mpz;
    // J_O += J_W + m (|p|^2 I - p p^T)
    c[C::kJ + 0] += jxx + mpy * py + mpz * pz;
    c[C::kJ + 1] += jyy + mpx * px + mpz * pz;
    c[C::kJ + 2] += jzz + mpx * px + mpy * py;
    c[C::kJ + 3] += jxy - mpx * py;
    c[C::kJ + 4] += jxz - mpx * pz;
    c[C::kJ + 5] += jyz - mpy * pz;
    const Vec6& Wj = W[j];
    c[C::kF + 0] += Wj(0) + fx;
    c[C::kF + 1] += Wj(1) + fy;
    c[C::kF + 2] += Wj(2) + fz;
    c[C::kN + 0] += Wj(3) + nx;
    c[C::kN + 1] += Wj(4) + ny;
    c[C::kN + 2] += Wj(5) + nz;
    // Rows of Mz and Qz of joint j (its composite is complete now): F = Mbar b_k, then
    // Mz(c, k) = b_c . F for every coordinate c on the path to the root.
    const Joint& J = m.joints[j - 1];
    const double cm = c[C::kM], hx = c[C::kH], hy = c[C::kH + 1], hz = c[C::kH + 2];
    const double Jxx = c[C::kJ], Jyy = c[C::kJ + 1], Jzz = c[C::kJ + 2], Jxy = c[C::kJ + 3], Jxz = c[C::kJ + 4],
                 Jyz = c[C::kJ + 5];
    for (int k = J.v_start; k < J.v_start + J.nv; ++k) {
      const Vec6& bk = bcol[k];
      const double sx = bk(0), sy = bk(1), sz = bk(2), ux = bk(3), uy = bk(4), uz = bk(5);
      double F[6];
      F[0] = cm * sx - (hy * uz - hz * uy);
      F[1] = cm * sy - (hz * ux - hx * uz);
      F[2] = cm * sz - (hx * uy - hy * ux);
      F[3] = hy * sz - hz * sy + Jxx * ux + Jxy * uy + Jxz * uz;
      F[4] = hz * sx - hx * sz + Jxy * ux + Jyy * uy + Jyz * uz;
      F[5] = hx * sy - hy * sx + Jxz * ux + Jyz * uy + Jzz * uz;
      for (int col = k; col >= 0; col = v_parent[col]) {
        const Vec6& bc = bcol[col];
        const double mck =
            bc(0) * F[0] + bc(1) * F[1] + bc(2) * F[2] + bc(3) * F[3] + bc(4) * F[4] + bc(5) * F[5];
        Mz[col * nv + k] = mck;
        Mz[k * nv + col] = mck;
      }
      ws.Qz[k] = sx * c[C::kF] + sy * c[C::kF + 1] + sz * c[C::kF + 2] + ux * c[C::kN] + uy * c[C::kN + 1] +
                 uz * c[C::kN + 2] + ws.Qjoint[k];
    }
    if (J.parent > 0) {
      double* pc = ws.MA[J.parent].a;
      for (int i = 0; i < C::kSize; ++i) pc[i] += c[i];
    }
  }
}

Eigen::MatrixXd velocity_transformation(const Model& m, const Workspace& ws) {
  const int nb = m.body_count();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(6 * (nb - 1), m.nv);
  for (int j = 1; j < nb; ++j) {
    // columns of every joint on the path from body j to the root
    for (int b = j; b > 0; b = m.joints[b - 1].parent) {
      const Joint& J = m.joints[b - 1];
      for (int k = J.v_start; k < J.v_start + J.nv; ++k) R.block<6, 1>(6 * (j - 1), k) = ws.b[k];
    }
  }
  return R;
}

Eigen::MatrixXd body_mass_matrix(const Model& m, const Workspace& ws) {
  const int nb = m.body_count();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6 * (nb - 1), 6 * (nb - 1));
  for (int j = 1; j < nb; ++j) {
    const BodyKinematics& K = ws.body[j];
    const double mass = m.bodies[j].mass;
    const Mat3 G = skew(K.p_WBcm);
    const Mat3 J = K.R_WB * m.bodies[j].I_Bcm_B * K.R_WB.transpose();
    auto blk = M.block<6, 6>(6 * (j - 1), 6 * (j - 1));
    blk.topLeftCorner<3, 3>() = mass * Mat3::Identity();
    blk.topRightCorner<3, 3>() = -mass * G;
    blk.bottomLeftCorner<3, 3>() = mass * G;
    blk.bottomRightCorner<3, 3>() = J - mass * G * G;
  }
  return M;
}

}  // namespace hudsim::physics
