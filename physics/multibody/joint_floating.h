// Floating (free) joint: q = (x, y, z, e0, e1, e2, e3): position of M's origin in F and the Euler
// parameters of R_FM; velocities = (velocity of M's origin in F axes, angular velocity in F axes).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Floating {
  static constexpr int nq = 7, nv = 6;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = euler_parameters_to_matrix(q + 3);
    p_FM = Vec3(q[0], q[1], q[2]);
  }
  static void pose_W(const double* q, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    Mat3 R_FM;
    Vec3 p_FM;
    pose(q, R_FM, p_FM);
    R_WM.noalias() = R_WF * R_FM;
    p_FMo_W.noalias() = R_WF * p_FM;
  }
  static void columns(const double* q, const Mat3& R_WF, const Vec3& p_WMo, Vec6* b) {
    for (int k = 0; k < 3; ++k) b[k] = translation_column(R_WF.col(k));
    for (int k = 0; k < 3; ++k) b[3 + k] = rotation_column(R_WF.col(k), p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) {
    for (int i = 0; i < 3; ++i) qd[i] = v[i];
    euler_parameter_rates(q + 3, Vec3(v[3], v[4], v[5]), qd + 3);
  }
  static void advance(double* q, const double* dv) {
    for (int i = 0; i < 3; ++i) q[i] += dv[i];
    euler_parameters_rotate(q + 3, Vec3(dv[3], dv[4], dv[5]));
  }
  static void normalize(double* q) { euler_parameters_normalize(q + 3); }
};

}  // namespace hudsim::physics::joint
