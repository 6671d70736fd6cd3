#include "physics/multibody/mb_mass_matrix.h"

namespace hudsim::physics {

namespace {
inline Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}
}  // namespace

void mass_matrix_tip_to_base(const Model& m, Workspace& ws) {
  const int nb = m.body_count();
  const int nv = m.nv;
  const auto wrenches = ws.loads.wrenches();
  // One backward pass (tip to base). Children (higher indices) add into their parent's
  // accumulators before the parent is reached; the parent then adds its own body terms.
  for (int j = 1; j < nb; ++j) {
    ws.MA[j].m = 0.0;
    ws.MA[j].h.setZero();
    ws.MA[j].J_O.setZero();
    ws.QA[j].setZero();
  }
  double* Mz = ws.Mz.data();
  for (int j = nb - 1; j >= 1; --j) {
    const Body& B = m.bodies[j];
    const BodyKinematics& K = ws.body[j];
    const double mass = B.mass;
    const Vec3& p = K.p_WBcm;
    // Inertia about the centre of mass in world axes, J_W = R I R^T (symmetric; 6 entries).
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
    auto& C = ws.MA[j];
    C.m += mass;
    C.h += mass * p;
    // J_O += J_W + m (|p|^2 I - p p^T)
    const double px = p.x(), py = p.y(), pz = p.z();
    const double J01 = J_W(0, 1) - mass * px * py, J02 = J_W(0, 2) - mass * px * pz, J12 = J_W(1, 2) - mass * py * pz;
    C.J_O(0, 0) += J_W(0, 0) + mass * (py * py + pz * pz);
    C.J_O(1, 1) += J_W(1, 1) + mass * (px * px + pz * pz);
    C.J_O(2, 2) += J_W(2, 2) + mass * (px * px + py * py);
    C.J_O(0, 1) += J01;
    C.J_O(1, 0) += J01;
    C.J_O(0, 2) += J02;
    C.J_O(2, 0) += J02;
    C.J_O(1, 2) += J12;
    C.J_O(2, 1) += J12;
    const Vec6& D = ws.D[j];
    const Vec3 w = K.w_WB;
    const Vec3 v_G = K.v_WO + w.cross(p);
    const Vec3 ma_G = mass * (D.head<3>() + D.tail<3>().cross(p) + w.cross(v_G));
    const Vec6& W = wrenches[static_cast<std::size_t>(j)];
    const Vec3 f_G = mass * m.gravity_W - ma_G;  // gravity and inertia force through the centre of mass
    const Vec3 f = W.head<3>() + f_G;
    const Vec3 n = W.tail<3>() + p.cross(f_G) - J_W * D.tail<3>() - w.cross(J_W * w);
    ws.QA[j].head<3>() += f;
    ws.QA[j].tail<3>() += n;
    // rows of Mz and Qz of joint j (its composite is complete now)
    const Joint& J = m.joints[j - 1];
    for (int k = J.v_start; k < J.v_start + J.nv; ++k) {
      const Vec6& bk = ws.b[k];
      const Vec3 bs = bk.head<3>(), bw = bk.tail<3>();
      Vec6 F;
      F.head<3>() = C.m * bs - C.h.cross(bw);
      F.tail<3>() = C.h.cross(bs) + C.J_O * bw;
      for (int c = k; c >= 0; c = m.v_parent[c]) {
        const double mck = ws.b[c].dot(F);
        Mz[c * nv + k] = mck;
        Mz[k * nv + c] = mck;
      }
      ws.Qz[k] = bk.dot(ws.QA[j]) + ws.Qjoint[k];
    }
    if (J.parent > 0) {
      auto& P = ws.MA[J.parent];
      P.m += C.m;
      P.h += C.h;
      P.J_O += C.J_O;
      ws.QA[J.parent] += ws.QA[j];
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
