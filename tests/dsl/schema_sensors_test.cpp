// The sensors schema: measurement kinds and processing lower to SI descriptions; wrong kinds,
// keys a kind does not take, missing keys, wrong dimensions and out-of-bounds settings are
// reported with file:line:col (whole messages compared).
#include <gtest/gtest.h>

#include <numbers>

#include "dsl/dsl.h"

using namespace hudsim::dsl;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string load(const std::string& sensors, MachineDesc& out) {
  out = MachineDesc{};
  Session s;
  s.set_filesystem(false);
  s.add_virtual_file("t.machine", "hudsim 1 machine\nmachine \"m\" {\n  sensors {\n" + sensors + "  }\n}\n");
  const bool ok = load_machine(s, "t.machine", out);
  const std::string diags = s.diags.render_text();
  EXPECT_EQ(ok, diags.find("error") == std::string::npos) << diags;
  return diags;
}

TEST(SchemaSensors, MeasurementsAndProcessingLowerToSi) {
  MachineDesc m;
  ASSERT_EQ(load(R"(    seed = 42
    sensor cabin.roll {
      unit = "deg"  range = -45..45 deg  doc = "roll"
      measure inclinometer { body = cabin  at = (0, 0, 120) cm  axis = roll }
      rate = 100 Hz  noise = 0.1 deg  bias = -0.2 deg  quantum = 0.1 deg  filter = 200 ms  latency = 20 ms  seed = 7
    }
    sensor vehicle.speed {
      unit = "km/h"  range = -15..40 km/h  doc = "speed"
      measure signal { source = [wheel.rear_left.speed, wheel.rear_right.speed]
                       times = [wheel.rear_left.radius, wheel.rear_right.radius] }
    }
    sensor bucket.height {
      unit = "m"  range = -0.5..3.8 m  doc = "height"
      measure distance { body = front_axle  at = (0, 0, -0.6) m  to = bucket  to_at = (0.55, 0, -0.35) m  component = z }
    }
    sensor bucket.tilt {
      unit = "deg"  range = -60..60 deg  doc = "tilt"
      measure angle { body = bucket  relative_to = horizon  about = (0, -2, 0) }
    }
    sensor bucket.mass {
      unit = "kg"  range = 0..1200 kg  doc = "mass"
      measure placeholder { value = 0 kg  reason = "sand" }
    }
    sensor vehicle.heading { unit = "deg"  range = -180..180 deg  doc = "heading"  measure heading { body = frame } }
    sensor lift { unit = "deg"  range = -90..90 deg  doc = "lift"  measure joint { joint = lift  coordinate = 1 } }
    sensor sand.moved { unit = "kg"  range = 0..5000 kg  doc = "sand" }
)",
                 m),
            "");
  const SensorCatalogue& c = m.sensors;
  EXPECT_EQ(c.seed, 42u);
  ASSERT_EQ(c.sensors.size(), 8u);
  const SensorDesc& roll = c.sensors[0];
  EXPECT_EQ(roll.measure.kind, MeasureKind::kInclinometer);
  EXPECT_EQ(roll.measure.body, "cabin");
  EXPECT_NEAR(roll.measure.at[2], 1.2, 1e-15);
  EXPECT_EQ(roll.measure.tilt, TiltAxis::kRoll);
  EXPECT_EQ(roll.processing.rate, 100.0);
  EXPECT_NEAR(roll.processing.noise, 0.1 * kDeg, 1e-17);
  EXPECT_NEAR(roll.processing.bias, -0.2 * kDeg, 1e-17);
  EXPECT_NEAR(roll.processing.quantum, 0.1 * kDeg, 1e-17);
  EXPECT_NEAR(roll.processing.filter, 0.2, 1e-15);
  EXPECT_NEAR(roll.processing.latency, 0.02, 1e-15);
  EXPECT_TRUE(roll.processing.has_seed);
  EXPECT_EQ(roll.processing.seed, 7u);
  const SensorDesc& speed = c.sensors[1];
  EXPECT_EQ(speed.measure.kind, MeasureKind::kSignal);
  EXPECT_EQ(speed.measure.sources, (std::vector<std::string>{"wheel.rear_left.speed", "wheel.rear_right.speed"}));
  EXPECT_EQ(speed.measure.times, (std::vector<std::string>{"wheel.rear_left.radius", "wheel.rear_right.radius"}));
  EXPECT_FALSE(speed.processing.has_seed);
  EXPECT_EQ(speed.processing.rate, 0.0);
  const SensorDesc& height = c.sensors[2];
  EXPECT_EQ(height.measure.kind, MeasureKind::kDistance);
  EXPECT_EQ(height.measure.to, "bucket");
  EXPECT_EQ(height.measure.to_at[0], 0.55);
  EXPECT_EQ(height.measure.component, Component::kZ);
  EXPECT_EQ(height.measure.axes, Axes::kWorld);
  const SensorDesc& tilt = c.sensors[3];
  EXPECT_TRUE(tilt.measure.horizon);
  EXPECT_EQ(tilt.measure.about, (std::array<double, 3>{0, -1, 0}));      // normalised
  EXPECT_EQ(tilt.measure.direction, (std::array<double, 3>{1, 0, 0}));  // default: the body x axis
  EXPECT_EQ(c.sensors[4].measure.kind, MeasureKind::kPlaceholder);
  EXPECT_EQ(c.sensors[4].measure.reason, "sand");
  EXPECT_EQ(c.sensors[5].measure.kind, MeasureKind::kHeading);
  EXPECT_EQ(c.sensors[6].measure.joint, "lift.1");
  EXPECT_EQ(c.sensors[7].measure.kind, MeasureKind::kNone);
  EXPECT_EQ(c.sensors[7].line, 29);
}

