// Sensors on kinematics from the multibody solver: a turntable spinning steadily about a vertical
// revolute joint under gravity. Accelerometers on it feel the centripetal acceleration and the
// support against gravity, the inclinometer reads the tilt that lateral acceleration fakes, the
// encoder and the joint sensor follow the joint angle; names resolve through model_resolver().
#include <gtest/gtest.h>

#include <cmath>

#include "physics/multibody/mb_kinematics.h"
#include "physics/multibody/mb_step.h"
#include "physics/sensors/sensor_set.h"
#include "physics/sensors/sensor_measure.h"

namespace hudsim::physics {
namespace {

dsl::SensorDesc on_table(std::string name, dsl::MeasureKind kind) {
  dsl::SensorDesc d;
  d.name = std::move(name);
  d.measure.kind = kind;
  d.measure.body = "table";
  return d;
}

TEST(SensorMultibody, TurntableAccelerometersInclinometerAndEncoder) {
  const double w = 2.0, r = 0.5, g = 9.81;
  ModelBuilder b("turntable");
  // The centre of mass 0.1 m above the authored origin: sensor points are authored from the origin.
  const int table = b.add_body("table", 10.0, Vec3(0, 0, 0.1), Vec3(1, 1, 2).asDiagonal());
  b.add_joint("spin", JointType::kRevolute, 0, ModelBuilder::Frame{}, table, ModelBuilder::Frame{}, {0.0}, {w});
  b.set_gravity(Vec3(0, 0, -g));
  b.set_step(1.3e-3);
  const Model m = b.build();
  State s = make_state(m);
  Workspace ws = make_workspace(m);

  std::vector<dsl::SensorDesc> list;
  auto ax = on_table("ax", dsl::MeasureKind::kAccelerometer);
  ax.measure.at = {r, 0, 0.2};
  ax.measure.component = dsl::Component::kX;
  list.push_back(ax);
  auto az = ax;
  az.name = "az";
  az.measure.component = dsl::Component::kZ;
  list.push_back(az);
  auto roll = on_table("roll", dsl::MeasureKind::kInclinometer);
  roll.measure.at = {0, r, 0};  // centripetal acceleration along -y: a fake roll of atan2(-w^2 r, g)
  list.push_back(roll);
  auto enc = on_table("enc", dsl::MeasureKind::kAngle);
  enc.measure.relative_to = "ground";
  enc.measure.about = {0, 0, 1};
  list.push_back(enc);
  auto joint = on_table("q", dsl::MeasureKind::kJoint);
  joint.measure.joint = "spin";
  list.push_back(joint);
  dsl::SensorCatalogue c;
  c.sensors = list;
  const std::vector<ElementSignal> no_signals;
  SensorSet set(c, model_resolver(m, no_signals), m.h);

  auto inputs = [&] {
    fwd_position_base_to_tip(m, s.q.data(), ws);
    fwd_velocity_base_to_tip(m, s.v.data(), ws);
    SensorInputs in;
    in.t = s.t;
    in.h = m.h;
    in.bodies = ws.body;
    in.q = s.q;
    in.v = s.v;
    in.gravity = m.gravity_W;
    return in;
  };
  set.reset(inputs());
  double worst_ax = 0.0, worst_az = 0.0, worst_roll = 0.0, worst_enc = 0.0;
  for (int n = 0; n < 2000; ++n) {
    ASSERT_TRUE(step(m, s, ws).ok());
    set.sample(inputs());
    worst_ax = std::max(worst_ax, std::abs(set.value(0) + w * w * r));
    worst_az = std::max(worst_az, std::abs(set.value(1) - g));
    worst_roll = std::max(worst_roll, std::abs(set.value(2) - std::atan2(-w * w * r, g)));
    worst_enc = std::max(worst_enc, std::abs(set.value(3) - sensing::wrap_angle(s.q[0])));
    EXPECT_EQ(set.value(4), s.q[0]);
  }
  // The backward difference of the point's velocity over the step turns it by w h and gives the
  // inward acceleration w r sin(w h) / h: short of w^2 r by (w h)^2 / 6 (1.1e-6 here).
  const double dh = w * m.h;
  EXPECT_LT(worst_ax, 1.01 * dh * dh / 6 * w * w * r);
  EXPECT_NEAR(set.value(0), -w * r * std::sin(dh) / m.h, 1e-9);
  EXPECT_LT(worst_az, 1e-9);
  EXPECT_LT(worst_roll, 1e-6);
  EXPECT_LT(worst_enc, 1e-12);
  EXPECT_NEAR(s.q[0], w * s.t, 1e-6);  // the table kept spinning steadily
}

}  // namespace
}  // namespace hudsim::physics
