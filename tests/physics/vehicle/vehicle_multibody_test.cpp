// The vehicle element on the semi-recursive multibody solver (physics/multibody): the reference
// tractor's chassis on a floating joint, tires and powertrain as one ForceElement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "../alloc_counter.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

struct MultibodyScene {
  std::unique_ptr<Terrain> terrain;
  std::shared_ptr<VehicleElement> vehicle;
  Model model;
  State state;
  Workspace ws;

  MultibodyScene(const dsl::TerrainDesc& td, double pitch, double initial_speed = 0.0) {
    terrain = make_terrain(td);
    ModelBuilder b("tractor");
    const test::RigidBody chassis = test::reference_chassis();
    const int body = b.add_body("chassis", chassis.mass, Vec3::Zero(), chassis.inertia_B);
    vehicle = std::make_shared<VehicleElement>(test::reference_tractor(), *terrain, [&](const std::string& n) {
      if (n == "chassis") return BodyIndex{body};
      throw std::invalid_argument("unknown body " + n);
    });
    vehicle->set_initial_speed(initial_speed);
    // Nose up by `pitch` about y (x uphill); Euler parameters (e0, e1, e2, e3).
    const double z0 = chassis.p_W.z();
    b.add_joint("free", JointType::kFloating, 0, {}, body, {},
                {0.0, 0.0, z0, std::cos(0.5 * pitch), 0.0, -std::sin(0.5 * pitch), 0.0},
                {initial_speed, 0, 0, 0, 0, 0});
    b.add_element(vehicle);
    model = b.build();
    state = make_state(model);
    ws = make_workspace(model);
    ws.inputs.four_wheel_drive = false;
  }
  void run(double seconds) {
    const Status st = simulate_until(model, state, ws, state.t + seconds);
    ASSERT_TRUE(st.ok()) << describe(model, st);
  }
  Vec3 position() const { return Vec3(state.q[0], state.q[1], state.q[2]); }
  double signal(const std::string& name) {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    std::vector<double> out(names.size());
    ElementContext ctx;
    ctx.bodies = ws.body;
    ctx.inputs = &ws.inputs;
    vehicle->write_signals(ctx, std::span<const double>(state.x.data(), state.x.size()), out);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].name == name) return out[i];
    ADD_FAILURE() << name;
    return NAN;
  }
};

TEST(VehicleOnMultibody, NormalForceEqualsLoadAtRest) {
  MultibodyScene s({}, 0.0);
  s.run(3.0);
  const double sum = s.signal("wheel.front_left.force_z") + s.signal("wheel.front_right.force_z") +
                     s.signal("wheel.rear_left.force_z") + s.signal("wheel.rear_right.force_z");
  EXPECT_NEAR(sum, 5000.0 * 9.81, 1e-3 * 5000.0 * 9.81);
  EXPECT_NEAR(s.signal("wheel.rear_left.force_z") + s.signal("wheel.rear_right.force_z"), 0.6 * 5000.0 * 9.81,
              0.01 * 5000.0 * 9.81);
}

TEST(VehicleOnMultibody, ParkedOnSlopeDoesNotCreep) {
  const double angle = std::atan(0.15);
  dsl::TerrainDesc t;
  t.kind = dsl::TerrainDesc::Kind::slope;
  t.slope_angle = angle;
  MultibodyScene s(t, angle);
  s.ws.inputs.parking_brake = true;
  s.run(3.0);
  const Vec3 p0 = s.position();
  s.run(60.0);
  EXPECT_LT((s.position() - p0).norm(), 1e-3);  // < 1 mm in 60 s
  s.ws.inputs.parking_brake = false;
  s.run(3.0);
  EXPECT_LT(s.position().x() - p0.x(), -1.0);  // released, it rolls down
}

TEST(VehicleOnMultibody, DrivesAtTheGearRatioSpeed) {
  MultibodyScene s({}, 0.0);
  s.ws.inputs.clutch = 1.0;
  s.ws.inputs.gear = 2;
  s.run(1.0);
  s.ws.inputs.clutch = 0.0;
  s.run(6.0);
  const double we = s.signal("engine.speed"), wr = s.signal("wheel.rear_left.speed");
  EXPECT_NEAR(wr, we / 90.0, 1e-9 * we);
  const double r_loaded = 0.8 - s.signal("wheel.rear_left.force_z") / 4.0e5;
  EXPECT_NEAR(s.state.v[0], wr * r_loaded, 0.005 * wr * r_loaded);
}

