// The driveline (physics/vehicle/vehicle_driveline.h) on its own: the constraints of gear and
// differentials, the momentum-conserving projection, the constrained accelerations and the
// clutch's stick/slip threshold, against hand computations with the reference tractor's numbers.
#include "physics/vehicle/vehicle_driveline.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "physics/vehicle/vehicle_test_rig.h"

namespace hudsim::physics::vehicle {
namespace {

// Shafts: 0 engine, 1 clutch disc, 2 gearbox output, 3 fl, 4 fr, 5 rl, 6 rr.
struct FixedTorques final : DrivelineHost {
  ShaftVec tau;
  int jumps = 0;
  void shaft_torques(ShaftVec& t) const override { t = tau; }
  void speeds_jumped(const ShaftVec&, const ShaftVec&) override { ++jumps; }
};

struct Line {
  dsl::VehicleDesc desc = test::reference_tractor();
  Driveline d{desc, desc.engine.inertia, "vehicle"};
  ActuatorInputs in;
  FixedTorques host;
  std::array<double, 4> resistance{0, 0, 0, 0};
  Line() {
    host.tau = ShaftVec::Zero(d.shaft_count());
    in.four_wheel_drive = false;
  }
  // Engages `gear` (after the shift time) with the clutch held, wheels free.
  void engage(int gear, std::vector<double>& s) {
    d.set_wheels_resting(false);
    in.gear = gear;
    for (int i = 0; i < 400; ++i) {
      const bool changed = d.select(in, 1e-3);
      d.set_capacities(in, true, desc.engine.friction_static, resistance);
      d.begin_step_devices(changed, true, s, host);
      d.end_step_devices(host.tau, true, s, host);
    }
  }
  double J(int i) const { return d.inertia(i); }
};

TEST(Driveline, ProjectionPutsTheSpeedsOnGearAndDifferentialAndConservesTheirMomentum) {
  Line l;
  std::vector<double> s(7, 0.0);
  l.engage(2, s);  // gear 2: ratio 9, rear final drive 10; the clutch sticks again at rest
  EXPECT_EQ(l.d.engaged_gear(), 2);
  ASSERT_TRUE(l.d.locked(Driveline::kClutch));
  s = {150.0, 150.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // off the constraints; end_step projects
  l.d.end_step_devices(l.host.tau, true, s, l.host);
  EXPECT_NEAR(s[0], s[1], 1e-9);
  EXPECT_NEAR(s[1], 9.0 * s[2], 1e-9);
  EXPECT_NEAR(s[2], 10.0 * 0.5 * (s[5] + s[6]), 1e-9);
  EXPECT_NEAR(s[3], 0.0, 1e-12);  // front axle not driven (no 4WD)
  // Momentum along the rolling mode u = (90, 90, 10, 0, 0, 1, 1) is conserved by the projection:
  // J_e 150 * 90 + J_in 150 * 90 = u^T J s after.
  const double u[7] = {90, 90, 10, 0, 0, 1, 1};
  double after = 0.0, norm = 0.0;
  for (int i = 0; i < 7; ++i) after += u[i] * l.J(i) * s[static_cast<std::size_t>(i)], norm += u[i] * u[i] * l.J(i);
  EXPECT_NEAR(after, (l.J(0) + l.J(1)) * 150.0 * 90.0, 1e-9 * after);
  EXPECT_NEAR(s[5], after / norm, 1e-9);
}

TEST(Driveline, EngineTorqueAcceleratesTheRollingModeByItsReflectedInertia) {
  Line l;
  std::vector<double> s(7, 0.0);
  l.engage(2, s);
  ShaftVec tau = ShaftVec::Zero(7), damping = ShaftVec::Zero(7), sdot;
  tau(0) = 100.0;
  l.d.accelerations(tau, damping, 1.3e-3, sdot);
  // alpha_wheel = u . tau / (u^T J u) with u = (90, 90, 10, 0, 0, 1, 1).
  const double juu = 90.0 * 90.0 * (l.J(0) + l.J(1)) + 100.0 * l.J(2) + l.J(5) + l.J(6);
  EXPECT_NEAR(sdot(5), 90.0 * 100.0 / juu, 1e-12);
  EXPECT_NEAR(sdot(0), 90.0 * sdot(5), 1e-10);
  EXPECT_NEAR(sdot(3), 0.0, 1e-12);
}

TEST(Driveline, ClutchHoldsUpToItsCapacityAndSlipsAbove) {
  // Neutral, clutch locked: engine (J_e) drags the disc (J_in); a torque T on the engine needs
  // lambda = T J_in / (J_e + J_in) through the clutch. Capacity 1000 N m x (1 - pedal).
  for (double pedal : {0.949, 0.951}) {
    Line l;
    std::vector<double> s = {100.0, 100.0, 0, 0, 0, 0, 0};
    l.d.set_wheels_resting(true);
    l.host.tau(0) = 1000.0;
    const double lambda = 1000.0 * l.J(1) / (l.J(0) + l.J(1));  // 50.6 N m
    l.in.clutch = pedal;
    l.d.set_capacities(l.in, true, l.desc.engine.friction_static, l.resistance);
    l.d.end_step_devices(l.host.tau, true, s, l.host);
    const bool holds = 1000.0 * (1.0 - pedal) >= lambda;
    EXPECT_EQ(l.d.locked(Driveline::kClutch), holds) << pedal;
    // Slipping, the capacity acts against the relative speed direction the torque would create.
    ShaftVec tau = l.host.tau;
    l.d.add_slip_torques(tau);
    if (!holds) {
      EXPECT_NEAR(tau(1), 1000.0 * (1.0 - pedal), 1e-9);
    }
  }
}

TEST(Driveline, ShiftGoesThroughNeutralForTheShiftTime) {
  Line l;
  std::vector<double> s(7, 0.0);
  l.engage(1, s);
  EXPECT_EQ(l.d.engaged_gear(), 1);
  l.in.gear = 3;
  const double h = 1e-3;
  int steps = 0;
  while (l.d.engaged_gear() != 3 && steps < 1000) {
    l.d.select(l.in, h);
    if (l.d.engaged_gear() != 3) {
      EXPECT_EQ(l.d.engaged_gear(), 0);
    }
    ++steps;
  }
  EXPECT_EQ(l.d.selected_gear(), 3);
  EXPECT_NEAR(steps * h, l.desc.gearbox.shift_time, 1.5 * h);
}

}  // namespace
}  // namespace hudsim::physics::vehicle
