// The articulated-body recursion (mb_articulated.cpp) against the reduced mass matrix: on trees
// without loops its accelerations must solve Mz zddot = Qz (evaluate_terms + penalty_dynamics)
// for every joint type, at random states, with springs, point loads, joint forces and elements.
#include <gtest/gtest.h>

#include <random>

#include "physics/multibody/mb_articulated.h"
#include "physics/multibody/mb_forces.h"
#include "physics/physics.h"
#include "tests/physics/multibody/mb_test_models.h"

namespace hudsim::physics {
namespace {

using testing::random_frame;
using testing::random_inertia;

// A joint force on one coordinate and a force at a body point, from an element (the Loads path).
class PushElement : public ForceElement {
 public:
  PushElement(int body, int coordinate) : body_(body), coordinate_(coordinate) {}
  std::string_view name() const override { return "push"; }
  void evaluate(const ElementContext& ctx, std::span<const double>, std::span<double>, Loads& loads) override {
    const BodyKinematics& K = ctx.bodies[static_cast<std::size_t>(body_)];
    const Vec3 p = K.point_position(Vec3(0.1, -0.05, 0.02));
    loads.add_force_at(BodyIndex{body_}, Vec3(3.0, -1.0, 2.0) - 0.5 * K.point_velocity(p), p);
    loads.add_joint_force(static_cast<std::size_t>(coordinate_), 0.7 - 0.2 * ctx.zdot[coordinate_]);
  }

 private:
  int body_, coordinate_;
};

// A branched tree with the given joint types and parents, random frames, masses and inertias;
// with loads: springs between branches, a point load, a constant joint force and an element.
Model tree(unsigned seed, const std::vector<JointType>& types, const std::vector<int>& parents, bool loads) {
  std::mt19937 rng(seed);
  ModelBuilder b("tree");
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = static_cast<int>(types.size());
  for (int i = 0; i < n; ++i) {
    const int body = b.add_body("b" + std::to_string(i + 1), 1.0 + 0.3 * i, Vec3(u(rng), u(rng), u(rng)) * 0.2,
                                random_inertia(rng));
    b.add_joint("j" + std::to_string(i + 1), types[i], parents[i], random_frame(rng), body, random_frame(rng));
  }
  if (loads) {
    b.add_spring("s1", 1, Vec3(0.1, 0, 0), n, Vec3(0, 0.1, 0), 50.0, 2.0, 0.3);
    b.add_spring("s2", 0, Vec3(0.2, 0.5, 0), n - 1, Vec3(0, 0, 0.1), 30.0, 1.0, 0.1);
    b.add_point_load("p", 2, Vec3(0.05, 0.1, 0), Vec3(1.0, 2.0, -3.0), Vec3(0.3, -0.2, 0.1));
    for (int i = 0; i < n; ++i)
      if (joint_nv(types[i]) > 0) {
        b.add_joint_force("tau", "j" + std::to_string(i + 1), joint_nv(types[i]) - 1, 1.5);
        break;
      }
  }
  if (loads) {
    int nv = 0;
    for (JointType t : types) nv += joint_nv(t);
    b.add_element(std::make_shared<PushElement>(n, nv - 1));
  }
  b.set_gravity(Vec3(0.3, -9.81, 0.5));
  return b.build();
}

// A random state: any positions (Euler parameters normalised), velocities of order 2.
State random_state(const Model& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s = make_state(m);
  for (double& q : s.q) q = 2.0 * u(rng);
  normalize_positions(m, s.q.data());
  for (double& v : s.v) v = 2.0 * u(rng);
  return s;
}

// zddot from the mass matrix (the reference) and from the recursion; checks the recursion's
// residual in Mz zddot = Qz (rounding level) and returns max |difference| relative to the largest
// acceleration (which the conditioning of Mz bounds: ~1e-12 for the light-based chains).
double compare(const Model& m, const State& s) {
  Workspace ws = make_workspace(m);
  std::vector<double> ref(m.nv), aba(m.nv), fd(m.nv);
  EXPECT_TRUE(evaluate_terms(m, s.t, s.q.data(), s.v.data(), s.x.data(), ws));
  EXPECT_TRUE(penalty_dynamics(m, ref.data(), ws));
  EXPECT_TRUE(articulated_dynamics(m, aba.data(), ws));  // kinematics and loads of evaluate_terms
  EXPECT_TRUE(forward_dynamics(m, s.t, s.q.data(), s.v.data(), s.x.data(), fd.data(), ws));
  double amax = 0.0, err = 0.0;
  for (int i = 0; i < m.nv; ++i) {
    amax = std::max(amax, std::abs(ref[i]));
    err = std::max(err, std::abs(aba[i] - ref[i]));
    EXPECT_EQ(fd[i], aba[i]) << "forward_dynamics takes the recursion on open trees";
  }
  EXPECT_GT(amax, 1.0);
  // backward error: the residual of Mz zddot = Qz (independent of the conditioning of Mz)
  EXPECT_TRUE(evaluate_terms(m, s.t, s.q.data(), s.v.data(), s.x.data(), ws));
  double res = 0.0, scale = 0.0;
  for (int i = 0; i < m.nv; ++i) {
    double r = -ws.Qz[i], sc = std::abs(ws.Qz[i]);
    for (int k = 0; k < m.nv; ++k) {
      r += ws.Mz[i * m.nv + k] * aba[k];
      sc += std::abs(ws.Mz[i * m.nv + k] * aba[k]);
    }
    res = std::max(res, std::abs(r));
    scale = std::max(scale, sc);
  }
  EXPECT_LT(res / scale, 1e-14);
  return err / amax;
}

TEST(Articulated, ChainMatchesMassMatrixSolve) {
  const Model m = examples::chain13();
  ASSERT_TRUE(m.rows.empty());
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) EXPECT_LT(compare(m, random_state(m, seed)), 1e-11) << seed;
  // and at the spec's initial state
  EXPECT_LT(compare(m, make_state(m)), 1e-11);
  const Model m64 = examples::chain(64);
  EXPECT_LT(compare(m64, random_state(m64, 9)), 1e-11);
}

TEST(Articulated, BranchedRevoluteTreeMatchesMassMatrixSolve) {
  using T = JointType;
  const std::vector<T> types(9, T::kRevolute);
  const std::vector<int> parents = {0, 1, 1, 2, 2, 3, 1, 7, 7};
  for (unsigned seed : {1u, 2u, 3u}) {
    const Model m = tree(seed, types, parents, false);
    EXPECT_LT(compare(m, random_state(m, seed + 10)), 1e-12) << seed;
  }
}

// Every joint type, at the root and deeper (a floating joint below a revolute, a spherical root).
TEST(Articulated, EveryJointTypeMatchesMassMatrixSolve) {
  using T = JointType;
  const std::vector<T> types1 = {T::kFloating,  T::kRevolute, T::kPrismatic, T::kCylindrical, T::kUniversal,
                                 T::kSpherical, T::kPlanar,   T::kFixed,     T::kRevolute};
  const std::vector<int> parents1 = {0, 1, 2, 1, 4, 5, 3, 6, 8};
  const std::vector<T> types2 = {T::kSpherical, T::kRevolute, T::kFloating, T::kPlanar,   T::kFixed,
                                 T::kUniversal, T::kPrismatic, T::kCylindrical, T::kFloating};
  const std::vector<int> parents2 = {0, 1, 2, 1, 4, 3, 5, 7, 6};
  for (bool loads : {false, true})
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
      const Model m1 = tree(seed, types1, parents1, loads);
      EXPECT_LT(compare(m1, random_state(m1, seed + 20)), 1e-12) << "tree 1, seed " << seed << ", loads " << loads;
      const Model m2 = tree(seed, types2, parents2, loads);
      EXPECT_LT(compare(m2, random_state(m2, seed + 30)), 1e-12) << "tree 2, seed " << seed << ", loads " << loads;
    }
}

