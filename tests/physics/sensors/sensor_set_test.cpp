// The virtual sensors: each processing stage against its closed form (low-pass step response,
// quantisation, exact delay, sample-and-hold at the rate, noise statistics and seeds), each
// measurement on hand-built kinematics (inclinometer on a slope and in a steady turn, distance,
// encoder and horizon angles, position, heading across +-180 deg, joint, placeholder), the
// resolution errors, and no allocation in sample().
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "physics/sensors/sensor_set.h"
#include "tests/physics/alloc_counter.h"

namespace hudsim::physics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Mat3 rot(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// Kinematics of a body from its centre-of-mass position, rotation, velocity and angular velocity.
BodyKinematics kin(const Vec3& p_WBcm, const Mat3& R_WB, const Vec3& v_WBcm = Vec3::Zero(),
                   const Vec3& w_WB = Vec3::Zero()) {
  BodyKinematics k;
  k.p_WBcm = p_WBcm;
  k.R_WB = R_WB;
  k.w_WB = w_WB;
  k.v_WO = v_WBcm - w_WB.cross(p_WBcm);  // the body point at the world origin
  return k;
}

dsl::SensorDesc sensor(std::string name, dsl::MeasureKind kind) {
  dsl::SensorDesc d;
  d.name = std::move(name);
  d.measure.kind = kind;
  d.file = "test.machine";
  d.line = 3;
  d.column = 5;
  d.lo = -1e9;
  d.hi = 1e9;
  return d;
}
dsl::SensorDesc signal_sensor(std::string name, std::string source = "s") {
  dsl::SensorDesc d = sensor(std::move(name), dsl::MeasureKind::kSignal);
  d.measure.sources = {std::move(source)};
  return d;
}

// A small world: named bodies (ground = 0), element signals s, r0, r1, r2 and a coordinate "lift".
struct Rig {
  std::vector<std::string> body_names{"ground", "frame", "cabin", "bucket"};
  std::vector<Vec3> com{Vec3::Zero(), Vec3(0.1, 0, 0.2), Vec3(0, 0, 0.5), Vec3(0.3, 0, 0)};
  std::vector<std::string> signal_names{"s", "w_left", "w_right", "r_left", "r_right"};
  std::vector<std::string> signal_units{"1", "rad/s", "rad/s", "m", "m"};
  std::vector<BodyKinematics> bodies = std::vector<BodyKinematics>(4);
  std::vector<double> q{0.0, 0.25};
  std::vector<double> signals = std::vector<double>(5, 0.0);
  double h = 1e-3;
  double t = 0.0;

  SensorResolver resolver() {
    SensorResolver r;
    r.body = [this](std::string_view n) {
      for (std::size_t i = 0; i < body_names.size(); ++i)
        if (body_names[i] == n) return BodyIndex{static_cast<std::int32_t>(i)};
      return BodyIndex{};
    };
    r.com_offset = [this](BodyIndex b) { return com[static_cast<std::size_t>(b.value)]; };
    r.element_signal = [this](std::string_view n) {
      for (std::size_t i = 0; i < signal_names.size(); ++i)
        if (signal_names[i] == n) return static_cast<int>(i);
      return -1;
    };
    r.joint_coordinate = [](std::string_view n) { return n == "lift" ? 1 : n == "pivot" ? 0 : -1; };
    r.element_signal_unit = [this](int i) { return signal_units[static_cast<std::size_t>(i)]; };
    return r;
  }
  SensorInputs inputs() const {
    SensorInputs in;
    in.t = t;
    in.h = h;
    in.bodies = bodies;
    in.q = q;
    in.v = q;
    in.element_signals = signals;
    return in;
  }
  SensorSet make(std::vector<dsl::SensorDesc> list, std::uint64_t run_seed = 0, std::uint64_t catalogue_seed = 1) {
    dsl::SensorCatalogue c;
    c.seed = catalogue_seed;
    c.sensors = std::move(list);
    return SensorSet(c, resolver(), h, run_seed);
  }
};

// ------------------------------------------------------------------ processing stages
TEST(SensorProcessing, LowPassStepResponseIsOneMinusExp) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.filter = 0.05;
  SensorSet set = rig.make({d});
  set.reset(rig.inputs());
  EXPECT_EQ(set.value(0), 0.0);
  rig.signals[0] = 1.0;  // a unit step right after t = 0
  double worst = 0.0;
  for (int n = 1; n <= 300; ++n) {
    rig.t = n * rig.h;
    set.sample(rig.inputs());
    worst = std::max(worst, std::abs(set.value(0) - (1.0 - std::exp(-rig.t / 0.05))));
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(SensorProcessing, QuantisationRoundsToTheNearestStep) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.quantum = 0.1;
  SensorSet set = rig.make({d});
  set.reset(rig.inputs());
  const double in[] = {0.04, 0.06, 0.26, -0.26, 1.449, 1.451, 0.0};
  const double out[] = {0.0, 0.1, 0.3, -0.3, 1.4, 1.5, 0.0};
  for (int k = 0; k < 7; ++k) {
    rig.signals[0] = in[k];
    set.sample(rig.inputs());
    EXPECT_NEAR(set.value(0), out[k], 1e-15) << in[k];
  }
}

TEST(SensorProcessing, LatencyIsAnExactDelayInSteps) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.latency = 0.010;  // 10 steps of 1 ms
  SensorSet set = rig.make({d});
  rig.signals[0] = -5.0;  // the first reading: the delay line starts full of it
  set.reset(rig.inputs());
  EXPECT_EQ(set.delay_steps(0), 10);
  EXPECT_EQ(set.value(0), -5.0);
  for (int n = 1; n <= 50; ++n) {
    rig.t = n * rig.h;
    rig.signals[0] = n;  // a ramp: the reading at step n is n - 10
    set.sample(rig.inputs());
    EXPECT_EQ(set.value(0), n <= 10 ? -5.0 : n - 10.0) << n;
  }
}

