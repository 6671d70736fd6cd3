// Cylindrical joint: translation d along F's z axis, then rotation theta about it; q = (d, theta).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Cylindrical {
  static constexpr int nq = 2, nv = 2;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = rot_z(q[1]);
    p_FM = Vec3(0, 0, q[0]);
  }
  static void pose_W(const double* q, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    rotate_about_z(q[1], R_WF, R_WM);
    p_FMo_W = q[0] * R_WF.col(2);
  }
  static void columns(const double* q, const Mat3& R_WF, const Vec3& p_WMo, Vec6* b) {
    b[0] = translation_column(R_WF.col(2));
    b[1] = rotation_column(R_WF.col(2), p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) { qd[0] = v[0]; qd[1] = v[1]; }
  static void advance(double* q, const double* dv) { q[0] += dv[0]; q[1] += dv[1]; }
  static void normalize(double*) {}
};

}  // namespace hudsim::physics::joint
