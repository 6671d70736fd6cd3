// The device mapping: keys act by state (hold to act), axes slew at their ramp, edges fire once
// per press, toggles flip once per press, analog axes go through invert, range, dead zone, curve.
#include "tools/play/play_input_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dsl/dsl.h"
#include "engine/engine_controls.h"

using namespace hudsim;
using play::DeviceState;
using play::InputMapper;

namespace {

dsl::InputMapDesc load(const std::string& text) {
  dsl::Session session;
  session.set_filesystem(false);
  session.add_virtual_file("t.controls", text);
  dsl::InputMapDesc map;
  EXPECT_TRUE(dsl::load_input_map(session, "t.controls", map)) << session.diags.render_text();
  return map;
}

constexpr int kLeft = 80, kRight = 79, kE = 8, kB = 5, kUp = 82;
constexpr double h = 0.001;

const char* kMap = R"(hudsim 1 controls
controls "test" {
  key Left  { control = steering  value = -1  ramp = 0.5 s  release = 0.25 s }
  key Right { control = steering  value = 1   ramp = 0.5 s  release = 0.25 s }
  key Up    { control = throttle  value = 0.8 }
  key E     { control = gear_up }
  key B     { control = parking_brake  toggle = on }
  gamepad {
    axis leftx        { control = steering  dead_zone = 0.1  curve = 2 }
    axis righttrigger { control = throttle  input = 0..1 }
    button a          { control = alarm_ack }
  }
  joystick "" { axis 1 { control = brake  invert = on } }
}
)";

}  // namespace

TEST(InputMapper, AKeyHeldRampsTheAxisAndReleasedReturnsIt) {
  const auto map = load(kMap);
  InputMapper m(map);
  DeviceState s;
  engine::Controls c;
  s.keys[kLeft] = 1;
  for (int i = 0; i < 250; ++i) m.map(s, h, c);  // half of the 0.5 s ramp from rest to full lock
  EXPECT_NEAR(c.steering, -0.5, 1e-9);
  for (int i = 0; i < 300; ++i) m.map(s, h, c);  // full lock, held there
  EXPECT_DOUBLE_EQ(c.steering, -1.0);
  m.reset();
  for (int i = 0; i < 100; ++i) m.map(s, h, c);  // 0.1 s of 0.5 s
  EXPECT_NEAR(c.steering, -0.2, 1e-9);
  s.keys[kLeft] = 0;
  for (int i = 0; i < 25; ++i) m.map(s, h, c);  // 25 ms of the 0.25 s release: 0.1 back
  EXPECT_NEAR(c.steering, -0.1, 1e-9);
  for (int i = 0; i < 100; ++i) m.map(s, h, c);
  EXPECT_EQ(c.steering, 0.0);
}

TEST(InputMapper, AKeyWithoutRampActsAtOnceAndOnlyWhileHeld) {
  const auto map = load(kMap);
  InputMapper m(map);
  DeviceState s;
  engine::Controls c;
  s.keys[kUp] = 1;
  m.map(s, h, c);
  EXPECT_DOUBLE_EQ(c.throttle, 0.8);
  s.keys[kUp] = 0;
  m.map(s, h, c);
  EXPECT_EQ(c.throttle, 0.0);
}

TEST(InputMapper, HoldingAnEdgeKeyFiresOnceAndAToggleFlipsOncePerPress) {
  const auto map = load(kMap);
  InputMapper m(map);
  DeviceState s;
  engine::Controls c;
  int ups = 0;
  s.keys[kE] = 1;
  for (int i = 0; i < 500; ++i) m.map(s, h, c), ups += c.gear_up;  // held half a second: no key repeat
  EXPECT_EQ(ups, 1);
  s.keys[kE] = 0;
  m.map(s, h, c);
  s.keys[kE] = 1;
  m.map(s, h, c);
  EXPECT_TRUE(c.gear_up);  // a second press
  EXPECT_FALSE(c.parking_brake);
  s.keys[kB] = 1;
  for (int i = 0; i < 10; ++i) m.map(s, h, c);
  EXPECT_TRUE(c.parking_brake);
  s.keys[kB] = 0;
  m.map(s, h, c);
  EXPECT_TRUE(c.parking_brake);  // stays on after release
  s.keys[kB] = 1;
  m.map(s, h, c);
  EXPECT_FALSE(c.parking_brake);
  EXPECT_TRUE(c.four_wheel_drive);  // unbound flags keep their defaults
}