TEST(SensorProcessing, SampleAndHoldAtTheRate) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.rate = 100.0;  // every 10 steps of 1 ms
  SensorSet set = rig.make({d});
  set.reset(rig.inputs());
  for (int n = 1; n <= 100; ++n) {
    rig.t = n * rig.h;
    rig.signals[0] = n;
    set.sample(rig.inputs());
    EXPECT_EQ(set.value(0), 10.0 * (n / 10)) << n;
  }
  // A rate that does not divide the step: 100 Hz at h = 1.3 ms gives 100 samples a second, none late by h.
  Rig odd;
  odd.h = 1.3e-3;
  SensorSet set2 = odd.make({d});
  set2.reset(odd.inputs());
  int samples = 0;
  double last = 0.0;
  for (int n = 1; n * odd.h <= 1.0 + 1e-12; ++n) {
    odd.t = n * odd.h;
    odd.signals[0] = n;
    set2.sample(odd.inputs());
    if (set2.value(0) != last) {
      ++samples;
      const double k = std::round(odd.t / 0.01);  // the sample instant this step stands for
      EXPECT_LE(std::abs(odd.t - k * 0.01), 0.5 * odd.h + 1e-12) << n;
      last = set2.value(0);
    }
  }
  EXPECT_EQ(samples, 100);
}

