// The whole tractor assembled from content/machines/tractor.machine: its structure, and how it
// behaves against what its geometry and parameters predict (issue: the whole tractor, item 7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "machine_test_support.h"
#include "physics/multibody/mb_assembly.h"

namespace hudsim::test {
namespace {

using physics::ActuatorInputs;
using physics::Machine;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.81;

std::unique_ptr<Machine> tractor(const dsl::WorldDesc& w = slope_world(0, 0)) {
  return physics::assemble_machine(load_machine_file("tractor.machine"), w);
}

ActuatorInputs parked() {
  ActuatorInputs in;
  in.parking_brake = true;
  in.four_wheel_drive = true;
  return in;
}

double normal_load_sum(const Machine& m) {
  double f = 0.0;
  for (const char* w : {"front_left", "front_right", "rear_left", "rear_right"})
    f += signal(m, std::string("vehicle.wheel.") + w + ".force_z");
  return f;
}

TEST(Tractor, HasThePapersStructure) {
  auto m = tractor();
  const physics::Model& model = m->model;
  EXPECT_EQ(model.body_count() - 1, 13);
  int floating = 0;
  for (const auto& j : model.joints) floating += j.type == physics::JointType::kFloating;
  EXPECT_EQ(floating, 1);
  EXPECT_EQ(static_cast<int>(model.joints.size()) - floating + static_cast<int>(model.cuts.size()), 15);
  EXPECT_EQ(model.cuts.size(), 3u);
  EXPECT_EQ(model.constraint_count(), 15);  // three revolute cuts, 5 equations each (the paper's 15)
  physics::Workspace ws = physics::make_workspace(model);
  EXPECT_EQ(model.nv - physics::constraint_rank(model, m->state, ws), 9);
  EXPECT_EQ(m->hydraulics->model().cylinder.size(), 4u);
  EXPECT_EQ(m->vehicle->wheel_count(), 4);
}

// Settles on flat ground within 2 s: at rest, and the tires carry the whole weight.
TEST(Tractor, SettlesOnFlatGroundWithWheelLoadsSummingToWeight) {
  auto m = tractor();
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 2.0)));
  const double mg = m->model.total_mass() * kG;
  EXPECT_NEAR(normal_load_sum(*m), mg, 0.01 * mg);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m->state.v[static_cast<std::size_t>(i)], 0.0, 2e-3) << i;
}

}  // namespace
}  // namespace hudsim::test
