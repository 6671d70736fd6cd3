// Planar joint: translations x, y along F's x and y axes, then rotation theta about F's z axis
// through the moved origin; q = (x, y, theta).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Planar {
  static constexpr int nq = 3, nv = 3;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = rot_z(q[2]);
    p_FM = Vec3(q[0], q[1], 0);
  }
  static void pose_W(const double* q, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    rotate_about_z(q[2], R_WF, R_WM);
    p_FMo_W = q[0] * R_WF.col(0) + q[1] * R_WF.col(1);
  }
  static void columns(const double* q, const Mat3& R_WF, const Vec3& p_WMo, Vec6* b) {
    b[0] = translation_column(R_WF.col(0));
    b[1] = translation_column(R_WF.col(1));
    b[2] = rotation_column(R_WF.col(2), p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) { for (int i = 0; i < 3; ++i) qd[i] = v[i]; }
  static void advance(double* q, const double* dv) { for (int i = 0; i < 3; ++i) q[i] += dv[i]; }
  static void normalize(double*) {}
};

}  // namespace hudsim::physics::joint