TEST(SensorProcessing, NoiseAndBiasStatisticsAndSeeds) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.noise = 0.5;
  d.processing.bias = 0.2;
  auto other = signal_sensor("y");
  other.processing.noise = 1.0;
  const int n = 20000;
  auto run = [&](std::vector<dsl::SensorDesc> list, std::uint64_t run_seed, std::uint64_t cat_seed) {
    SensorSet set = rig.make(list, run_seed, cat_seed);
    std::vector<double> out;
    set.reset(rig.inputs());
    const int i = set.index("x");
    for (int k = 0; k < n; ++k) {
      set.sample(rig.inputs());
      out.push_back(set.value(static_cast<std::size_t>(i)));
    }
    return out;
  };
  const auto a = run({d}, 7, 1);
  double mean = 0.0, var = 0.0;
  for (double x : a) mean += x / n;
  for (double x : a) var += (x - mean) * (x - mean) / (n - 1);
  const double sd = std::sqrt(var);
  // Mean within 4 standard errors (0.5 / sqrt(20000) = 0.0035), standard deviation within 3 %.
  EXPECT_NEAR(mean, 0.2, 4 * 0.5 / std::sqrt(n)) << mean;
  EXPECT_NEAR(sd, 0.5, 0.015) << sd;
  RecordProperty("noise_mean", std::to_string(mean));
  RecordProperty("noise_std", std::to_string(sd));
  EXPECT_EQ(run({d}, 7, 1), a);                     // bit-identical repeat
  EXPECT_NE(run({d}, 8, 1), a);                     // another run seed
  EXPECT_NE(run({d}, 7, 2), a);                     // another catalogue seed
  EXPECT_EQ(run({other, d}, 7, 1), a);              // another sensor does not disturb this one
  auto own = d;
  own.processing.has_seed = true;
  own.processing.seed = 99;
  EXPECT_NE(run({own}, 7, 1), a);                   // the sensor's own seed
  EXPECT_EQ(run({own}, 7, 5), run({own}, 7, 1));    // ... replaces the catalogue's
}

// Noise drawn every step and then low-passed: the first-order filter of white noise of standard
// deviation s leaves s sqrt(alpha / (2 - alpha)), alpha = 1 - exp(-h / tau).
TEST(SensorProcessing, FilterSmoothsTheNoise) {
  Rig rig;
  auto d = signal_sensor("x");
  d.processing.noise = 1.0;
  d.processing.filter = 10 * rig.h;
  SensorSet set = rig.make({d}, 3);
  set.reset(rig.inputs());
  for (int k = 0; k < 200; ++k) set.sample(rig.inputs());
  const int n = 40000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    set.sample(rig.inputs());
    sum += set.value(0);
    sum2 += set.value(0) * set.value(0);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double alpha = -std::expm1(-0.1);
  // About 2000 independent values (correlation time 10 steps): 5 % on the standard deviation.
  EXPECT_NEAR(sd, std::sqrt(alpha / (2 - alpha)), 0.05 * std::sqrt(alpha / (2 - alpha))) << sd;
  EXPECT_NEAR(mean, 0.0, 0.02);
  RecordProperty("filtered_noise_std", std::to_string(sd));
}

// ------------------------------------------------------------------ measurements
TEST(SensorMeasure, SignalProductMean) {
  Rig rig;
  auto d = sensor("vehicle.speed", dsl::MeasureKind::kSignal);
  d.dim = dsl::dims::velocity;
  d.measure.sources = {"w_left", "w_right"};
  d.measure.times = {"r_left", "r_right"};
  SensorSet set = rig.make({d});
  rig.signals = {0.0, 10.0, 12.0, 0.70, 0.72};
  set.reset(rig.inputs());
  EXPECT_NEAR(set.value(0), 0.5 * (10.0 * 0.70 + 12.0 * 0.72), 1e-15);
  // The dimension of the product is checked against the range (rad/s times m is m/s: an arc length).
  d.dim = dsl::dims::length;
  try {
    rig.make({d});
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "test.machine:3:5: sensor 'vehicle.speed': 'w_left' times 'r_left' is velocity, the sensor's range is "
              "length");
  }
}

