// The sand field with the tractor in the sand yard (physics/sand/sand_element.h): digging,
// carrying and dumping, the mass balance, the sensors, determinism, no allocation.
#include "../alloc_counter.h"
#include "sand_support.h"

namespace hudsim::test {
namespace {

TEST(SandTractor, DigsAScoopAndHoldsIt) {
  auto m = tractor_in_yard();
  ASSERT_TRUE(m->sand);
  print_sand(*m, "start");
  DigScript s;
  ASSERT_TRUE(dig(*m, s));
  const auto t = m->sand->totals();
  EXPECT_GT(t.kg(t.in_bucket), 100.0);
  EXPECT_TRUE(m->sand->recount().balanced());
}

TEST(SandTractor, DigsCarriesAndDumpsInTheDumpZone) {
  auto m = tractor_in_yard();
  ASSERT_TRUE(calibration_lift(*m));
  print_sand(*m, "calibrated");
  ASSERT_TRUE(dig(*m, DigScript{}));
  const double loaded = m->sand->totals().kg(m->sand->totals().in_bucket);
  ASSERT_TRUE(carry_to_dump(*m));
  const auto before = m->sand->totals();
  ASSERT_TRUE(dump(*m));
  const auto after = m->sand->totals();
  std::printf("loaded %.1f kg, at the dump %.1f kg, moved %.1f kg, spilled %.1f kg\n", loaded, before.kg(before.in_bucket),
              after.kg(after.moved), after.kg(after.spilled));
  // Dumping empties the bucket; what left it is delivered, spilled or still in the air, exactly.
  EXPECT_LT(after.kg(after.in_bucket), 0.05 * before.kg(before.in_bucket));
  const physics::sand::Quanta left = before.in_bucket - after.in_bucket;
  EXPECT_EQ(after.moved - before.moved, left - (after.spilled - before.spilled) - (after.in_particles - before.in_particles) -
                                            (after.in_field - before.in_field));
  EXPECT_EQ(after.in_field, before.in_field);  // the dump touched no pile
  EXPECT_GT(after.kg(after.moved), 0.6 * loaded);
  const auto full = m->sand->recount();
  EXPECT_TRUE(full.balanced());
  EXPECT_EQ(full.initial, after.initial);
  std::printf("balance: initial %lld = field %lld + bucket %lld + particles %lld + moved %lld + spilled %lld g\n",
              (long long)full.initial, (long long)full.in_field, (long long)full.in_bucket, (long long)full.in_particles,
              (long long)full.moved, (long long)full.spilled);
}

// Scooping at different depths fills 100-600 kg (the paper's range); the load stays in the
// bucket while it is lifted and the tractor backs off.
TEST(SandTractor, ScoopsAtDifferentDepthsHoldTheirLoadWhileDriven) {
  double previous = 0.0;
  for (const double depth : {0.6, 0.75, 0.9}) {
    auto m = tractor_in_yard();
    DigScript s;
    s.depth = depth;
    ASSERT_TRUE(dig(*m, s));
    const double held = m->sand->totals().kg(m->sand->totals().in_bucket);
    physics::ActuatorInputs in;
    in.four_wheel_drive = true;
    in.throttle = 0.6;
    in.gear = -1;
    ASSERT_TRUE(run_until(*m, in, 5.0));
    const double kept = m->sand->totals().kg(m->sand->totals().in_bucket);
    std::printf("depth %.2f m: held %.1f kg, after backing off 5 s %.1f kg\n", depth, held, kept);
    EXPECT_GE(held, 100.0);
    EXPECT_LE(held, 650.0);
    EXPECT_GT(held, previous);
    EXPECT_GE(kept, 0.9 * held);
    previous = held;
  }
}

// Driven 1.2 m into the default pile and curled back, the bucket fills and heaps: it holds its
// rated heaped volume (SAE J742, 0.65 m^3 in tractor.machine) times the bulk density within 10 %.
TEST(SandTractor, AHeapedBucketHoldsItsRatedVolume) {
  auto m = tractor_in_yard();
  DigScript s;
  s.depth = 1.2;
  ASSERT_TRUE(dig(*m, s));
  const double rated = 0.65 * 1600.0;
  const double held = m->sand->totals().kg(m->sand->totals().in_bucket);
  std::printf("heaped: %.1f kg held, rated %.1f kg (%+.1f %%)\n", held, rated, 100 * (held - rated) / rated);
  EXPECT_NEAR(held, rated, 0.10 * rated);
}

// The loader scale (physics/sand/sand_scale.h) weighs while lifting: zeroed by the empty lift
// through its weighing window, it weighs the dig's lift out of the pile through the same window and
// shows that weighing, latched, at rest and while driving. Issue 14's targets: within 2 % of the true
// payload at rest, 5 % while driving.
TEST(SandTractor, ThePressureEstimateFollowsTheTruePayload) {
  using physics::sand::ScaleStatus;
  auto m = tractor_in_yard();
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kAwaitingZero);
  ASSERT_TRUE(calibration_lift(*m));
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kZeroed);
  EXPECT_EQ(m->sand->scale().estimate, 0.0);  // nothing weighed yet
  ASSERT_TRUE(dig(*m, DigScript{}));
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kFresh);
  EXPECT_EQ(m->sand->scale().weighings, 1);
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.brake = 1.0;
  in.throttle = 1.0;
  ASSERT_TRUE(run_until(*m, in, 3.0));
  const double truth = m->sand->totals().kg(m->sand->totals().in_bucket);
  const double at_rest = m->sand->scale().estimate;
  std::printf("at rest: estimate %.1f kg, true %.1f kg (%+.2f %%)\n", at_rest, truth, 100 * (at_rest - truth) / truth);
  EXPECT_NEAR(at_rest, truth, 0.02 * truth);
  in.brake = 0.0;
  in.throttle = 0.5;
  in.gear = -1;
  ASSERT_TRUE(run_until(*m, in, 1.5));  // moving off
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    ASSERT_TRUE(run_until(*m, in, 0.1));
    const double t = m->sand->totals().kg(m->sand->totals().in_bucket);
    worst = std::max(worst, std::abs(m->sand->scale().estimate - t) / t);
  }
  std::printf("driving: worst estimate error %.2f %%\n", 100 * worst);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(m->sand->scale().weighings, 1);  // driving with the boom held is no lift
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kFresh);
}

