// Force elements against closed forms: constant motor torque, constant point force, and a
// user element that reproduces the built-in spring-damper exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/physics.h"

namespace hudsim::physics {
namespace {

// omega(t) = T t / I for a flywheel on a revolute with a constant motor torque.
TEST(Forces, ConstantMotorTorqueSpinsUpLinearly) {
  ModelBuilder b("flywheel");
  const int w = b.add_body("wheel", 2.0, Vec3::Zero(), Vec3(0.5, 0.5, 0.8).asDiagonal().toDenseMatrix());
  b.add_joint("axle", JointType::kRevolute, 0, ModelBuilder::Frame{}, w, ModelBuilder::Frame{});
  b.add_joint_force("motor", "axle", 0, 4.0);
  examples::Simulation sim(b.build());
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(sim.step().ok());
  const double t = sim.state().t;
  EXPECT_NEAR(sim.state().v[0], 4.0 / 0.8 * t, 1e-12);
  EXPECT_NEAR(sim.state().q[0], 0.5 * 4.0 / 0.8 * t * t, 1e-11);
}

// A constant force through the centre of mass of a free body plus gravity: p = (F/m + g) t^2 / 2;
// a pure torque about a principal axis: w = T t / I.
TEST(Forces, ConstantPointForceAndTorqueOnAFreeBody) {
  ModelBuilder b("free");
  const int body = b.add_body("body", 3.0, Vec3(0.1, 0, 0), Vec3(1, 2, 3).asDiagonal().toDenseMatrix());
  b.add_joint("free", JointType::kFloating, 0, ModelBuilder::Frame{}, body, ModelBuilder::Frame{Vec3(0.1, 0, 0), Mat3::Identity()});
  b.add_point_load("push", body, Vec3(0.1, 0, 0), Vec3(6, 0, 0), Vec3(0, 0, 0.3));
  b.set_gravity(Vec3(0, 0, -9.81));
  examples::Simulation sim(b.build());
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(sim.step().ok());
  const double t = sim.state().t;
  const State& s = sim.state();
  EXPECT_NEAR(s.q[0], 0.5 * 2.0 * t * t, 1e-10);
  EXPECT_NEAR(s.q[2], -0.5 * 9.81 * t * t, 1e-10);
  EXPECT_NEAR(s.v[5], 0.1 * t, 1e-12);  // angular velocity about z, F axes
}

// A spring-damper written against the element interface.
class ElementSpring : public ForceElement {
 public:
  std::string_view name() const override { return "element_spring"; }
  void evaluate(const ElementContext& ctx, std::span<const double>, std::span<double>, Loads& loads) override {
    const BodyKinematics& K = ctx.bodies[1];
    const Vec3 pA(0, 0, 0), pB = K.p_WBcm;
    const Vec3 d = pB - pA;
    const double L = d.norm();
    const Vec3 e = d / L;
    const double F = 80.0 * (L - 0.7) + 1.5 * e.dot(K.point_velocity(pB));
    loads.add_force_between(BodyIndex{0}, pA, BodyIndex{1}, pB, F * e);
  }
  double stored_energy(const ElementContext& ctx, std::span<const double>) const override {
    const double e = ctx.bodies[1].p_WBcm.norm() - 0.7;
    return 0.5 * 80.0 * e * e;
  }
};

TEST(Forces, ElementInterfaceMatchesBuiltInSpringDamper) {
  auto make = [](bool element) {
    ModelBuilder b("bob");
    const int bob = b.add_body("bob", 1.5, Vec3::Zero(), 0.01 * Mat3::Identity());
    b.add_joint("free", JointType::kFloating, 0, ModelBuilder::Frame{}, bob, ModelBuilder::Frame{}, {1.0, 0.2, 0, 1, 0, 0, 0},
                {0, 1.0, 0.3, 0, 0, 0});
    if (element) b.add_element(std::make_shared<ElementSpring>());
    else b.add_spring("spring", 0, Vec3::Zero(), bob, Vec3::Zero(), 80.0, 1.5, 0.7);
    b.set_gravity(Vec3(0, -9.81, 0));
    return b.build();
  };
  examples::Simulation a(make(false)), e(make(true));
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(a.step().ok());
    ASSERT_TRUE(e.step().ok());
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.state().q[i], e.state().q[i], 1e-12);
  EXPECT_NEAR(a.energy(), e.energy(), 1e-10);  // stored_energy() enters the mechanical energy
}

// Undamped: energy (kinetic + gravity + spring) is conserved.
TEST(Forces, SpringEnergyIsConserved) {
  ModelBuilder b("bob");
  const int bob = b.add_body("bob", 1.5, Vec3::Zero(), 0.01 * Mat3::Identity());
  b.add_joint("free", JointType::kFloating, 0, ModelBuilder::Frame{}, bob, ModelBuilder::Frame{}, {1.0, 0.2, 0, 1, 0, 0, 0},
              {0, 1.0, 0.3, 0, 0, 0});
  b.add_spring("spring", 0, Vec3::Zero(), bob, Vec3::Zero(), 80.0, 0.0, 0.7);
  b.set_gravity(Vec3(0, -9.81, 0));
  examples::Simulation sim(b.build());
  const double E0 = sim.energy();
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(sim.step().ok());
  EXPECT_NEAR(sim.energy(), E0, 1e-7);
}

}  // namespace
}  // namespace hudsim::physics