TEST(SensorMeasure, InclinometerReadsTheSlopeOfAStaticBody) {
  for (double deg : {10.0, -10.0, 30.0}) {
    Rig rig;
    auto roll = sensor("roll", dsl::MeasureKind::kInclinometer);
    roll.measure.body = "cabin";
    roll.measure.at = {0.2, -0.3, 1.2};
    auto pitch = roll;
    pitch.name = "pitch";
    pitch.measure.tilt = dsl::TiltAxis::kPitch;
    SensorSet set = rig.make({roll, pitch});
    // Rolled about x: roll reads the angle, pitch 0; yaw does not matter.
    rig.bodies[2] = kin(Vec3(5, 3, 1), rot(Vec3::UnitZ(), 0.7) * rot(Vec3::UnitX(), deg * kDeg));
    set.reset(rig.inputs());
    for (int n = 1; n <= 3; ++n) {
      rig.t = n * rig.h;
      set.sample(rig.inputs());
    }
    EXPECT_NEAR(set.value(0), deg * kDeg, 1e-14);
    EXPECT_NEAR(set.value(1), 0.0, 1e-14);
    // Pitched about y: pitch reads the angle (x axis down for positive angles).
    rig.bodies[2] = kin(Vec3(5, 3, 1), rot(Vec3::UnitY(), deg * kDeg));
    set.reset(rig.inputs());
    set.sample(rig.inputs());
    EXPECT_NEAR(set.value(1), deg * kDeg, 1e-14);
    EXPECT_NEAR(set.value(0), 0.0, 1e-14);
  }
}

// A body driven on a circle of radius R at speed V (left turn, body x along the velocity, y to the
// centre): the accelerometer feels the centripetal V^2/R to its left, so roll reads atan(V^2/(R g)).
TEST(SensorMeasure, InclinometerFeelsASteadyLateralAcceleration) {
  Rig rig;
  const double R = 8.0, V = 4.0, w = V / R, g = 9.81;
  auto roll = sensor("roll", dsl::MeasureKind::kInclinometer);
  roll.measure.body = "cabin";
  roll.measure.at = {0, 0, 1.2};  // off the centre of mass: a point on the same vertical, same acceleration
  auto pitch = roll;
  pitch.name = "pitch";
  pitch.measure.tilt = dsl::TiltAxis::kPitch;
  auto lateral = sensor("ay", dsl::MeasureKind::kAccelerometer);
  lateral.measure.body = "cabin";
  lateral.measure.component = dsl::Component::kY;
  SensorSet set = rig.make({roll, pitch, lateral});
  auto pose = [&](double t) {
    const double th = w * t;
    rig.bodies[2] = kin(Vec3(R * std::sin(th), R - R * std::cos(th), 1.0), rot(Vec3::UnitZ(), th),
                        Vec3(V * std::cos(th), V * std::sin(th), 0.0), Vec3(0, 0, w));
  };
  pose(0.0);
  set.reset(rig.inputs());
  EXPECT_NEAR(set.value(0), 0.0, 1e-15);  // reset: gravity only
  // Backward differences give the velocity change over the step exactly: in body axes
  // (2 V sin^2(d/2) / h, V sin(d) / h) with d = w h, i.e. the acceleration of t - h/2 shortened by
  // O(d^2); roll = atan(V^2 / (R g)) to O((w h)^2), and the pitch sees the small x part.
  const double d = w * rig.h;
  const double fx = 2 * V * std::sin(d / 2) * std::sin(d / 2) / rig.h, fy = V * std::sin(d) / rig.h;
  double worst_roll = 0.0, worst_pitch = 0.0, worst_exact = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    rig.t = n * rig.h;
    pose(rig.t);
    set.sample(rig.inputs());
    worst_roll = std::max(worst_roll, std::abs(set.value(0) - std::atan(V * V / (R * g))));
    worst_exact = std::max(worst_exact, std::abs(set.value(0) - std::atan2(fy, g)));
    worst_pitch = std::max(worst_pitch, std::abs(set.value(1) + std::atan2(fx, std::hypot(fy, g))));
    EXPECT_NEAR(set.value(2), V * V / R, 1e-6 * V * V / R);
  }
  EXPECT_LT(worst_roll, 1e-7);
  EXPECT_LT(worst_exact, 1e-12);
  EXPECT_LT(worst_pitch, 1e-12);
  RecordProperty("turn_roll_deg", std::to_string(set.value(0) / kDeg));
}