// The loads change the accelerations (so the comparison above exercises them).
TEST(Articulated, LoadsEnterTheAccelerations) {
  using T = JointType;
  const std::vector<T> types = {T::kFloating, T::kRevolute, T::kSpherical, T::kPrismatic};
  const std::vector<int> parents = {0, 1, 2, 1};
  const Model a = tree(5, types, parents, false), b = tree(5, types, parents, true);
  const State s = random_state(a, 5);
  Workspace wa = make_workspace(a), wb = make_workspace(b);
  std::vector<double> za(a.nv), zb(b.nv);
  ASSERT_TRUE(forward_dynamics(a, 0.0, s.q.data(), s.v.data(), s.x.data(), za.data(), wa));
  ASSERT_TRUE(forward_dynamics(b, 0.0, s.q.data(), s.v.data(), s.x.data(), zb.data(), wb));
  for (int i = 0; i < a.nv; ++i) EXPECT_GT(std::abs(za[i] - zb[i]), 1e-3) << i;
}

// A slender rod turning about its own axis has no inertia about the joint: reported as singular,
// naming the joint, as the mass-matrix solve does.
TEST(Articulated, ZeroInertiaAboutTheJointIsSingular) {
  ModelBuilder b("spindle");
  Mat3 I = Mat3::Zero();
  I(0, 0) = I(1, 1) = 0.1;
  const int rod = b.add_body("rod", 1.0, Vec3::Zero(), I);
  b.add_joint("axle", JointType::kRevolute, 0, ModelBuilder::Frame{}, rod, ModelBuilder::Frame{}, {0.3}, {1.0});
  const Model m = b.build();
  State s = make_state(m);
  Workspace ws = make_workspace(m);
  std::vector<double> a(m.nv);
  EXPECT_FALSE(forward_dynamics(m, 0.0, s.q.data(), s.v.data(), s.x.data(), a.data(), ws));
  EXPECT_EQ(ws.status.code, Status::kSingular);
  EXPECT_EQ(ws.status.joint, 0);
}

// The free chain over 10 s under RK4 (now through the recursion): chaotic, so only the size of the
// energy error is checked (the mass-matrix path gave 0.26-0.29 J).
TEST(Articulated, Chain13Rk4EnergyOverTenSeconds) {
  examples::Simulation sim(examples::chain13());
  const double E0 = sim.energy();
  double dE = 0.0;
  const long steps = std::lround(10.0 / sim.model().h);
  for (long i = 0; i < steps; ++i) {
    ASSERT_TRUE(sim.step().ok()) << i;
    if (i % 10 == 9) dE = std::max(dE, std::abs(sim.energy() - E0));
  }
  EXPECT_LT(dE, 1.0);
  EXPECT_GT(dE, 1e-4);  // RK4 does not conserve energy exactly: the run did happen
}

TEST(Articulated, StepIsDeterministic) {
  auto run = [] {
    examples::Simulation sim(examples::chain13());
    for (int i = 0; i < 500; ++i) sim.step();
    return sim.state().q;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);  // bit-identical
}

}  // namespace
}  // namespace hudsim::physics
