// The whole tractor assembled from content/machines/tractor.machine: its structure, and how it
// behaves against what its geometry and parameters predict (issue: the whole tractor, item 7).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../alloc_counter.h"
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

double heading_of(const Machine& m) {
  const Eigen::Vector3d x = chassis_pose(m).R.col(0);
  return std::atan2(x.y(), x.x());
}
double roll_of(const Machine& m) {  // the frame's roll: its y axis against the horizontal
  const Eigen::Matrix3d R = chassis_pose(m).R;
  return std::asin(std::clamp(R(2, 1), -1.0, 1.0));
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
  std::printf("settled: wheel loads %.1f N, m g %.1f N\n", normal_load_sum(*m), mg);
  EXPECT_NEAR(normal_load_sum(*m), mg, 0.01 * mg);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m->state.v[static_cast<std::size_t>(i)], 0.0, 2e-3) << i;
}

// The world's start: the tractor is turned to the start heading, moved over the start point and set
// on the slope there. Facing uphill on a 15 degree slope it stands pitched 15 degrees nose up with no
// roll, its rear axle centre 0.77 m from the plane along its normal, and, parked, it settles with
// the tires carrying m g cos(15 deg) normal to the plane, where it was put.
TEST(Tractor, StartsAtTheWorldsStartPointAndHeadingOnTheTerrain) {
  const double angle = 15 * kDeg;
  dsl::WorldDesc w = slope_world(angle, std::numbers::pi / 2);
  w.start.x = 3.0, w.start.y = -2.0, w.start.heading = std::numbers::pi / 2;
  auto m = physics::assemble_machine(load_machine_file("tractor.machine"), w);
  const ChassisPose c = chassis_pose(*m);
  EXPECT_NEAR(heading_of(*m), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::asin(c.R(2, 0)), angle, 1e-12);  // the nose (x axis) rises by the slope
  EXPECT_NEAR(roll_of(*m), 0.0, 1e-12);
  const Eigen::Vector3d n(0.0, -std::sin(angle), std::cos(angle));
  const Eigen::Vector3d on_plane(3.0, -2.0, std::tan(angle) * -2.0);
  EXPECT_NEAR((c.p - on_plane).dot(n), 0.77, 1e-12);
  EXPECT_NEAR((c.p - on_plane - 0.77 * n).norm(), 0.0, 1e-12);
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 3.0)));
  const double mg = m->model.total_mass() * kG;
  std::printf("started on 15 deg facing uphill: wheel loads %.1f N, m g cos %.1f N, moved %.3g m\n",
              normal_load_sum(*m), mg * std::cos(angle), (chassis_pose(*m).p - c.p).norm());
  EXPECT_NEAR(normal_load_sum(*m), mg * std::cos(angle), 0.02 * mg);
  EXPECT_LT((chassis_pose(*m).p - c.p).norm(), 0.05);
  EXPECT_NEAR(roll_of(*m), 0.0, 0.5 * kDeg);
}



// First gear at full throttle: the ground speed the engine speed, the gear and axle ratios and the
// rear tires' loaded radius (the rear axle's height above the ground) predict.
TEST(Tractor, FirstGearFullThrottleReachesThePredictedSpeed) {
  auto m = tractor();
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 1.0)));
  ActuatorInputs in;
  in.gear = 1;
  in.throttle = 1.0;
  in.four_wheel_drive = true;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 6.0)));
  const double omega_e = signal(*m, "vehicle.engine.speed");
  const double r_loaded = chassis_pose(*m).p.z();  // flat ground at z = 0
  const double predicted = omega_e / (15.0 * 10.0) * r_loaded;
  const Eigen::Vector3d v(m->state.v[0], m->state.v[1], m->state.v[2]);  // frame origin = rear axle centre
  EXPECT_GT(omega_e, 2000 * 2 * std::numbers::pi / 60);  // governed near the top of the map
  std::printf("first gear, full throttle: %.4f m/s, predicted %.4f m/s (engine %.1f rpm, loaded radius %.4f m)\n",
              v.norm(), predicted, omega_e * 30 / std::numbers::pi, r_loaded);
  EXPECT_NEAR(v.norm(), predicted, 0.05 * predicted) << "omega_e " << omega_e << " r " << r_loaded;
}