TEST(InputMapper, AxesGoThroughDeadZoneCurveAndRangeAndAddToKeys) {
  const auto map = load(kMap);
  InputMapper m(map);
  DeviceState s;
  engine::Controls c;
  s.pad = true;
  s.pad_axis[0] = 0.05f;  // inside the dead zone
  m.map(s, h, c);
  EXPECT_EQ(c.steering, 0.0);
  s.pad_axis[0] = -0.55f;  // (0.55 - 0.1) / 0.9 = 0.5, squared 0.25
  m.map(s, h, c);
  EXPECT_NEAR(c.steering, -0.25, 1e-6);
  s.pad_axis[5] = 0.5f;  // trigger half way
  m.map(s, h, c);
  EXPECT_NEAR(c.throttle, 0.5, 1e-6);
  s.keys[kUp] = 1;  // keyboard and gamepad add up, clamped to the span
  m.map(s, h, c);
  EXPECT_DOUBLE_EQ(c.throttle, 1.0);
  s.joystick = 0;  // the wheel's brake pedal: 1 released .. -1 pressed (inverted)
  s.joy_axis[1] = 1.0f;
  m.map(s, h, c);
  EXPECT_EQ(c.brake, 0.0);
  s.joy_axis[1] = 0.0f;
  m.map(s, h, c);
  EXPECT_NEAR(c.brake, 0.5, 1e-6);
  s.joystick = -1;  // the wheel unplugged: its bindings read nothing
  m.map(s, h, c);
  EXPECT_EQ(c.brake, 0.0);
}

TEST(InputMapper, AxisValueIsAPureFunction) {
  dsl::InputBindingDesc b;
  b.invert = true;
  EXPECT_DOUBLE_EQ(play::axis_value(b, 1.0, -1.0, 1.0), -1.0);
  EXPECT_DOUBLE_EQ(play::axis_value(b, std::nan(""), -1.0, 1.0), 0.0);  // a broken device reads rest
  // a pedal reading 1 released .. -1 pressed
  EXPECT_DOUBLE_EQ(play::axis_value(b, -1.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(play::axis_value(b, 5.0, 0.0, 1.0), 0.0);  // clamped
  b.invert = false;
  b.input_lo = 0.0, b.input_hi = 1.0;  // a trigger
  EXPECT_DOUBLE_EQ(play::axis_value(b, 0.25, 0.0, 1.0), 0.25);
}

TEST(InputMapper, TheBindableControlsAreTheEnginesControls) {
  const auto fields = engine::control_fields();
  const auto bindable = dsl::bindable_controls();
  ASSERT_EQ(fields.size(), bindable.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    EXPECT_EQ(fields[i].name, bindable[i].name);
    EXPECT_EQ(fields[i].min, bindable[i].lo) << fields[i].name;
    EXPECT_EQ(fields[i].max, bindable[i].hi) << fields[i].name;
  }
}

TEST(InputMapper, TheShippedControlsFileLoads) {
  dsl::Session session;
  dsl::InputMapDesc map;
  ASSERT_TRUE(dsl::load_input_map(session, HUDSIM_CONTENT_DIR "/controls/default.controls", map))
      << session.diags.render_text();
  EXPECT_GE(map.keys.size(), 12u);
  EXPECT_GE(map.gamepad.size(), 8u);
  EXPECT_EQ(map.joysticks.size(), 1u);
  EXPECT_TRUE(map.motion.present);
  InputMapper m(map);
  DeviceState s;
  engine::Controls c;
  s.keys[kRight] = 1;
  for (int i = 0; i < 1000; ++i) m.map(s, h, c);
  EXPECT_DOUBLE_EQ(c.steering, 1.0);
}
