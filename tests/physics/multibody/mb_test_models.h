// Helpers for the validation tests: bodies and joints drawn in world coordinates at the initial
// configuration (every author body frame = the world frame at q = 0, so joint frames F and M coincide).
#pragma once

#include <cmath>
#include <string>

#include "physics/physics.h"

namespace hudsim::physics::testing {

// Rotation taking z onto the unit axis u.
inline Mat3 z_to(const Vec3& u) { return Quat::FromTwoVectors(Vec3::UnitZ(), u.normalized()).toRotationMatrix(); }

// A uniform rod from p0 to p1 (square section a, or slender when a = 0), inertia in world axes.
inline int rod(ModelBuilder& b, const std::string& name, const Vec3& p0, const Vec3& p1, double mass, double a = 0.0) {
  const Vec3 d = p1 - p0;
  const double L = d.norm();
  const Vec3 u = d / L;
  const double It = mass * (L * L + a * a) / 12.0, Ia = mass * a * a / 6.0;
  const Mat3 I = It * (Mat3::Identity() - u * u.transpose()) + Ia * u * u.transpose();
  return b.add_body(name, mass, 0.5 * (p0 + p1), I);
}

// A joint at world point p with axis u (F = M at the initial configuration).
inline int joint_at(ModelBuilder& b, const std::string& name, JointType t, int parent, int child, const Vec3& p,
                    const Vec3& u, std::vector<double> q0 = {}, std::vector<double> v0 = {}, bool locked = false) {
  const ModelBuilder::Frame f{p, z_to(u)};
  return b.add_joint(name, t, parent, f, child, f, std::move(q0), std::move(v0), locked);
}
inline void cut_at(ModelBuilder& b, const std::string& name, JointType t, int a, int c, const Vec3& p, const Vec3& u) {
  const ModelBuilder::Frame f{p, z_to(u)};
  b.add_cut_joint(name, t, a, f, c, f);
}

// Total angular momentum about the world origin.
inline Vec3 angular_momentum(const Model& m, const State& s, Workspace& ws) {
  fwd_position_base_to_tip(m, s.q.data(), ws);
  fwd_velocity_base_to_tip(m, s.v.data(), ws);
  Vec3 L = Vec3::Zero();
  for (int j = 1; j < m.body_count(); ++j) {
    const BodyKinematics& K = ws.body[j];
    const Mat3 J = K.R_WB * m.bodies[j].I_Bcm_B * K.R_WB.transpose();
    L += J * K.w_WB + m.bodies[j].mass * K.p_WBcm.cross(K.point_velocity(K.p_WBcm));
  }
  return L;
}

}  // namespace hudsim::physics::testing