// Full left lock at walking pace in two-wheel drive (as turning circles are specified: in 4WD the
// front axle's fixed ratio fights the longer path of the front wheels): the rear axle's centre
// turns on the circle the steering geometry
// gives, R = L / tan(delta_inner) + k / 2 (Ackermann: the turn centre on the rear axle's line),
// with the left pivot's actual angle delta_inner, wheelbase L = 2.5 m, kingpin track k = 1.5 m.
TEST(Tractor, FullLockTurningCircleMatchesTheSteeringGeometry) {
  auto m = tractor();
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 1.0)));
  ActuatorInputs in;
  in.gear = 1;
  in.throttle = 0.4;
  in.steering = -1.0;
  in.four_wheel_drive = false;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 4.0)));  // the servo reaches its lock in 1.7 s
  // Least-squares circle (Kasa) through the path of the rear axle's centre over 10 s.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(run(*m, in, steps_for(*m, 0.1)));
    const Eigen::Vector3d p = chassis_pose(*m).p;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b += row * (p.x() * p.x() + p.y() * p.y());
  }
  const Eigen::Vector3d c = A.ldlt().solve(b);
  const double R = std::sqrt(c[2] + c[0] * c[0] / 4 + c[1] * c[1] / 4);
  const double delta = m->state.q[static_cast<std::size_t>(m->model.joints[m->model.find_joint("steer_left")].q_start)];
  EXPECT_NEAR(delta, 50 * kDeg, 1 * kDeg);
  const double predicted = 2.5 / std::tan(delta) + 0.75;
  std::printf("turning circle of the rear axle's centre: %.3f m, predicted %.3f m (inner lock %.2f deg)\n", R, predicted,
              delta / kDeg);
  EXPECT_NEAR(R, predicted, 0.10 * predicted) << "delta " << delta / kDeg << " deg";
}

double boom_angle(const Machine& m) { return m.state.q[static_cast<std::size_t>(m.model.joints[m.model.find_joint("boom")].q_start)]; }
double bucket_angle(const Machine& m) {
  return m.state.q[static_cast<std::size_t>(m.model.joints[m.model.find_joint("bucket_pin")].q_start)];
}

// Lowers the bucket to the ground, then lifts it at full throttle in neutral: from the ground to the
// end of the lift cylinders' stroke in 3-8 s (shared/reference/tractor.md: 4-6 s), against the end
// stop the pump line reaches the relief valve's pressure (190 bar cracking, 200 bar full flow).
TEST(Tractor, LiftsTheEmptyBucketToFullHeightAndReachesReliefAtTheStop) {
  auto m = tractor();
  ActuatorInputs in = parked();
  in.throttle = 1.0;
  in.loader_lift = -1.0;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 3.0)));
  const double low = boom_angle(*m);
  EXPECT_LT(low, 2 * kDeg);  // resting on the ground (boom at 0 deg with the bucket's floor on it)
  in.loader_lift = 1.0;
  double t = 0.0, top_time = -1.0;
  const int lift_left = m->find_signal("hydraulics.lift_left.stroke");
  ASSERT_GE(lift_left, 0);
  while (t < 10.0) {
    ASSERT_TRUE(run(*m, in, steps_for(*m, 0.05)));
    t += 0.05;
    if (top_time < 0 && m->signal_values[static_cast<std::size_t>(lift_left)] > 0.99 * 0.65) top_time = t;
  }
  std::printf("lift from the ground to the end of the stroke: %.2f s; pump line at the stop %.1f bar\n", top_time,
              signal(*m, "hydraulics.pump_line.pressure") / 1e5);
  EXPECT_GE(top_time, 3.0);
  EXPECT_LE(top_time, 8.0);
  EXPECT_GT(boom_angle(*m), 70 * kDeg);
  const double p_pump = signal(*m, "hydraulics.pump_line.pressure");
  EXPECT_GE(p_pump, 190e5);
  EXPECT_LE(p_pump, 205e5);
}

// The tilt cylinders take the bucket over its whole range: curled 50 deg back, dumped 55 deg.
TEST(Tractor, TiltsTheBucketOverItsFullRange) {
  auto m = tractor();
  ActuatorInputs in = parked();
  in.throttle = 1.0;
  in.loader_tilt = 1.0;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 5.0)));
  const double curled = bucket_angle(*m);
  in.loader_tilt = -1.0;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 5.0)));
  const double dumped = bucket_angle(*m);
  EXPECT_NEAR(curled, 50 * kDeg, 3 * kDeg);
  EXPECT_NEAR(dumped, -55 * kDeg, 3 * kDeg);
}

