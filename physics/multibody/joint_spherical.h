// Spherical joint: Euler parameters q = (e0, e1, e2, e3) of R_FM; velocities = the relative angular
// velocity expressed in F (three rotations about F's axes through the joint centre).
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Spherical {
  static constexpr int nq = 4, nv = 3;
  static void pose(const double* q, Mat3& R_FM, Vec3& p_FM) {
    R_FM = euler_parameters_to_matrix(q);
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
    for (int k = 0; k < 3; ++k) b[k] = rotation_column(R_WF.col(k), p_WMo);
  }
  static void qdot(const double* q, const double* v, double* qd) { euler_parameter_rates(q, Vec3(v[0], v[1], v[2]), qd); }
  static void advance(double* q, const double* dv) { euler_parameters_rotate(q, Vec3(dv[0], dv[1], dv[2])); }
  static void normalize(double* q) { euler_parameters_normalize(q); }
};

}  // namespace hudsim::physics::joint