// The scale's procedure (physics/sand/sand_scale.h): a lift that stops inside the weighing window is
// no weighing; a full lift of the empty bucket through it, after the calibration lift, weighs
// nothing (the repeatability of the empty lift: the friction and the empty loader cancel).
TEST(SandTractor, TheScaleWeighsOnlyCompleteLiftsThroughItsWindow) {
  using physics::sand::ScaleStatus;
  auto m = tractor_in_yard();
  ASSERT_TRUE(calibration_lift(*m));
  ASSERT_EQ(m->sand->scale().status(), ScaleStatus::kZeroed);
  const auto& s = m->sand->scale_model();
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.parking_brake = true;
  in.throttle = 1.0;
  in.loader_lift = -1.0;
  ASSERT_TRUE(run_until(*m, in, 2.5));  // lowered, below the window
  in.loader_lift = 1.0;
  const double mid = 0.5 * (s.window_lo + s.window_hi);
  ASSERT_TRUE(run_until(*m, in, 5.0, [&](const physics::Machine& mm) { return joint_q(mm, "boom") > mid; }));
  in.loader_lift = 0.0;
  ASSERT_TRUE(run_until(*m, in, 1.0));  // stopped inside the window
  EXPECT_GT(joint_q(*m, "boom"), s.window_lo);
  EXPECT_LT(joint_q(*m, "boom"), s.window_hi);
  EXPECT_EQ(m->sand->scale().weighings, 0);
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kZeroed);
  in.loader_lift = -1.0;
  ASSERT_TRUE(run_until(*m, in, 2.5));
  in.loader_lift = 1.0;
  ASSERT_TRUE(run_until(*m, in, 5.0, [&](const physics::Machine& mm) { return joint_q(mm, "boom") > s.window_hi + 0.05; }));
  ASSERT_EQ(m->sand->scale().weighings, 1);
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kFresh);
  const double empty = m->sand->scale().estimate;
  std::printf("the empty bucket lifted again weighs %+.1f kg\n", empty);
  EXPECT_NEAR(empty, 0.0, 10.0);  // 1 % of the heaped bucket's 1,040 kg
  in.loader_lift = -1.0;
  ASSERT_TRUE(run_until(*m, in, 2.5));  // down again: the weighing is held, no longer fresh
  EXPECT_EQ(m->sand->scale().status(), ScaleStatus::kHeld);
  EXPECT_EQ(m->sand->scale().estimate, empty);
}

// The same content and inputs give the same sand, bit for bit.
TEST(SandTractor, TheSameDigTwiceGivesTheSameState) {
  auto a = tractor_in_yard(), b = tractor_in_yard();
  DigScript s;
  s.depth = 0.8;
  ASSERT_TRUE(dig(*a, s));
  ASSERT_TRUE(dig(*b, s));
  EXPECT_GT(a->sand->particles().size(), 0u);
  EXPECT_EQ(a->sand->state_hash(), b->sand->state_hash());
  EXPECT_EQ(a->state.q, b->state.q);
  EXPECT_EQ(a->state.v, b->state.v);
}

// Digging, with particles spawning, sleeping and merging, allocates nothing after warm-up.
TEST(SandTractor, DiggingStepsWithoutAllocation) {
  auto m = tractor_in_yard();
  physics::ActuatorInputs in;
  in.four_wheel_drive = true;
  in.throttle = 1.0;
  in.loader_lift = -1.0;
  in.parking_brake = true;
  ASSERT_TRUE(run_until(*m, in, 2.5));
  in.parking_brake = false, in.loader_lift = -0.3, in.gear = 1, in.throttle = 0.7;
  ASSERT_TRUE(run_until(*m, in, 20.0, [](const physics::Machine& mm) { return bucket_edge(mm).x() > 9.6; }));
  physics::set_driver_controls(*m, in);
  const long before = allocation_count();
  bool ok = true;
  for (int i = 0; i < 500; ++i) ok = physics::step_machine(*m).ok() && ok;
  const long after = allocation_count();
  EXPECT_TRUE(ok);
  EXPECT_GT(m->sand->particles().size(), 0u);
  EXPECT_EQ(after - before, 0);
}

}  // namespace
}  // namespace hudsim::test
