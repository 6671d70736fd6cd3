// No heap allocation inside a physics step: counts operator new calls while the multibody solver
// steps the vehicle element (evaluate, begin_step, end_step, gear shifts, stick/slip events).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "physics/multibody/mb_model.h"
#include "physics/multibody/mb_state.h"
#include "physics/multibody/mb_step.h"
#include "physics/vehicle/vehicle_element.h"
#include "physics/vehicle/vehicle_test_rig.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Weak, like the other areas' counters in this test program: when another definition wins the
// link, the probe below sees no count and the test skips instead of passing blindly.
__attribute__((weak)) void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((weak)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((weak)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace hudsim::physics::vehicle {
namespace {

TEST(VehicleAllocation, StepsWithoutHeapAllocation) {
  g_counting = true;
  void* volatile probe = ::operator new(16);
  ::operator delete(probe);
  g_counting = false;
  if (g_allocations.load() == 0) GTEST_SKIP() << "allocation counter not active in this program";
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
  g_allocations = 0;
  g_counting = true;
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
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(vehicle->engaged_gear(), 3);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
