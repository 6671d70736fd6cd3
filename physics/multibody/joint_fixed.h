// Fixed joint: no coordinates; M coincides with F.
#pragma once

#include "physics/multibody/joint_common.h"

namespace hudsim::physics::joint {

struct Fixed {
  static constexpr int nq = 0, nv = 0;
  static void pose(const double*, Mat3& R_FM, Vec3& p_FM) {
    R_FM.setIdentity();
    p_FM.setZero();
  }
  static void pose_W(const double*, const Mat3& R_WF, Mat3& R_WM, Vec3& p_FMo_W) {
    R_WM = R_WF;
    p_FMo_W.setZero();
  }
  static void columns(const double*, const Mat3&, const Vec3&, Vec6*) {}
  static void qdot(const double*, const double*, double*) {}
  static void advance(double*, const double*) {}
  static void normalize(double*) {}
};

}  // namespace hudsim::physics::joint
