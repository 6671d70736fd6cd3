// The tire (physics/vehicle/vehicle_tire.h): disc contact with the terrain and the LuGre patch
// force, including a frictionless surface (friction factor 0).
#include "physics/vehicle/vehicle_tire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

dsl::WheelDesc rear_wheel() { return test::reference_tractor().wheels[2]; }

// A carrier whose centre of mass is the wheel centre, at height z, moving at v along x.
BodyKinematics carrier(double z, double v = 0.0) {
  BodyKinematics B;
  B.p_WBcm = Vec3(0, 0, z);
  B.v_WO = Vec3(v, 0, 0);
  return B;
}

Tire centred_tire(const dsl::WheelDesc& desc) {
  dsl::WheelDesc w = desc;
  w.center = {0, 0, 0};
  return make_tire(w, BodyIndex{1}, "wheel");
}

TEST(Tire, NormalForceIsTheDiscPenaltyAtTheLoadedRadius) {
  const auto terrain = make_terrain({});
  const dsl::WheelDesc w = rear_wheel();
  const Tire tire = centred_tire(w);
  const double d = 0.01;  // penetration of every disc
  const TireEval t = evaluate_tire(tire, *terrain, carrier(w.radius - d), 0.0, 0.0, 0.0, 1.3e-3);
  EXPECT_NEAR(t.normal_force, w.vertical_stiffness * d, 1e-9 * w.vertical_stiffness * d);
  EXPECT_NEAR(t.radius, w.radius - d, 1e-12);
  EXPECT_NEAR((t.n_W - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.p_WC.z(), 0.0, 1e-12);
  EXPECT_EQ(t.fx, 0.0);  // at rest, no deflection: no tangential force
  // Above the ground: no contact, bristles relax.
  const TireEval air = evaluate_tire(tire, *terrain, carrier(w.radius + 0.1), 0.0, 0.01, 0.0, 0.0);
  EXPECT_EQ(air.normal_force, 0.0);
  EXPECT_NEAR(air.zdot_x, -kBristleRelaxRate * 0.01, 1e-15);
}

TEST(Tire, LuGreWithZeroFrictionTransmitsNoForceAndRelaxes) {
  const LuGreParams p;
  for (double h : {0.0, 1.3e-3})
    for (double vr : {0.0, 0.3, -4.0}) {
      const LuGreOutput l = lugre_evaluate(p, {vr, 0.5 * vr, 3.0, 0.0}, 0.002, -0.001, h);
      EXPECT_EQ(l.mu_x, 0.0) << vr;
      EXPECT_EQ(l.mu_y, 0.0) << vr;
      EXPECT_DOUBLE_EQ(l.zdot_x, -kBristleRelaxRate * 0.002 / (1.0 + h * kBristleRelaxRate));
      EXPECT_DOUBLE_EQ(l.zdot_y, kBristleRelaxRate * 0.001 / (1.0 + h * kBristleRelaxRate));
      EXPECT_EQ(lugre_steady_mu(p, vr, 3.0, 0.0), 0.0);
      EXPECT_EQ(lugre_distributed_steady_mu(p, vr, 3.0, 0.25, 0.0), 0.0);
    }
  // Just above zero friction the force is bounded by the small friction (no jump but sigma2 v_r).
  const LuGreOutput tiny = lugre_evaluate(p, {2.0, 0.0, 3.0, 1e-12}, 0.0, 0.0, 1.3e-3);
  EXPECT_TRUE(std::isfinite(tiny.mu_x));
  EXPECT_LT(std::abs(tiny.mu_x), p.sigma2 * 2.0 + 1e-9);
}

TEST(Tire, FrictionlessRegionGivesNoTangentialForce) {
  dsl::TerrainDesc td;
  td.regions.push_back({"ice", -1, 1, -1, 1, 0.0, 1.0});
  const auto terrain = make_terrain(td);
  const dsl::WheelDesc w = rear_wheel();
  const Tire tire = centred_tire(w);
  // Sliding (locked wheel at 3 m/s) with a deflected bristle: no force, finite rates, no damping.
  const TireEval t = evaluate_tire(tire, *terrain, carrier(w.radius - 0.01, 3.0), 0.0, 0.003, 0.001, 1.3e-3);
  EXPECT_GT(t.normal_force, 0.0);
  EXPECT_EQ(t.fx, 0.0);
  EXPECT_EQ(t.fy, 0.0);
  EXPECT_EQ(t.damping, 0.0);
  EXPECT_TRUE(std::isfinite(t.zdot_x) && std::isfinite(t.zdot_y));
  EXPECT_LT(t.zdot_x, 0.0);  // relaxing
  EXPECT_NEAR(t.spin_torque, 0.0, 1e-9);  // the normal force passes through the centre
}

TEST(Tire, VehicleSlidesOverAFrictionlessRegionWithoutDecelerating) {
  // Locked wheels at 5 m/s onto ice of friction 0: no tangential force, so no deceleration; every
  // state stays finite (the LuGre rate divided by g = 0 before).
  dsl::TerrainDesc td;
  td.regions.push_back({"ice", -100, 100, -100, 100, 0.0, 1.0});
  const auto terrain = make_terrain(td);
  test::Rig rig;
  test::RigidBody body = test::reference_chassis();
  body.v_W = Vec3(5.0, 0, 0);
  const BodyIndex chassis = rig.add(body);
  VehicleElement v(test::reference_tractor(), *terrain, [&](const std::string&) { return chassis; });
  v.set_initial_speed(5.0);
  rig.attach(&v);
  rig.inputs.brake = 1.0;
  for (int i = 0; i < 1500; ++i) rig.step(1.3e-3);  // ~2 s
  for (double s : rig.x) ASSERT_TRUE(std::isfinite(s));
  EXPECT_TRUE(v.last_error().empty()) << v.last_error();
  EXPECT_NEAR(rig.bodies[1].v_W.x(), 5.0, 1e-6);
  for (int w = 0; w < v.wheel_count(); ++w) EXPECT_EQ(rig.x[static_cast<std::size_t>(v.bristle_index(w))], 0.0);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
