// Helpers shared by the joint types (one file per joint type: joint_<type>.h).
// Every joint maps its position coordinates q to the pose X_FM of frame M (on the child) in frame F
// (on the parent) and writes its joint vectors b (one per velocity coordinate, world frame, Z form):
//   translation along unit u:            b = [u; 0]
//   rotation about unit u through o:     b = [o x u; u]     (o = the joint's moving origin, p_WMo)
// Translational velocity coordinates come first, then rotational ones (see physics/NOTATION.md).
#pragma once

#include <cmath>

#include "physics/multibody/mb_sincos.h"
#include "physics/physics_element.h"

namespace hudsim::physics::joint {

// (Element-wise: Eigen's comma initializer of 3-vectors into a 6-vector trips a false
// -Warray-bounds of GCC 12 under AVX.)
inline Vec6 translation_column(const Vec3& u_W) {
  Vec6 b;
  b(0) = u_W.x(), b(1) = u_W.y(), b(2) = u_W.z(), b(3) = 0.0, b(4) = 0.0, b(5) = 0.0;
  return b;
}
inline Vec6 rotation_column(const Vec3& u_W, const Vec3& p_WO) {
  Vec6 b;
  b(0) = p_WO.y() * u_W.z() - p_WO.z() * u_W.y();
  b(1) = p_WO.z() * u_W.x() - p_WO.x() * u_W.z();
  b(2) = p_WO.x() * u_W.y() - p_WO.y() * u_W.x();
  b(3) = u_W.x(), b(4) = u_W.y(), b(5) = u_W.z();
  return b;
}
// R_WM = R_WF Rz(theta), by combining F's first two columns (12 multiplications instead of 27).
inline void rotate_about_z(double theta, const Mat3& R_WF, Mat3& R_WM) {
  double s, c;
  angle_sincos(theta, s, c);
  R_WM.col(0) = c * R_WF.col(0) + s * R_WF.col(1);
  R_WM.col(1) = c * R_WF.col(1) - s * R_WF.col(0);
  R_WM.col(2) = R_WF.col(2);
}
inline Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}
inline Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}
inline Mat3 rot_z(double a) {
  double s, c;
  angle_sincos(a, s, c);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}
// Rotation matrix of Euler parameters e = (e0, e1, e2, e3) (normalised here, so RK4 stages may
// pass slightly unnormalised values).
inline Mat3 euler_parameters_to_matrix(const double* e) {
  const double n2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  const double s = 2.0 / n2;
  const double e0 = e[0], e1 = e[1], e2 = e[2], e3 = e[3];
  Mat3 R;
  R << 1 - s * (e2 * e2 + e3 * e3), s * (e1 * e2 - e0 * e3), s * (e1 * e3 + e0 * e2),
      s * (e1 * e2 + e0 * e3), 1 - s * (e1 * e1 + e3 * e3), s * (e2 * e3 - e0 * e1),
      s * (e1 * e3 - e0 * e2), s * (e2 * e3 + e0 * e1), 1 - s * (e1 * e1 + e2 * e2);
  return R;
}
// edot = 1/2 [0; w] (x) e for an angular velocity w expressed in the fixed frame F.
inline void euler_parameter_rates(const double* e, const Vec3& w_F, double* edot) {
  edot[0] = 0.5 * (-w_F.x() * e[1] - w_F.y() * e[2] - w_F.z() * e[3]);
  edot[1] = 0.5 * (w_F.x() * e[0] + w_F.y() * e[3] - w_F.z() * e[2]);
  edot[2] = 0.5 * (-w_F.x() * e[3] + w_F.y() * e[0] + w_F.z() * e[1]);
  edot[3] = 0.5 * (w_F.x() * e[2] - w_F.y() * e[1] + w_F.z() * e[0]);
}
// e <- exp(theta_F / 2) (x) e: an exact finite rotation by the rotation vector theta_F (in F), normalised.
inline void euler_parameters_rotate(double* e, const Vec3& theta_F) {
  const double a = theta_F.norm();
  double c, s;
  if (a < 1e-8) {
    c = 1.0 - a * a / 8.0;
    s = 0.5 - a * a / 48.0;
  } else {
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  const double r0 = c, r1 = s * theta_F.x(), r2 = s * theta_F.y(), r3 = s * theta_F.z();
  const double e0 = e[0], e1 = e[1], e2 = e[2], e3 = e[3];
  e[0] = r0 * e0 - r1 * e1 - r2 * e2 - r3 * e3;
  e[1] = r0 * e1 + r1 * e0 + r2 * e3 - r3 * e2;
  e[2] = r0 * e2 - r1 * e3 + r2 * e0 + r3 * e1;
  e[3] = r0 * e3 + r1 * e2 - r2 * e1 + r3 * e0;
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
  for (int i = 0; i < 4; ++i) e[i] /= n;
}
inline void euler_parameters_normalize(double* e) {
  const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
  for (int i = 0; i < 4; ++i) e[i] /= n;
}

}  // namespace hudsim::physics::joint