TEST(SensorMeasure, FirstSampleAfterResetShowsNoSpuriousAcceleration) {
  Rig rig;
  auto roll = sensor("roll", dsl::MeasureKind::kInclinometer);
  roll.measure.body = "frame";
  SensorSet set = rig.make({roll});
  // Driving straight at 10 m/s sideways-left in world y: no acceleration at all.
  auto pose = [&](double t) { rig.bodies[1] = kin(Vec3(0, 10 * t, 0), Mat3::Identity(), Vec3(0, 10, 0)); };
  pose(0.0);
  set.reset(rig.inputs());
  rig.t = rig.h;
  pose(rig.t);
  set.sample(rig.inputs());
  EXPECT_NEAR(set.value(0), 0.0, 1e-12);
}

TEST(SensorMeasure, DistanceBetweenBodyPoints) {
  Rig rig;
  auto height = sensor("bucket.height", dsl::MeasureKind::kDistance);
  height.dim = dsl::dims::length;
  height.measure.body = "frame";
  height.measure.at = {1.0, 0.0, -0.5};
  height.measure.to = "bucket";
  height.measure.to_at = {0.55, 0.0, -0.35};
  height.measure.component = dsl::Component::kZ;
  auto length = height;
  length.name = "length";
  length.measure.component = dsl::Component::kLength;
  auto along = height;
  along.name = "along";
  along.measure.component = dsl::Component::kX;
  along.measure.axes = dsl::Axes::kBody;
  SensorSet set = rig.make({height, length, along});
  const Mat3 R_frame = rot(Vec3::UnitZ(), 0.3);
  const Mat3 R_bucket = rot(Vec3::UnitY(), -0.4);
  rig.bodies[1] = kin(Vec3(2, 1, 1.1), R_frame);
  rig.bodies[3] = kin(Vec3(4, 1.5, 0.9), R_bucket);
  set.reset(rig.inputs());
  // Authored points are from the body origins: subtract the centre-of-mass offsets.
  const Vec3 p_WP = Vec3(2, 1, 1.1) + R_frame * (Vec3(1.0, 0, -0.5) - rig.com[1]);
  const Vec3 p_WQ = Vec3(4, 1.5, 0.9) + R_bucket * (Vec3(0.55, 0, -0.35) - rig.com[3]);
  EXPECT_NEAR(set.value(0), (p_WQ - p_WP).z(), 1e-14);
  EXPECT_NEAR(set.value(1), (p_WQ - p_WP).norm(), 1e-14);
  EXPECT_NEAR(set.value(2), (R_frame.transpose() * (p_WQ - p_WP)).x(), 1e-14);
}