TEST(SchemaSensors, UnknownKindAndKeysOfOtherKinds) {
  MachineDesc m;
  EXPECT_EQ(load(R"(    sensor a { unit = "deg"  range = -1..1 deg  doc = "a"  measure inclinometr { body = cabin  axis = roll } }
)",
                 m),
            R"(t.machine:4:68: error[E016]: 'inclinometr' is not a valid value for 'measure kind'
 4 |     sensor a { unit = "deg"  range = -1..1 deg  doc = "a"  measure inclinometr { body = cabin  axis = roll } }
   |                                                                    ^^^^^^^^^^^
help: did you mean 'inclinometer'?
note: expected one of: signal, inclinometer, accelerometer, distance, angle, position, heading, joint, constant, placeholder
)");
  EXPECT_EQ(load(R"(    sensor b { unit = "m"  range = 0..1 m  doc = "b"  measure distance { body = a  to = b  axis = roll } }
)",
                 m),
            R"(t.machine:4:92: error[E012]: 'axis' does not apply to a distance measurement
 4 |     sensor b { unit = "m"  range = 0..1 m  doc = "b"  measure distance { body = a  to = b  axis = roll } }
   |                                                                                            ^^^^
note: a distance measurement takes: body, to, [at], [to_at], [component], [axes]
)");
}

TEST(SchemaSensors, NegativeRateAndLongLatencyAreOutOfBounds) {
  MachineDesc m;
  EXPECT_EQ(load(R"(    sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = x }  rate = -1 Hz  latency = 2 s }
)",
                 m),
            R"(t.machine:4:93: error[E025]: 'rate' is out of bounds: -1 not in 0..inf (SI)
 4 |     sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = x }  rate = -1 Hz  latency = 2 s }
   |                                                                                             ^^^^^
t.machine:4:110: error[E025]: 'latency' is out of bounds: 2 not in 0..1 (SI)
 4 |     sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = x }  rate = -1 Hz  latency = 2 s }
   |                                                                                                              ^^^
)");
}

