// Universal (Cardan) joint: rotation theta1 about F's x axis, then theta2 about the intermediate
// y axis; R_FM = Rx(theta1) Ry(theta2); q = (theta1, theta2). The second axis turns with theta1,
// which adds (u1 thetadot1) x (u2 thetadot2) to the bias acceleration (handled in the velocity pass).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Universal {
  static constexpr int nq = 2, nv = 2;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = rot_x(q[0]) * rot_y(q[1]);
    p_FM.setZero();
  }
  static void pose_W(const double* q, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    Mat3 R_FM;
    Vec3 p_FM;
    pose(q, R_FM, p_FM);
    R_WM.noalias() = R_WF * R_FM;
    p_FMo_W.noalias() = R_WF * p_FM;
  }
  static void columns(const double* q, const Mat3& R_WF, const Vec3& p_WMo, Vec6* b) {
    const Vec3 u1 = R_WF.col(0);
    const Vec3 u2 = R_WF * rot_x(q[0]).col(1);
    b[0] = rotation_column(u1, p_WMo);
    b[1] = rotation_column(u2, p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) { qd[0] = v[0]; qd[1] = v[1]; }
  static void advance(double* q, const double* dv) { q[0] += dv[0]; q[1] += dv[1]; }
  static void normalize(double*) {}
};

}  // namespace hudsim::physics::joint