TEST(SensorMeasure, EncoderAndHorizonAngles) {
  Rig rig;
  auto encoder = sensor("tilt.link", dsl::MeasureKind::kAngle);
  encoder.measure.body = "bucket";
  encoder.measure.relative_to = "frame";
  encoder.measure.about = {0, -1, 0};
  encoder.measure.direction = {1, 0, 0};
  auto horizon = encoder;
  horizon.name = "tilt.ground";
  horizon.measure.relative_to = "horizon";
  horizon.measure.horizon = true;
  auto world = encoder;
  world.name = "tilt.world";
  world.measure.relative_to = "ground";
  SensorSet set = rig.make({encoder, horizon, world});
  // The frame yawed by 40 deg and rolled by 5 deg; the bucket curled back by 30 deg about the frame's -y.
  const Mat3 R_frame = rot(Vec3::UnitZ(), 40 * kDeg) * rot(Vec3::UnitX(), 5 * kDeg);
  rig.bodies[1] = kin(Vec3(1, 2, 1), R_frame);
  rig.bodies[3] = kin(Vec3(3, 2, 1), R_frame * rot(-Vec3::UnitY(), 30 * kDeg));
  set.reset(rig.inputs());
  EXPECT_NEAR(set.value(0), 30 * kDeg, 1e-14);
  // Level frame: the horizon angle is the bucket's pitch up, whatever the yaw.
  for (double yaw : {0.0, 100.0, -170.0}) {
    rig.bodies[1] = kin(Vec3(1, 2, 1), rot(Vec3::UnitZ(), yaw * kDeg));
    rig.bodies[3] = kin(Vec3(3, 2, 1), rot(Vec3::UnitZ(), yaw * kDeg) * rot(-Vec3::UnitY(), 20 * kDeg));
    set.reset(rig.inputs());
    EXPECT_NEAR(set.value(0), 20 * kDeg, 1e-14) << yaw;
    EXPECT_NEAR(set.value(1), 20 * kDeg, 1e-14) << yaw;
  }
  // Relative to the ground (world axes): only without yaw is it the same angle.
  rig.bodies[3] = kin(Vec3(3, 2, 1), rot(-Vec3::UnitY(), -15 * kDeg));
  set.reset(rig.inputs());
  EXPECT_NEAR(set.value(2), -15 * kDeg, 1e-14);
  EXPECT_NEAR(set.value(1), -15 * kDeg, 1e-14);
}

TEST(SensorMeasure, PositionAndHeadingAcrossTheWrap) {
  Rig rig;
  auto x = sensor("vehicle.x", dsl::MeasureKind::kPosition);
  x.measure.body = "cabin";
  x.measure.at = {0, 0, 1.5};
  x.measure.component = dsl::Component::kX;
  auto y = x;
  y.name = "vehicle.y";
  y.measure.component = dsl::Component::kY;
  auto heading = sensor("vehicle.heading", dsl::MeasureKind::kHeading);
  heading.measure.body = "cabin";
  heading.processing.filter = 0.02;
  SensorSet set = rig.make({x, y, heading});
  const Mat3 R = rot(Vec3::UnitZ(), 170 * kDeg) * rot(Vec3::UnitY(), 3 * kDeg);
  rig.bodies[2] = kin(Vec3(10, -4, 1), R);
  set.reset(rig.inputs());
  const Vec3 p = Vec3(10, -4, 1) + R * (Vec3(0, 0, 1.5) - rig.com[2]);
  EXPECT_NEAR(set.value(0), p.x(), 1e-14);
  EXPECT_NEAR(set.value(1), p.y(), 1e-14);
  EXPECT_NEAR(set.value(2), 170 * kDeg, 1e-14);
  // Turn on through 180 deg to -170 deg: the filtered heading passes +-180 and never drops towards 0.
  for (int n = 1; n <= 400; ++n) {
    rig.t = n * rig.h;
    const double yaw = (170.0 + 20.0 * std::min(1.0, n / 100.0)) * kDeg;
    rig.bodies[2] = kin(Vec3(10, -4, 1), rot(Vec3::UnitZ(), yaw));
    set.sample(rig.inputs());
    EXPECT_GT(std::abs(set.value(2)), 165 * kDeg) << n;
    EXPECT_LE(set.value(2), kPi);
    EXPECT_GT(set.value(2), -kPi);
  }
  EXPECT_NEAR(set.value(2), -170 * kDeg, 1e-5);
}

TEST(SensorMeasure, JointConstantAndPlaceholder) {
  Rig rig;
  auto lift = sensor("lift", dsl::MeasureKind::kJoint);
  lift.measure.joint = "lift";
  auto mass = sensor("bucket.mass", dsl::MeasureKind::kPlaceholder);
  mass.unit = "kg";
  mass.dim = dsl::dims::mass;
  mass.measure.reason = "no sand field yet";
  auto declared = sensor("sand.moved", dsl::MeasureKind::kNone);
  SensorSet set = rig.make({lift, mass, declared});
  set.reset(rig.inputs());
  EXPECT_EQ(set.value(0), 0.25);
  EXPECT_EQ(set.value(1), 0.0);
  EXPECT_FALSE(set.placeholder(0));
  EXPECT_TRUE(set.placeholder(1));
  EXPECT_TRUE(set.measured(1));
  EXPECT_FALSE(set.measured(2));
  EXPECT_EQ(set.describe(1), "bucket.mass: PLACEHOLDER reading 0 kg (no sand field yet); exact");
  EXPECT_EQ(set.describe(2), "sand.moved: not measured here: published by another system");
}

