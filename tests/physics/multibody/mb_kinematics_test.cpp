// Recursive kinematics against finite differences on a tree with every joint type: joint vectors b
// (body velocities Z), bias accelerations D (zddot = 0), and point accelerations.
#include <gtest/gtest.h>

#include <random>

#include "physics/physics.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace hudsim::physics {
namespace {

using testing::random_frame;
using testing::random_inertia;

// A branched tree using all eight joint types.
Model all_joints_tree(unsigned seed) {
  std::mt19937 rng(seed);
  ModelBuilder b("all_joints");
  const JointType types[] = {JointType::kFloating, JointType::kRevolute,  JointType::kPrismatic,
                             JointType::kCylindrical, JointType::kUniversal, JointType::kSpherical,
                             JointType::kPlanar, JointType::kFixed,     JointType::kRevolute};
  const int parents[] = {0, 1, 2, 1, 4, 5, 3, 6, 8};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 9; ++i) {
    const int body = b.add_body("b" + std::to_string(i + 1), 1.0 + 0.3 * i, Vec3(u(rng), u(rng), u(rng)) * 0.2, random_inertia(rng));
    const JointType t = types[i];
    std::vector<double> q(joint_nq(t)), v(joint_nv(t));
    for (auto& x : q) x = u(rng);
    for (auto& x : v) x = 2.0 * u(rng);
    b.add_joint("j" + std::to_string(i + 1), t, parents[i], random_frame(rng), body, random_frame(rng), q, v);
  }
  b.set_gravity(Vec3(0.3, -9.81, 0.5));
  return b.build();
}

// positions after moving along v for time dt (exact increments for Euler parameters)
std::vector<double> moved(const Model& m, std::vector<double> q, const std::vector<double>& v, double dt) {
  std::vector<double> dv(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) dv[i] = v[i] * dt;
  advance_positions(m, q.data(), dv.data());
  return q;
}

Vec3 rotation_vector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(Kinematics, BodyVelocitiesMatchFiniteDifferencesOfPoses) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Model m = all_joints_tree(seed);
    State s = make_state(m);
    Workspace ws = make_workspace(m), wp = make_workspace(m), wm = make_workspace(m);
    fwd_position_base_to_tip(m, s.q.data(), ws);
    fwd_velocity_base_to_tip(m, s.v.data(), ws);
    const double e = 1e-6;
    const auto qp = moved(m, s.q, s.v, e), qm = moved(m, s.q, s.v, -e);
    fwd_position_base_to_tip(m, qp.data(), wp);
    fwd_position_base_to_tip(m, qm.data(), wm);
    for (int j = 1; j < m.body_count(); ++j) {
      const Vec3 vG = (wp.body[j].p_WBcm - wm.body[j].p_WBcm) / (2 * e);
      const Vec3 w = rotation_vector(wp.body[j].R_WB * wm.body[j].R_WB.transpose()) / (2 * e);
      EXPECT_LT((ws.body[j].point_velocity(ws.body[j].p_WBcm) - vG).norm(), 1e-6) << "seed " << seed << " body " << j;
      EXPECT_LT((ws.body[j].w_WB - w).norm(), 1e-6) << "seed " << seed << " body " << j;
    }
  }
}

TEST(Kinematics, BiasAccelerationsMatchFiniteDifferencesOfVelocities) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Model m = all_joints_tree(seed);
    State s = make_state(m);
    Workspace ws = make_workspace(m), wp = make_workspace(m), wm = make_workspace(m);
    fwd_position_base_to_tip(m, s.q.data(), ws);
    fwd_velocity_base_to_tip(m, s.v.data(), ws);
    const double e = 1e-5;
    // zddot = 0: v constant, q moves along v
    const auto qp = moved(m, s.q, s.v, e), qm = moved(m, s.q, s.v, -e);
    fwd_position_base_to_tip(m, qp.data(), wp);
    fwd_velocity_base_to_tip(m, s.v.data(), wp);
    fwd_position_base_to_tip(m, qm.data(), wm);
    fwd_velocity_base_to_tip(m, s.v.data(), wm);
    for (int j = 1; j < m.body_count(); ++j) {
      const Vec6 D = (wp.Z[j] - wm.Z[j]) / (2 * e);
      EXPECT_LT((ws.D[j] - D).norm(), 1e-5 * (1 + D.norm())) << "seed " << seed << " body " << j << "\n"
                                                             << ws.D[j].transpose() << "\n" << D.transpose();
    }
  }
}

TEST(MassMatrix, RecursionEqualsExplicitRtMR) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const Model m = all_joints_tree(seed);
    State s = make_state(m);
    Workspace ws = make_workspace(m);
    ASSERT_TRUE(evaluate_terms(m, 0.0, s.q.data(), s.v.data(), s.x.data(), ws));
    const Eigen::MatrixXd R = velocity_transformation(m, ws);
    const Eigen::MatrixXd Mbar = body_mass_matrix(m, ws);
    const Eigen::MatrixXd Mref = R.transpose() * Mbar * R;
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Mz(ws.Mz.data(), m.nv, m.nv);
    for (int c = 0; c < m.nv; ++c)
      EXPECT_LT((Mz.col(c) - Mref.col(c)).norm(), 1e-12 * (1 + Mref.norm())) << "seed " << seed << " column " << c;
  }
}

// Qz = R^T (Q - C) - R^T Mbar Rdot zdot with Q - C the body Newton-Euler terms; equivalently the
// residual of every body's Newton-Euler equations, mapped by R^T, vanishes at the solved zddot.
TEST(MassMatrix, SolvedAccelerationsSatisfyBodyNewtonEuler) {
  const Model m = all_joints_tree(7);
  State s = make_state(m);
  Workspace ws = make_workspace(m);
  std::vector<double> a(m.nv);
  ASSERT_TRUE(forward_dynamics(m, 0.0, s.q.data(), s.v.data(), s.x.data(), a.data(), ws));
  std::vector<Vec6> Zdot(m.body_count());
  body_accelerations(m, a.data(), ws, Zdot.data());
  // per-body residual [f - m aG; nG - (J wdot + w x J w)] expressed as a wrench about the origin
  Eigen::VectorXd res(6 * (m.body_count() - 1));
  for (int j = 1; j < m.body_count(); ++j) {
    const BodyKinematics& K = ws.body[j];
    const double mass = m.bodies[j].mass;
    const Mat3 J = K.R_WB * m.bodies[j].I_Bcm_B * K.R_WB.transpose();
    const Vec3 aG = point_acceleration(ws, j, Zdot[j], K.p_WBcm);
    const Vec3 f = mass * m.gravity_W - mass * aG;
    const Vec3 wd = Zdot[j].tail<3>();
    const Vec3 nG = -(J * wd + K.w_WB.cross(J * K.w_WB));
    res.segment<3>(6 * (j - 1)) = f;
    res.segment<3>(6 * (j - 1) + 3) = nG + K.p_WBcm.cross(f);
  }
  const Eigen::MatrixXd R = velocity_transformation(m, ws);
  EXPECT_LT((R.transpose() * res).norm(), 1e-9);
}

}  // namespace
}  // namespace hudsim::physics
