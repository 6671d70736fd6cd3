// Validation of the vehicle element (powertrain + lumped LuGre tires) on a minimal rigid chassis
// (tests/physics/vehicle/vehicle_test_rig.h) driven through the ForceElement interface.
#include "physics/vehicle/vehicle_element.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

constexpr double kH = 1.3e-3;
constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

struct Scene {
  dsl::TerrainDesc terrain_desc;
  std::unique_ptr<Terrain> terrain;
  std::unique_ptr<VehicleElement> vehicle;
  test::Rig rig;
  BodyIndex chassis;

  explicit Scene(const dsl::VehicleDesc& desc, const dsl::TerrainDesc& td = {}, test::RigidBody body = test::reference_chassis(),
                 double initial_speed = 0.0) {
    terrain_desc = td;
    terrain = make_terrain(td);
    chassis = rig.add(body);
    vehicle = std::make_unique<VehicleElement>(desc, *terrain, [&](const std::string& n) {
      if (n == "chassis") return chassis;
      throw std::invalid_argument("unknown body " + n);
    });
    vehicle->set_initial_speed(initial_speed);
    rig.attach(vehicle.get());
    rig.inputs.four_wheel_drive = false;
  }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / kH));
    for (int i = 0; i < n; ++i) rig.step(kH);
  }
  std::vector<double> signals() {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    std::vector<double> v(names.size());
    vehicle->write_signals(rig.current(), rig.x, v);
    return v;
  }
  double signal(const std::string& name) {
    std::vector<ElementSignal> names;
    vehicle->describe_signals(names);
    const auto v = signals();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].name == name) return v[i];
    ADD_FAILURE() << "no signal " << name;
    return NAN;
  }
  const test::RigidBody& body() const { return rig.bodies[static_cast<std::size_t>(chassis.value)]; }
};

dsl::TerrainDesc slope(double angle) {
  dsl::TerrainDesc t;
  t.kind = dsl::TerrainDesc::Kind::slope;
  t.slope_angle = angle;
  return t;
}

// ---- tire normal force equals the load at rest ---------------------------------------------
TEST(VehicleElement, NormalForceEqualsLoadAtRest) {
  Scene s(test::reference_tractor());
  s.run(3.0);
  const double fl = s.signal("wheel.front_left.force_z"), fr = s.signal("wheel.front_right.force_z");
  const double rl = s.signal("wheel.rear_left.force_z"), rr = s.signal("wheel.rear_right.force_z");
  const double weight = 5000.0 * kG;
  EXPECT_NEAR(fl + fr + rl + rr, weight, 1e-3 * weight);
  // Static axle loads from the moment balance: CoM 1.0 m ahead of the rear axle, wheelbase 2.5 m.
  EXPECT_NEAR(rl + rr, weight * 1.5 / 2.5, 0.01 * weight);
  EXPECT_NEAR(fl + fr, weight * 1.0 / 2.5, 0.01 * weight);
  EXPECT_NEAR(fl, fr, 1e-6 * weight);
  EXPECT_LT(s.body().v_W.norm(), 1e-4);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