TEST(SensorMeasure, DescribeNamesKindSourceAndProcessing) {
  Rig rig;
  auto d = sensor("cabin.roll", dsl::MeasureKind::kInclinometer);
  d.unit = "deg";
  d.unit_factor = kDeg;
  d.measure.body = "cabin";
  d.measure.at = {0, 0, 1.2};
  d.processing = {.rate = 100, .noise = 0.1 * kDeg, .bias = 0, .quantum = 0.1 * kDeg, .filter = 0.2, .latency = 0.02};
  rig.h = 1.3e-3;
  SensorSet set = rig.make({d});
  EXPECT_EQ(set.delay_steps(0), 15);
  EXPECT_EQ(set.describe(0),
            "cabin.roll: inclinometer roll on cabin at (0, 0, 1.2) m (accelerometer: f = a - g, a differenced over "
            "the step); 100 Hz, noise 0.1 deg, low-pass 0.2 s, quantum 0.1 deg, latency 20 ms (15 steps)");
}

TEST(SensorSet, UnknownNamesThrowWithTheSensorsPosition) {
  Rig rig;
  auto d = sensor("cabin.roll", dsl::MeasureKind::kInclinometer);
  d.measure.body = "cabn";
  auto expect_error = [&](dsl::SensorDesc s, const std::string& message) {
    try {
      rig.make({s});
      ADD_FAILURE() << "expected: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  expect_error(d, "test.machine:3:5: sensor 'cabin.roll': unknown body 'cabn'");
  expect_error(signal_sensor("engine.speed", "engine.sped"),
               "test.machine:3:5: sensor 'engine.speed': unknown element signal 'engine.sped'");
  auto j = sensor("boom", dsl::MeasureKind::kJoint);
  j.measure.joint = "boom";
  expect_error(j, "test.machine:3:5: sensor 'boom': unknown joint coordinate 'boom'");
}

TEST(SensorSet, SampleDoesNotAllocate) {
  Rig rig;
  std::vector<dsl::SensorDesc> all;
  auto s = signal_sensor("a");
  s.processing = {.rate = 50, .noise = 0.1, .bias = 0.1, .quantum = 0.01, .filter = 0.1, .latency = 0.05};
  all.push_back(s);
  auto incl = sensor("b", dsl::MeasureKind::kInclinometer);
  incl.measure.body = "cabin";
  incl.processing = s.processing;
  all.push_back(incl);
  auto dist = sensor("c", dsl::MeasureKind::kDistance);
  dist.measure.body = "frame";
  dist.measure.to = "bucket";
  all.push_back(dist);
  auto ang = sensor("d", dsl::MeasureKind::kAngle);
  ang.measure.body = "bucket";
  ang.measure.relative_to = "frame";
  all.push_back(ang);
  auto head = sensor("e", dsl::MeasureKind::kHeading);
  head.measure.body = "frame";
  head.processing = s.processing;
  all.push_back(head);
  SensorSet set = rig.make(all);
  set.reset(rig.inputs());
  const long before = test::allocation_count();
  for (int n = 1; n <= 1000; ++n) {
    rig.t = n * rig.h;
    rig.bodies[1] = kin(Vec3(0.01 * n, 0, 0), rot(Vec3::UnitZ(), 0.01 * n), Vec3(10, 0, 0), Vec3(0, 0, 10));
    set.sample(rig.inputs());
  }
  EXPECT_EQ(test::allocation_count(), before);
}

}  // namespace
}  // namespace hudsim::physics
