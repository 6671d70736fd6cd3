// No heap allocation inside a physics step: counts operator new calls while the multibody solver
// steps the vehicle element (evaluate, begin_step, end_step, gear shifts, stick/slip events).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "../alloc_counter.h"
#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"


namespace hudsim::physics::vehicle {
namespace {

TEST(VehicleAllocation, StepsWithoutHeapAllocation) {
  const auto terrain = make_terrain({});
  ModelBuilder b("tractor");
  const auto chassis = test::reference_chassis();
  const int body = b.add_body("chassis", chassis.mass, Vec3::Zero(), chassis.inertia_B);
  b.add_joint("free", JointType::kFloating, 0, {}, body, {}, {0, 0, chassis.p_W.z(), 1, 0, 0, 0});
  auto vehicle = std::make_shared<VehicleElement>(test::reference_tractor(), *terrain,
                                                  [&](const std::string&) { return BodyIndex{body}; });
  b.add_element(vehicle);
  const Model model = b.build();
  State s = make_state(model);
  Workspace ws = make_workspace(model);
  ASSERT_TRUE(step(model, s, ws).ok());
  const long before = hudsim::test::allocation_count();
  // Drive off in 2nd (clutch slip then stick), shift to 3rd, lock the diff, brake to a stop.
  ws.inputs.clutch = 1.0;
  ws.inputs.gear = 2;
  for (int i = 0; i < 3000; ++i) {
    if (i == 400) ws.inputs.clutch = 0.0;
    if (i == 500) ws.inputs.throttle = 0.8;
    if (i == 1500) ws.inputs.gear = 3;
    if (i == 1800) ws.inputs.diff_lock = true;
    if (i == 2200) ws.inputs.brake = 1.0, ws.inputs.throttle = 0.0, ws.inputs.clutch = 1.0;
    ASSERT_TRUE(step(model, s, ws).ok());
  }
  EXPECT_EQ(hudsim::test::allocation_count() - before, 0);
  EXPECT_EQ(vehicle->engaged_gear(), 3);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