TEST(SchemaSensors, MissingKeysAndDimensions) {
  MachineDesc m;
  EXPECT_EQ(load(R"(    sensor a { unit = "deg"  range = -1..1 deg  doc = "a"  measure inclinometer { body = cabin } }
    sensor b { unit = "m"  range = 0..1 m  doc = "b"  measure heading { body = frame } }
    sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = [x, y]  times = z }  noise = 1 deg }
    sensor d { unit = "kg"  range = 0..1 kg  doc = "d"  measure placeholder { value = 0 m  reason = "r" } }
    sensor e { range = 0..1  doc = "e"  filter = 1 s }
)",
                 m),
            R"(t.machine:4:60: error[E013]: an inclinometer measurement needs `axis`
 4 |     sensor a { unit = "deg"  range = -1..1 deg  doc = "a"  measure inclinometer { body = cabin } }
   |                                                            ^^^^^^^
help: add `axis = <one of roll, pitch>`
t.machine:5:55: error[E011]: dimension mismatch: a heading measurement reads an angle, the range of sensor 'b' is length
 5 |     sensor b { unit = "m"  range = 0..1 m  doc = "b"  measure heading { body = frame } }
   |                                                       ^^^^^^^
help: declare the range in a unit of angle (rad)
t.machine:6:89: error[E029]: `times` lists 1 signal, `source` 2: give one factor per source
 6 |     sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = [x, y]  times = z }  noise = 1 deg }
   |                                                                                         ^^^^^^^^^
t.machine:6:110: error[E011]: dimension mismatch: 'noise' of sensor 'c' is angle, the range is length
 6 |     sensor c { unit = "m"  range = 0..1 m  doc = "c"  measure signal { source = [x, y]  times = z }  noise = 1 deg }
   |                                                                                                              ^^^^^
help: write it in a unit of length (m)
t.machine:7:87: error[E011]: dimension mismatch: the value of sensor 'd' is length, the range is mass
 7 |     sensor d { unit = "kg"  range = 0..1 kg  doc = "d"  measure placeholder { value = 0 m  reason = "r" } }
   |                                                                                       ^^^
t.machine:8:5: error[E013]: sensor 'e' has processing settings but no `measure`
 8 |     sensor e { range = 0..1  doc = "e"  filter = 1 s }
   |     ^^^^^^
help: say what it measures (`measure signal { source = ... }`) or leave out rate, noise, bias, quantum, filter and latency
)");
}

}  // namespace

// `nominal`: the value in ordinary operation (hudsnap's preview starts there), SI, default mid-range;
// of the range's dimension and inside the range.
TEST(SchemaSensors, NominalValueDefaultsToMidRange) {
  MachineDesc m;
  ASSERT_EQ(load(R"(    sensor cabin.roll { unit = "deg"  range = -45..45 deg  nominal = 2 deg  doc = "roll" }
    sensor fuel.level { unit = "%"  range = 0..100 %  doc = "fuel" }
)",
                 m),
            "");
  ASSERT_EQ(m.sensors.sensors.size(), 2u);
  EXPECT_NEAR(m.sensors.sensors[0].nominal, 2 * kDeg, 1e-12);
  EXPECT_NEAR(m.sensors.sensors[1].nominal, 0.5, 1e-12);
}

TEST(SchemaSensors, NominalValueOfAnotherDimensionOrOutsideTheRangeIsAnError) {
  MachineDesc m;
  EXPECT_EQ(load(R"(    sensor a { unit = "deg"  range = -45..45 deg  nominal = 2 m  doc = "a" }
    sensor b { unit = "m"  range = 0..3 m  nominal = 5 m  doc = "b" }
)",
                 m),
            R"(t.machine:4:61: error[E011]: dimension mismatch: the nominal value of sensor 'a' is length, the range is angle
 4 |     sensor a { unit = "deg"  range = -45..45 deg  nominal = 2 m  doc = "a" }
   |                                                             ^^^
help: write it in a unit of angle (rad)
t.machine:5:54: error[E025]: the nominal value 5 m of sensor 'b' lies outside its range 0..3 m
 5 |     sensor b { unit = "m"  range = 0..3 m  nominal = 5 m  doc = "b" }
   |                                                      ^^^
help: give a value inside `range` (the value in ordinary operation, where the preview starts)
)");
}
