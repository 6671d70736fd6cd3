// The tractor's sensor catalogue (content/machines/tractor.machine) resolves against the body and
// signal names the tractor assembly uses, reads what it should on a hand-posed tractor, describes
// itself for model-info, and samples in well under a microsecond per sensor.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dsl/dsl.h"
#include "physics/sensors/sensor_set.h"

namespace hudsim::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The names the brief of the tractor assembly gives (bodies) and the element signals it publishes.
const std::vector<std::string> kBodies = {"ground", "frame",  "cabin", "front_axle", "pivot_left", "pivot_right",
                                          "tie_rod", "link1", "link2", "link3",      "link4",      "link5",
                                          "link6",   "bucket"};
const std::vector<std::pair<std::string, std::string>> kSignals = {
    {"engine.speed", "rad/s"},          {"gear", "1"},
    {"fuel.level", "1"},                {"engine.coolant_temperature", "K"},
    {"wheel.rear_left.speed", "rad/s"}, {"wheel.rear_right.speed", "rad/s"},
    {"wheel.rear_left.radius", "m"},    {"wheel.rear_right.radius", "m"},
    {"hydraulics.pump_line.pressure", "Pa"}, {"brake.parking", "1"},
    {"brake.pedal", "1"},               {"sand.bucket_mass", "kg"},
    {"sand.bucket_mass_estimate", "kg"}, {"sand.moved", "kg"},
    {"sand.spilled", "kg"},
};

struct Tractor {
  dsl::MachineDesc machine;
  std::vector<BodyKinematics> bodies = std::vector<BodyKinematics>(kBodies.size());
  std::vector<double> signals = std::vector<double>(kSignals.size(), 0.0);
  std::vector<double> q;

  Tractor() {
    dsl::Session s;
    const bool ok = dsl::load_machine(s, std::string(HUDSIM_CONTENT_DIR) + "/machines/tractor.machine", machine);
    EXPECT_TRUE(ok) << s.diags.render_text();
  }
  SensorResolver resolver() const {
    SensorResolver r;
    r.body = [](std::string_view n) {
      for (std::size_t i = 0; i < kBodies.size(); ++i)
        if (kBodies[i] == n) return BodyIndex{static_cast<std::int32_t>(i)};
      return BodyIndex{};
    };
    r.com_offset = [](BodyIndex) { return Vec3::Zero(); };
    r.element_signal = [](std::string_view n) {
      for (std::size_t i = 0; i < kSignals.size(); ++i)
        if (kSignals[i].first == n) return static_cast<int>(i);
      return -1;
    };
    r.joint_coordinate = [](std::string_view) { return -1; };
    r.element_signal_unit = [](int i) { return kSignals[static_cast<std::size_t>(i)].second; };
    return r;
  }
  SensorInputs inputs(double t, double h) const {
    SensorInputs in;
    in.t = t;
    in.h = h;
    in.bodies = bodies;
    in.q = q;
    in.v = q;
    in.element_signals = signals;
    return in;
  }
};

TEST(SensorContent, TractorSensorsResolveAndRead) {
  Tractor tr;
  const double h = 1.3e-3;
  SensorSet set(tr.machine.sensors, tr.resolver(), h, 0);
  // A tractor at rest on a 5 deg side slope, heading 30 deg, 1200 rpm, 2nd gear, bucket 1 m up and level.
  const Mat3 R = Eigen::AngleAxisd(30 * kDeg, Vec3::UnitZ()).toRotationMatrix() *
                 Eigen::AngleAxisd(5 * kDeg, Vec3::UnitX()).toRotationMatrix();
  for (auto& b : tr.bodies) b.R_WB = R;
  tr.bodies[0].R_WB = Mat3::Identity();
  tr.bodies[1].p_WBcm = Vec3(12, -3, 1.0);
  tr.bodies[2].p_WBcm = Vec3(12, -3, 2.0);
  tr.bodies[3].p_WBcm = Vec3(13.5, -3, 0.6);
  const Mat3 Rb = Eigen::AngleAxisd(30 * kDeg, Vec3::UnitZ()).toRotationMatrix();  // the bucket level
  tr.bodies[13].R_WB = Rb;
  tr.bodies[13].p_WBcm = Vec3(15, -3, 0.0) - Rb * Vec3(0.8, 0, -0.55) + Vec3(0, 0, 1.0);  // the cutting edge 1 m up
  tr.signals = {1200 * std::numbers::pi / 30, 2, 0.6, 363.15, 3.0, 3.2, 0.78, 0.76, 150e5, 1.0, 0.25, 350.0, 340.0, 120.0, 5.0};
  set.reset(tr.inputs(0.0, h));
  for (int n = 1; n <= 20000; ++n) set.sample(tr.inputs(n * h, h));  // 26 s: every filter settled
  auto value = [&](const char* name) {
    const int i = set.index(name);
    EXPECT_GE(i, 0) << name;
    return i < 0 ? 0.0 : set.value(static_cast<std::size_t>(i));
  };
  EXPECT_NEAR(value("engine.speed") / (std::numbers::pi / 30), 1200, 20);
  EXPECT_EQ(value("gear"), 2.0);
  EXPECT_NEAR(value("fuel.level"), 0.6, 0.015);
  EXPECT_NEAR(value("engine.coolant_temp"), 363.15, 1.5);
  EXPECT_NEAR(value("vehicle.speed"), 0.5 * (3.0 * 0.78 + 3.2 * 0.76), 0.2 / 3.6);
  EXPECT_NEAR(value("hydraulics.pressure"), 150e5, 3e5);
  EXPECT_NEAR(value("cabin.roll"), 5 * kDeg, 0.3 * kDeg);
  EXPECT_NEAR(value("cabin.pitch"), 0.0, 0.3 * kDeg);
  EXPECT_NEAR(value("bucket.height"), 1.0 - (0.6 - 0.57 * std::cos(5 * kDeg)), 0.03);  // axle point 0.57 m below its centre
  EXPECT_EQ(value("brake.parking"), 1.0);
  EXPECT_NEAR(value("brake.pedal"), 0.25, 0.01);
  EXPECT_NEAR(value("bucket.tilt"), 0.0, 0.5 * kDeg);
  EXPECT_NEAR(value("bucket.mass"), 350.0, 1.0);
  EXPECT_NEAR(value("bucket.mass_estimate"), 340.0, 15.0);
  EXPECT_FALSE(set.placeholder(static_cast<std::size_t>(set.index("bucket.mass"))));
  const Vec3 antenna = Vec3(12, -3, 2.0) + R * Vec3(0, 0, 1.5);
  EXPECT_NEAR(value("vehicle.x"), antenna.x(), 0.1);
  EXPECT_NEAR(value("vehicle.y"), antenna.y(), 0.1);
  EXPECT_NEAR(value("vehicle.heading"), 30 * kDeg, 1 * kDeg);
  EXPECT_NEAR(value("sand.moved"), 120.0, 1e-9);
  EXPECT_NEAR(value("sand.spilled"), 5.0, 1e-9);
  for (std::size_t i = 0; i < set.size(); ++i) std::printf("  %s\n", set.describe(i).c_str());

  // Cost of one sample() of the whole catalogue, after warm-up (a shared machine: a rough figure).
  const int steps = 200000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < steps; ++n) set.sample(tr.inputs((20001 + n) * h, h));
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / steps;
  std::printf("  sample(): %.0f ns per step for %zu sensors\n", ns, set.size());
  RecordProperty("sample_ns", std::to_string(ns));
}

}  // namespace
}  // namespace hudsim::physics
