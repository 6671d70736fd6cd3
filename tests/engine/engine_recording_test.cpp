#include "engine/engine_recording.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>

#include "engine/engine_text.h"

namespace hudsim::engine {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_recording(text, "r.rec");
  } catch (const TextError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHeader =
    "hudsim-recording 1\n"
    "plugin engine-test-cart\n"
    "h 0.0013\n"
    "steps 10\n"
    "source test\n"
    "hash 0x00000000000000ff\n"
    "controls\n";

TEST(ControlsRecorder, KeepsOnlyChanges) {
  ControlsRecorder rec;
  rec.reserve(100);
  Controls c;
  rec.record(0, c);  // all defaults: nothing
  c.throttle = 0.5;
  rec.record(1, c);
  rec.record(2, c);  // unchanged
  c.gear_up = true;
  rec.record(3, c);
  c.gear_up = false;
  rec.record(4, c);
  c.throttle = -0.0;  // bitwise different from +0 and from 0.5
  rec.record(5, c);
  const std::vector<ControlChange> expected{{1, 1, 0.5}, {3, 7, 1.0}, {4, 7, 0.0}, {5, 1, -0.0}};
  EXPECT_EQ(rec.changes(), expected);
  EXPECT_TRUE(std::signbit(rec.changes().back().value));
  EXPECT_EQ(rec.steps_recorded(), 6);
  EXPECT_FALSE(rec.overflowed());
}

TEST(ControlsRecorder, NeverGrowsPastItsReservation) {
  ControlsRecorder rec;
  rec.reserve(1);  // room for 13 changes
  Controls c;
  for (int n = 0; n < 20; ++n) {
    c.throttle = n % 2 ? 0.25 : 0.75;
    rec.record(n, c);
  }
  EXPECT_TRUE(rec.overflowed());
  EXPECT_EQ(rec.changes().size(), 13u);
}

TEST(Recording, WriteParseRoundTripIsBitExact) {
  Recording r;
  r.plugin = "engine-test-cart";
  r.h = 0.0013;
  r.steps = 1000;
  r.source = "a test # with a hash sign\nand a newline";
  r.state_hash = 0xfedcba9876543210ull;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::int64_t n = 0; n < 1000; n += 3) r.changes.push_back({n, 1, u(rng)});
  r.changes.push_back({999, 6, -1.0});
  r.changes.push_back({999, 12, 1.0});
  const std::string text = format_recording(r);
  Recording back = parse_recording(text, "mem");
  EXPECT_EQ(back.plugin, r.plugin);
  EXPECT_EQ(back.h, r.h);
  EXPECT_EQ(back.steps, r.steps);
  EXPECT_EQ(back.source, "a test   with a hash sign and a newline");
  EXPECT_EQ(back.state_hash, r.state_hash);
  ASSERT_EQ(back.changes.size(), r.changes.size());
  for (std::size_t i = 0; i < r.changes.size(); ++i)
    EXPECT_EQ(std::memcmp(&back.changes[i].value, &r.changes[i].value, sizeof(double)), 0) << i;
  EXPECT_EQ(format_recording(back), text);  // a fixed point

  const std::string path = std::string(HUDSIM_BUILD_DIR) + "/engine_recording_test.rec";
  write_recording(r, path);
  EXPECT_EQ(load_recording(path).changes, r.changes);
  std::remove(path.c_str());
}

TEST(Recording, ReplaySourceReproducesTheRecordedControls) {
  ControlsRecorder rec;
  rec.reserve(50);
  std::vector<Controls> original;
  for (int n = 0; n < 50; ++n) {
    Controls c;
    c.throttle = (n / 7) * 0.1;
    c.steering = n % 5 == 0 ? -0.25 : 0.0;
    c.gear_select = n < 10 ? Controls::kKeepGear : 2;
    c.gear_up = n == 20;
    rec.record(n, c);
    original.push_back(c);
  }
  ReplaySource replay(rec.changes(), "mem");
  for (int pass = 0; pass < 2; ++pass) {  // a second run starts over
    for (int n = 0; n < 50; ++n) {
      Controls c;
      replay.fill(n, n * 0.001, SignalBus{}, c);
      EXPECT_EQ(c, original[n]) << "step " << n;
    }
  }
}

