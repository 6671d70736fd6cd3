// Helpers for the validation tests: bodies and joints drawn in world coordinates at the initial
// configuration (every author body frame = the world frame at q = 0, so joint frames F and M coincide).
#pragma once

#include <cmath>
#include <random>
#include <string>

#include "physics/physics.h"
#include "tests/physics/multibody/mb_planar_four_bar_reference.h"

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

// A random symmetric positive definite inertia (principal moments 0.08..0.12, random axes).
inline Mat3 random_inertia(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.8, 1.2);
  Mat3 I = Mat3::Zero();
  I.diagonal() << u(rng) * 0.1, u(rng) * 0.1, u(rng) * 0.1;
  const Mat3 R = Quat(Eigen::Vector4d(u(rng) - 1.0, u(rng) - 0.9, u(rng) - 1.1, u(rng)).normalized()).toRotationMatrix();
  return R * I * R.transpose();
}
// A random frame: position in a 1 m cube about the origin, random orientation.
inline ModelBuilder::Frame random_frame(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return ModelBuilder::Frame{Vec3(u(rng), u(rng), u(rng)),
                             Quat(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix()};
}

// The spatial RSSR four-bar: crank A-B revolute about z (3 rad/s), a ball at B, the rocker D-C
// revolute about x, the loop cut at the ball C; 0.02 m square rods of 1 kg; gravity -9.81 along y.
inline void add_rssr(ModelBuilder& b) {
  const Vec3 A(0, 0, 0), B(0.3, 0, 0), D(0.6, 0.8, 0.5);
  const Vec3 C = D + Vec3(0, 0, 0.5);  // on the rocker circle about x through D, 1.0 m from B
  const int crank = rod(b, "crank", A, B, 1.0, 0.02);
  const int coupler = rod(b, "coupler", B, C, 1.0, 0.02);
  const int rocker = rod(b, "rocker", D, C, 1.0, 0.02);
  joint_at(b, "crank_pivot", JointType::kRevolute, 0, crank, A, Vec3::UnitZ(), {}, {3.0});
  joint_at(b, "ball_b", JointType::kSpherical, crank, coupler, B, Vec3::UnitZ());
  joint_at(b, "rocker_pivot", JointType::kRevolute, 0, rocker, D, Vec3::UnitX());
  cut_at(b, "ball_c", JointType::kSpherical, coupler, rocker, C, Vec3::UnitZ());
  b.set_gravity(Vec3(0, -9.81, 0));
}

// The solver's model of a PlanarFourBar at crank angle t2 and rate w2: bodies drawn in world
// coordinates at that configuration in the plane rotated by `tilt` about world x, revolutes
// normal to the plane (coordinates 0 there; the crank first, then the coupler relative to it,
// then the rocker), the loop cut at the coupler-rocker joint, the spring and the crank torque of
// the reference, gravity in the plane as the reference's plus g_normal along the plane normal
// (carried by the joints only).
inline ModelBuilder planar_four_bar_builder(const PlanarFourBar& r, double t2, double w2, double tilt = 0.0,
                                            double g_normal = 0.0, const std::string& name = "planar_four_bar") {
  const Mat3 R = Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix();
  auto W = [&](PlanarFourBar::Vec p) { return Vec3(R * Vec3(p.x, p.y, 0.0)); };
  const Vec3 normal = R * Vec3::UnitZ();
  const PlanarFourBar::Kinematics k = r.kinematics(t2);
  ModelBuilder b(name);
  int body[3];
  const char* names[3] = {"crank", "coupler", "rocker"};
  for (int i = 0; i < 3; ++i) {
    const Mat3 I_plane = Vec3(0.6, 0.6, 1.0).asDiagonal() * r.inertia[i];  // only Izz acts in the plane
    body[i] = b.add_body(names[i], r.mass[i], W(r.point(k, i, r.s[i], r.e[i]).p), R * I_plane * R.transpose());
  }
  joint_at(b, "crank_pivot", JointType::kRevolute, 0, body[0], W({0, 0}), normal, {}, {w2});
  joint_at(b, "crank_coupler", JointType::kRevolute, body[0], body[1], W(k.A), normal, {}, {(k.t3p - 1.0) * w2});
  joint_at(b, "rocker_pivot", JointType::kRevolute, 0, body[2], W({r.d, 0}), normal, {}, {k.t4p * w2});
  cut_at(b, "coupler_rocker", JointType::kRevolute, body[1], body[2], W(k.B), normal);
  if (r.stiffness > 0.0)
    b.add_spring("spring", 0, W({r.sx, r.sy}), body[1], W(r.point(k, 1, r.sa, r.se).p), r.stiffness, 0.0, r.rest);
  if (r.torque != 0.0) b.add_joint_force("drive", "crank_pivot", 0, r.torque);
  b.set_gravity(R * Vec3(r.gx, r.gy, 0.0) + g_normal * normal);
  return b;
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
