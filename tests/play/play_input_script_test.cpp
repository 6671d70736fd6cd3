// Input scripts: the format's errors are located (file:line:col), and the events reach the controls
// through the mapping at the first step at or after their time.
#include "tools/play/play_input_script.h"

#include <gtest/gtest.h>

#include "dsl/dsl.h"
#include "engine/engine_text.h"

using namespace hudsim;

namespace {

std::string error_of(const std::string& text) {
  try {
    play::parse_input_script(text, "s.script");
  } catch (const engine::TextError& e) {
    return e.what();
  }
  return "no error";
}

dsl::InputMapDesc keyboard_map() {
  dsl::Session session;
  session.set_filesystem(false);
  session.add_virtual_file("k.controls", R"(hudsim 1 controls
controls "k" {
  key Up { control = throttle  value = 1 }
  key E  { control = gear_up }
  gamepad { axis leftx { control = steering } }
}
)");
  dsl::InputMapDesc map;
  EXPECT_TRUE(dsl::load_input_map(session, "k.controls", map)) << session.diags.render_text();
  return map;
}

}  // namespace

TEST(InputScript, ParsesEveryEvent) {
  const auto s = play::parse_input_script(
      "# a demo\n0 key Up down\n1.5 key Up up  # released\n2 key E press\n2 pad axis leftx -0.5\n"
      "2.5 pad button a press\n3 joy axis 1 0.25\n3 joy button 4 down\n4 camera chase\n6 quit\n",
      "s.script");
  ASSERT_EQ(s.events.size(), 9u);
  EXPECT_EQ(s.events[0].code, 82);
  EXPECT_EQ(s.events[1].act, play::ScriptEvent::Act::up);
  EXPECT_EQ(s.events[3].kind, play::ScriptEvent::Kind::pad_axis);
  EXPECT_EQ(s.events[3].value, -0.5);
  EXPECT_EQ(s.events[4].code, 0);  // SDL's button a
  EXPECT_EQ(s.events[6].code, 4);
  EXPECT_EQ(s.events[7].camera, "chase");
  EXPECT_EQ(s.quit_time(), 6.0);
}

TEST(InputScript, BadLinesAreLocated) {
  EXPECT_EQ(error_of("0 key Up down\nx key Up up\n"), "s.script:2:1: error: expected a time in s, got 'x'");
  EXPECT_EQ(error_of("1 key Up down\n0.5 key Up up\n"),
            "s.script:2:1: error: time 0.5 is before the previous event's (1)");
  EXPECT_EQ(error_of("0 key Upp down\n"), "s.script:1:7: error: unknown key 'Upp' (did you mean 'Up'?)");
  EXPECT_EQ(error_of("0 key Up held\n"), "s.script:1:10: error: expected down, up or press, got 'held'");
  EXPECT_EQ(error_of("0 pad axis leftx 2\n"), "s.script:1:18: error: an axis value 2 is outside -1..1");
  EXPECT_EQ(error_of("0 pad stick leftx 1\n"), "s.script:1:7: error: expected axis or button, got 'stick'");
  EXPECT_EQ(error_of("0 camera driver\n"), "s.script:1:10: error: unknown camera 'driver' (the cameras: cabin, chase, top)");
  EXPECT_EQ(error_of("0 jump\n"), "s.script:1:3: error: unknown event 'jump' (the events: key, pad, joy, camera, quit)");
  EXPECT_EQ(error_of("0 quit now\n"), "s.script:1:8: error: unexpected 'now' after the event 'TIME quit'");
  EXPECT_EQ(error_of("0 key Up\n"), "s.script:1:9: error: incomplete event: expected 'TIME key NAME down|up|press'");
  EXPECT_EQ(error_of("# nothing\n"), "s.script: error: no events (expected lines 'TIME key NAME down', ...)");
}

TEST(InputScript, EventsApplyAtTheFirstStepAtOrAfterTheirTime) {
  const auto map = keyboard_map();
  const auto script = play::parse_input_script("0.01 key Up down\n0.02 key Up up\n0.03 key E press\n0.03 pad axis leftx 0.5\n",
                                               "s.script");
  const double h = 0.0013;
  play::ScriptInputSource src(script, map, h);
  engine::SignalBus bus;
  engine::Controls c;
  int throttle_steps = 0, ups = 0;
  double steering = 0;
  for (int n = 0; n < 40; ++n) {
    src.fill(n, n * h, bus, c);
    throttle_steps += c.throttle > 0;
    ups += c.gear_up;
    steering = c.steering;
  }
  // held from step 8 (10.4 ms) to step 15 (19.5 ms): steps 8..15
  EXPECT_EQ(throttle_steps, 8);
  EXPECT_EQ(ups, 1);
  EXPECT_DOUBLE_EQ(steering, 0.5);
  // A new run (step 0 again) starts the script over: the same controls at the same steps.
  int again = 0;
  for (int n = 0; n < 40; ++n) {
    src.fill(n, n * h, bus, c);
    again += c.throttle > 0;
  }
  EXPECT_EQ(again, 8);
}
