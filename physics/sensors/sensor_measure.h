// The measurement laws of the virtual sensors: pure functions of body kinematics (world frame W),
// one per kind of physical sensor. physics/sensors/sensor_set.h applies them after every step.
// Angles are right-handed; bodies' axes as authored (x forward, y left, z up on the tractor).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "physics/physics_element.h"

namespace hudsim::physics::sensing {

// Specific force f = a - g of an accelerometer moving with point P of body B, in B's axes:
// what the accelerometer feels (at rest on level ground: f_B = (0, 0, 9.81) m/s^2).
inline Vec3 specific_force_B(const Mat3& R_WB, const Vec3& a_WP, const Vec3& g_W) {
  return R_WB.transpose() * (a_WP - g_W);
}

// Inclinometer angles from the specific force in body axes. A body rolled by phi about its x axis
// at rest reads roll = phi; pitched by theta about its y axis it reads pitch = theta (x down for
// theta > 0). Under a steady lateral acceleration a_y (and no tilt) roll reads atan(a_y / g).
inline double tilt_roll(const Vec3& f_B) { return std::atan2(f_B.y(), f_B.z()); }
inline double tilt_pitch(const Vec3& f_B) { return std::atan2(-f_B.x(), std::hypot(f_B.y(), f_B.z())); }

// Heading (yaw) of body B: the angle of its x axis projected on the world's horizontal plane,
// from the world x axis towards y, in (-pi, pi].
inline double heading(const Mat3& R_WB) { return std::atan2(R_WB(1, 0), R_WB(0, 0)); }

// The angle in (-pi, pi] from a to b about the unit axis u (a, b perpendicular to u, any length).
inline double angle_about(const Vec3& u, const Vec3& a, const Vec3& b) {
  return std::atan2(u.dot(a.cross(b)), a.dot(b));
}

// Rotary encoder: the rotation of body B relative to body A about the axis about_B (unit, B's
// axes) read from the B direction dir_B (unit, perpendicular to about_B). Zero when B's axes are
// aligned with A's; for R_AB a rotation by theta about about_B, reads theta.
inline double encoder_angle(const Mat3& R_WA, const Mat3& R_WB, const Vec3& about_B, const Vec3& dir_B) {
  const Mat3 R_AB = R_WA.transpose() * R_WB;
  const Vec3 u_A = R_AB * about_B;
  Vec3 zero_A = dir_B - dir_B.dot(u_A) * u_A;  // the reading's zero: dir_B as A's components
  const Vec3 now_A = R_AB * dir_B;
  return angle_about(u_A, zero_A, now_A);
}

// Gravity-referenced angle: the rotation about about_B (unit, B's axes) of the B direction dir_B
// measured from the horizontal direction h = up x u (u = about_B in world axes, up = -g). For
// about = -y and dir = x on a body with x forward: zero when x is level, positive nose up.
// Undefined (returns 0) when the axis is vertical.
inline double horizon_angle(const Mat3& R_WB, const Vec3& about_B, const Vec3& dir_B, const Vec3& up_W) {
  const Vec3 u_W = R_WB * about_B;
  Vec3 h_W = up_W.cross(u_W);
  const double n = h_W.norm();
  if (n < 1e-12) return 0.0;
  h_W /= n;
  Vec3 e_W = R_WB * dir_B;
  e_W -= e_W.dot(u_W) * u_W;
  return angle_about(u_W, h_W, e_W);
}

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double pi = 3.14159265358979323846;
  a = std::remainder(a, 2.0 * pi);
  return a <= -pi ? a + 2.0 * pi : a;
}

}  // namespace hudsim::physics::sensing