// Parked on a 15 % slope facing uphill: the parking brake and the tires' stiction hold it; it creeps
// less than 1 cm in 60 s.
TEST(Tractor, ParkedOnAFifteenPercentSlopeCreepsLessThanOneCentimetre) {
  const double angle = std::atan(0.15);
  auto m = physics::assemble_machine(load_machine_file("tractor.machine"), slope_world(angle, 0.0));
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 3.0)));
  const Eigen::Vector3d p0 = chassis_pose(*m).p;
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 60.0)));
  std::printf("parked on 15 %%: crept %.3g m in 60 s\n", (chassis_pose(*m).p - p0).norm());
  EXPECT_LT((chassis_pose(*m).p - p0).norm(), 0.01);
}

// A 600 kg load in the bucket on a side slope: with the bucket low the tractor stands (roll below
// 20 deg); raised high, the load drives the roll past 20 deg (a rollover, the scenario's breakdown).
TEST(Tractor, ALoadRaisedHighOnASideSlopeRollsItPastTwentyDegrees) {
  dsl::MachineDesc d = load_machine_file("tractor.machine");
  for (auto& b : d.mechanism.bodies)
    if (b.name == "bucket") {  // 600 kg of sand at (0.4, 0, -0.3) m: the bucket's new mass and centre
      const double m0 = b.mass, m1 = 600.0;
      for (int i = 0; i < 3; ++i) b.com[static_cast<std::size_t>(i)] = (m0 * b.com[static_cast<std::size_t>(i)] +
                                                                       m1 * (i == 0 ? 0.4 : i == 2 ? -0.3 : 0.0)) / (m0 + m1);
      b.mass = m0 + m1;
    }
  const double angle = 18.5 * kDeg;
  auto m = physics::assemble_machine(d, slope_world(angle, std::numbers::pi / 2));
  ActuatorInputs in = parked();
  in.throttle = 1.0;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 2.0)));
  const double roll_low = std::abs(roll_of(*m));
  EXPECT_LT(roll_low, 20 * kDeg) << roll_low / kDeg;
  in.loader_lift = 1.0;
  double worst = 0.0;
  for (int k = 0; k < 100 && worst < 20 * kDeg; ++k) {
    if (!run(*m, in, steps_for(*m, 0.1))) break;
    worst = std::max(worst, std::abs(roll_of(*m)));
  }
  std::printf("600 kg on a %.1f deg side slope: roll %.2f deg with the bucket low, %.2f deg raised\n", angle / kDeg,
              roll_low / kDeg, worst / kDeg);
  EXPECT_GT(worst, 20 * kDeg) << "bucket low: " << roll_low / kDeg << " deg";
}

// Fuel: over 20 s at a steady engine state the tank loses what the brake-specific fuel map gives,
// rate = bsfc(omega, T) T omega with T = u T_full(omega) (interpolated here, bilinearly, from the
// machine file's tables, independently of the element).
double lerp_table(const std::vector<double>& x, const std::vector<double>& y, double a) {
  if (a <= x.front()) return y.front();
  if (a >= x.back()) return y.back();
  std::size_t i = 0;
  while (a > x[i + 1]) ++i;
  const double w = (a - x[i]) / (x[i + 1] - x[i]);
  return (1 - w) * y[i] + w * y[i + 1];
}
TEST(Tractor, FuelFallsAtTheMapsRate) {
  const dsl::MachineDesc d = load_machine_file("tractor.machine");
  auto m = physics::assemble_machine(d, slope_world(0, 0));
  ActuatorInputs in = parked();
  in.throttle = 0.5;
  ASSERT_TRUE(run(*m, in, steps_for(*m, 5.0)));
  const double level0 = signal(*m, "vehicle.fuel.level");
  double expected = 0.0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(run(*m, in, steps_for(*m, 0.1)));
    const double w = signal(*m, "vehicle.engine.speed"), u = signal(*m, "vehicle.engine.fuel_command");
    const auto& fl = d.vehicle.engine.full_load_torque;
    const double T = u * lerp_table(fl.x, fl.y, w);
    const auto& b = d.vehicle.fuel.bsfc;
    std::vector<double> at_speed;  // bsfc(w, .) along the torque axis
    for (std::size_t j = 0; j < b.y.size(); ++j) {
      std::vector<double> col;
      for (std::size_t i = 0; i < b.x.size(); ++i) col.push_back(b.v[i * b.y.size() + j]);
      at_speed.push_back(lerp_table(b.x, col, w));
    }
    expected += lerp_table(b.y, at_speed, T) * T * w * 0.1;  // kg over 0.1 s
  }
  const double used = (level0 - signal(*m, "vehicle.fuel.level")) * d.vehicle.fuel.tank_capacity * d.vehicle.fuel.density;
  EXPECT_GT(used, 0.0);
  std::printf("fuel over 20 s: %.5f kg used, %.5f kg by the map\n", used, expected);
  EXPECT_NEAR(used, expected, 0.02 * expected);
}