TEST(Recording, ErrorsGiveFileLineColumnAndMessage) {
  const std::string h = kHeader;
  EXPECT_EQ(error_of(""), "r.rec:1: error: empty file: expected 'hudsim-recording 1'");
  EXPECT_EQ(error_of("hudsim-input 1\n"), "r.rec:1:1: error: expected 'hudsim-recording 1', got 'hudsim-input'");
  EXPECT_EQ(error_of("hudsim-recording 2\n"), "r.rec:1:18: error: unsupported recording version (expected 1)");
  EXPECT_EQ(error_of("hudsim-recording 1\nplugin x\nh -1\n"), "r.rec:3:3: error: h must be a positive number of s, got '-1'");
  EXPECT_EQ(error_of("hudsim-recording 1\nplugin x\nsteps 3\n"), "r.rec:3:1: error: expected 'h', got 'steps'");
  EXPECT_EQ(error_of("hudsim-recording 1\nplugin x\nh 0.001\nsteps 1.5\n"),
            "r.rec:4:7: error: steps must be a step count, got '1.5'");
  EXPECT_EQ(error_of("hudsim-recording 1\nplugin x\nh 0.001\nsteps 2\nsource s\nhash 0xzz\n"),
            "r.rec:6:6: error: hash must be a 64-bit hex number, got '0xzz'");
  EXPECT_EQ(error_of("hudsim-recording 1\nplugin x y\n"), "r.rec:2:10: error: 'plugin' takes one value");
  EXPECT_EQ(error_of(h), "r.rec:8: error: unexpected end of file: expected 'end' (truncated recording?)");
  EXPECT_EQ(error_of(h + "3 throtle 0.5\nend\n"), "r.rec:8:3: error: unknown control 'throtle' (did you mean 'throttle'?)");
  EXPECT_EQ(error_of(h + "3 throttle 1.5\nend\n"), "r.rec:8:12: error: throttle = 1.5 is not a valid value (0..1)");
  EXPECT_EQ(error_of(h + "3 throttle nan\nend\n"), "r.rec:8:12: error: throttle = nan is not a valid value (0..1)");
  EXPECT_EQ(error_of(h + "3 gear_select 2.5\nend\n"), "r.rec:8:15: error: gear_select = 2.5 is not a valid value (-1..16)");
  EXPECT_EQ(error_of(h + "3 throttle x\nend\n"), "r.rec:8:12: error: expected a number, got 'x'");
  EXPECT_EQ(error_of(h + "10 throttle 0.5\nend\n"), "r.rec:8:1: error: step 10 is not below the recording's 10 steps");
  EXPECT_EQ(error_of(h + "5 brake 0.5\n4 brake 0.5\nend\n"),
            "r.rec:9:1: error: changes must be ordered by step, then by control, without repeats");
  EXPECT_EQ(error_of(h + "5 brake\nend\n"), "r.rec:8:1: error: expected 'STEP CONTROL VALUE' or 'end', got '5 brake'");
  EXPECT_EQ(error_of(h + "end\nmore\n"), "r.rec:9:1: error: text after 'end'");
  // A kept gear request (no request) is a valid gear value.
  EXPECT_EQ(parse_recording(h + "0 gear_select 2\n5 gear_select -2147483648\nend\n", "r").changes.size(), 2u);
}

TEST(Recording, TruncatedFilesNeverCrash) {
  Recording r;
  r.plugin = "p";
  r.h = 0.001;
  r.steps = 5;
  r.changes = {{0, 1, 0.5}, {4, 7, 1.0}};
  const std::string text = format_recording(r);
  int errors = 0;
  for (std::size_t n = 0; n < text.size(); ++n) {
    try {
      parse_recording(text.substr(0, n), "t");
    } catch (const TextError&) {
      ++errors;
    }
  }
  EXPECT_EQ(errors, static_cast<int>(text.size()) - 1);  // only the prefix missing the final '\n' parses
}

}  // namespace
}  // namespace hudsim::engine