// The vehicle on a full multibody Model: a floating chassis carrying the rear wheels and two
// steering pivots on revolute joints (held by tie-rod springs) carrying the front wheels. At rest
// on flat ground the tire normal forces carry the whole weight, and the step does not allocate.
TEST(VehicleOnMultibody, FloatingChassisWithSteeredPivotsCarriesItsWeight) {
  const auto terrain = make_terrain({});
  dsl::VehicleDesc d = test::reference_tractor();
  const test::RigidBody chassis = test::reference_chassis();
  constexpr double kPivotMass = 80.0;
  ModelBuilder b("tractor");
  const int frame = b.add_body("chassis", chassis.mass, Vec3::Zero(), chassis.inertia_B);
  b.add_joint("free", JointType::kFloating, 0, {}, frame, {}, {0, 0, chassis.p_W.z(), 1, 0, 0, 0});
  int pivot[2];
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 0.825 : -0.825;  // kingpin 0.1 m inboard of the wheel centre
    const std::string name = side == 0 ? "pivot_left" : "pivot_right";
    pivot[side] = b.add_body(name, kPivotMass, Vec3::Zero(), Vec3(2.0, 2.0, 2.0).asDiagonal());
    ModelBuilder::Frame F;
    F.p = Vec3(1.5, y, -0.4);  // steering axis along the chassis z
    b.add_joint("steer_" + name, JointType::kRevolute, frame, F, pivot[side], {}, {0.0});
    // Tie rod: a stiff spring from a steering arm 0.2 m behind the kingpin to the chassis.
    b.add_spring("tie_rod_" + name, pivot[side], Vec3(-0.2, 0.0, 0.0), frame, Vec3(1.3, 0.0, -0.4), 2e6, 2e4,
                 std::abs(y));
    d.wheels[static_cast<std::size_t>(side)].body = name;
    d.wheels[static_cast<std::size_t>(side)].center = {0.0, side == 0 ? 0.1 : -0.1, 0.0};
  }
  auto vehicle = std::make_shared<VehicleElement>(d, *terrain, [&](const std::string& n) {
    if (n == "chassis") return BodyIndex{frame};
    if (n == "pivot_left") return BodyIndex{pivot[0]};
    if (n == "pivot_right") return BodyIndex{pivot[1]};
    throw std::invalid_argument("unknown body " + n);
  });
  b.add_element(vehicle);
  const Model model = b.build();
  ASSERT_EQ(model.bodies[static_cast<std::size_t>(pivot[0])].name, "pivot_left");
  ASSERT_EQ(model.bodies[static_cast<std::size_t>(pivot[1])].name, "pivot_right");
  State s = make_state(model);
  Workspace ws = make_workspace(model);
  ws.inputs.four_wheel_drive = false;
  ASSERT_TRUE(step(model, s, ws).ok());
  const long before = hudsim::test::allocation_count();
  const Status st = simulate_until(model, s, ws, 3.0);
  EXPECT_EQ(hudsim::test::allocation_count() - before, 0);
  ASSERT_TRUE(st.ok()) << describe(model, st);

  std::vector<ElementSignal> names;
  vehicle->describe_signals(names);
  std::vector<double> out(names.size());
  ElementContext ctx;
  ctx.bodies = ws.body;
  ctx.inputs = &ws.inputs;
  vehicle->write_signals(ctx, std::span<const double>(s.x.data(), s.x.size()), out);
  double sum = 0.0;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].name.ends_with(".force_z")) sum += out[i];
  const double weight = (chassis.mass + 2.0 * kPivotMass) * 9.81;
  std::printf("floating chassis + pivots: sum of tire normal forces %.2f N, m g %.2f N (%.4f %%)\n", sum, weight,
              100.0 * (sum - weight) / weight);
  EXPECT_NEAR(sum, weight, 0.01 * weight);
  // Settled: the chassis at rest, the pivots held straight by the tie rods.
  EXPECT_LT(std::abs(s.v[2]), 1e-3);
  for (const Joint& j : model.joints) {
    if (j.type == JointType::kRevolute) {
      EXPECT_LT(std::abs(s.q[static_cast<std::size_t>(j.q_start)]), 1e-3) << j.name;
    }
  }
}

}  // namespace
}  // namespace hudsim::physics::vehicle