// A second, smaller machine from content alone (other loader geometry, other tires) assembles with
// the same code, stands in the same world and drives: nothing in C++ names the tractor.
TEST(Tractor, TheCompactTractorRunsInTheSameWorldWithoutCodeChanges) {
  const dsl::WorldDesc yard = load_world_file("sand_yard.world");
  auto big = physics::assemble_machine(load_machine_file("tractor.machine"), yard);
  auto small = physics::assemble_machine(load_machine_file("compact_tractor.machine"), yard);
  for (const Machine* m : {big.get(), small.get()}) {
    EXPECT_EQ(m->model.body_count() - 1, 13);
    EXPECT_EQ(m->model.cuts.size(), 3u);
    physics::Workspace ws = physics::make_workspace(m->model);
    EXPECT_EQ(m->model.nv - physics::constraint_rank(m->model, m->state, ws), 9);
    ASSERT_EQ(m->visuals.size(), 13u);  // one mesh per body, read through assimp
    for (const auto& v : m->visuals) EXPECT_GT(v.mesh->triangles.size(), 10u);
  }
  EXPECT_LT(small->model.total_mass(), 0.7 * big->model.total_mass());
  ASSERT_TRUE(run(*small, parked(), steps_for(*small, 2.0)));
  const double mg = small->model.total_mass() * kG;
  EXPECT_NEAR(normal_load_sum(*small), mg, 0.01 * mg);
  ActuatorInputs in;
  in.gear = 2, in.throttle = 0.8, in.loader_lift = 1.0, in.four_wheel_drive = true;
  ASSERT_TRUE(run(*small, in, steps_for(*small, 4.0)));
  EXPECT_GT(chassis_pose(*small).p.x(), 2.0);   // drove off
  EXPECT_GT(boom_angle(*small), 30 * kDeg);     // lifted
}


// One step of the whole machine allocates nothing (after the first steps have sized the buffers).
TEST(Tractor, StepsWithoutAllocation) {
  auto m = tractor();
  ActuatorInputs in;
  in.gear = 1, in.throttle = 0.8, in.steering = -0.5, in.loader_lift = 0.5, in.loader_tilt = -0.5;
  in.four_wheel_drive = true;
  ASSERT_TRUE(run(*m, in, 100));
  physics::set_driver_controls(*m, in);
  const long before = allocation_count();
  bool ok = true;
  for (int i = 0; i < 500; ++i) ok = physics::step_machine(*m).ok() && ok;
  const long after = allocation_count();
  EXPECT_TRUE(ok);
  EXPECT_EQ(after - before, 0);
}


// At rest on a side slope the cabin inclinometer (an accelerometer: at rest it feels gravity only)
// reads the slope: within 0.5 deg of the slope itself (the tires' compliance adds a little roll) and
// within 0.15 deg of the cabin's true roll (the sensor's noise, quantisation and filter).
TEST(Tractor, AtRestOnASideSlopeTheInclinometerReadsTheSlope) {
  const double angle = 8 * kDeg;
  auto m = physics::assemble_machine(load_machine_file("tractor.machine"),
                                     slope_world(angle, std::numbers::pi / 2));
  ASSERT_TRUE(run(*m, parked(), steps_for(*m, 4.0)));
  const int i = m->sensors->index("cabin.roll");
  ASSERT_GE(i, 0);
  const double reading = m->sensors->value(static_cast<std::size_t>(i));
  std::printf("side slope %.2f deg: inclinometer %.3f deg, cabin roll %.3f deg\n", angle / kDeg, reading / kDeg,
              roll_of(*m) / kDeg);
  EXPECT_NEAR(std::abs(reading), angle, 0.5 * kDeg);
  EXPECT_NEAR(std::abs(reading), std::abs(roll_of(*m)), 0.15 * kDeg);
}

// The same content and the same inputs give a bit-identical state.
TEST(Tractor, TheSameRunTwiceGivesTheSameState) {
  auto drive = [] {
    auto m = tractor();
    ActuatorInputs in;
    in.gear = 1, in.throttle = 0.8, in.steering = -0.5, in.loader_lift = 0.6, in.four_wheel_drive = true;
    run(*m, in, steps_for(*m, 3.0));
    return m;
  };
  auto a = drive(), b = drive();
  EXPECT_EQ(a->state.q, b->state.q);
  EXPECT_EQ(a->state.v, b->state.v);
  EXPECT_EQ(a->state.x, b->state.x);
}

}  // namespace
}  // namespace hudsim::test
