// Revolute joint: one rotation theta about F's z axis (M's z axis coincides with F's).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Revolute {
  static constexpr int nq = 1, nv = 1;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = rot_z(q[0]);
    p_FM.setZero();
  }
  // R_WM = R_WF R_FM and p_FMo expressed in W.
  static void pose_W(const double* q, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    rotate_about_z(q[0], R_WF, R_WM);
    p_FMo_W.setZero();
  }
  static void columns(const double* q, const Mat3& R_WF, const Vec3& p_WMo, Vec6* b) {
    b[0] = rotation_column(R_WF.col(2), p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) { qd[0] = v[0]; }
  static void advance(double* q, const double* dv) { q[0] += dv[0]; }
  static void normalize(double*) {}
};

}  // namespace hudsim::physics::joint
