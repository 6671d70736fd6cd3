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
  EXPECT_EQ(error_of("hudsim-recording 3\n"), "r.rec:1:18: error: unsupported recording version (expected 1 or 2)");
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

// Version 2: what the run depended on and a signal trace, read back exactly.
Recording v2_recording() {
  Recording r;
  r.plugin = "p";
  r.h = 0.001;
  r.steps = 300;
  r.source = "content/scenarios/default.scenario";
  r.state_hash = 0x1234;
  r.program = "0.1 (git abc1234-dirty)";
  r.build = "x86-64-v3 g++ 12.2.0";
  r.content = {{"default.scenario", 0x0123456789abcdefull}, {"../machines/my tractor.machine", 42}};
  r.changes = {{0, 1, 0.5}, {250, 7, 1.0}};
  r.trace.every = 100;
  r.trace.names = {"engine.speed", "bucket.height"};
  r.trace.steps = {100, 200, 300};
  r.trace.values = {1.0 / 3.0, -0.0, 2e-300, 1e300, std::nan(""), 7};
  return r;
}

TEST(RecordingV2, ContentBuildAndTraceRoundTrip) {
  const Recording r = v2_recording();
  const std::string text = format_recording(r);
  EXPECT_EQ(text.rfind("hudsim-recording 2\n", 0), 0u);
  const Recording back = parse_recording(text, "v2.rec");
  EXPECT_EQ(back.version, 2);
  EXPECT_EQ(back.program, r.program);
  EXPECT_EQ(back.build, r.build);
  EXPECT_EQ(back.content, r.content);
  EXPECT_EQ(back.trace.every, 100);
  EXPECT_EQ(back.trace.names, r.trace.names);
  EXPECT_EQ(back.trace.steps, r.trace.steps);
  ASSERT_EQ(back.trace.values.size(), r.trace.values.size());
  EXPECT_EQ(std::memcmp(back.trace.values.data(), r.trace.values.data(), r.trace.values.size() * sizeof(double)), 0);
  EXPECT_EQ(format_recording(back), text);
}

TEST(RecordingV2, VersionOneIsStillRead) {
  const Recording r = parse_recording(std::string(kHeader) + "3 throttle 0.5\nend\n", "v1.rec");
  EXPECT_EQ(r.version, 1);
  EXPECT_TRUE(r.content.empty());
  EXPECT_TRUE(r.trace.empty());
  EXPECT_EQ(r.changes.size(), 1u);
  // A version 1 file has no trace section.
  EXPECT_EQ(error_of(std::string(kHeader) + "end\ntrace 1 a\nend\n"), "r.rec:9:1: error: text after 'end'");
}

TEST(RecordingV2, ErrorsAreLocated) {
  const std::string head = "hudsim-recording 2\nplugin p\nh 0.001\nsteps 10\nsource s\nhash 0x1\nprogram 0.1\nbuild b\n";
  EXPECT_EQ(error_of(head + "content 0xzz a.machine\n"), "r.rec:9:9: error: hash must be a 64-bit hex number, got '0xzz'");
  EXPECT_EQ(error_of(head + "content 0x1\n"), "r.rec:9:1: error: expected 'content HASH PATH'");
  EXPECT_EQ(error_of(head + "bogus\n"), "r.rec:9:1: error: expected 'content or controls', got 'bogus'");
  EXPECT_EQ(error_of("hudsim-recording 2\nplugin p\nh 0.001\nsteps 10\nsource s\nhash 0x1\ncontrols\n"),
            "r.rec:7:1: error: expected 'program', got 'controls'");
  const std::string c = head + "controls\nend\n";
  EXPECT_EQ(error_of(c + "trace 0 a\n"), "r.rec:11:7: error: the trace's period must be a step count from 1 to 10, got '0'");
  EXPECT_EQ(error_of(c + "trace 5 a a\n"), "r.rec:11:11: error: signal 'a' appears twice in the trace");
  EXPECT_EQ(error_of(c + "trace 5 a b\n5 1\n"), "r.rec:12:1: error: expected a step and 2 values or 'end', got 2 fields");
  EXPECT_EQ(error_of(c + "trace 5 a\n11 1\n"), "r.rec:12:1: error: expected a step count from 0 to 10, got '11'");
  EXPECT_EQ(error_of(c + "trace 5 a\n5 1\n5 2\n"), "r.rec:13:1: error: trace rows must be ordered by step, without repeats");
  EXPECT_EQ(error_of(c + "trace 5 a\n5 x\n"), "r.rec:12:3: error: expected a number, got 'x'");
  EXPECT_EQ(error_of(c + "trace 5 a\n5 1\n"), "r.rec:13: error: unexpected end of file: expected the trace's 'end' (truncated recording?)");
  EXPECT_EQ(error_of(c + "trace 5 a\nend\nx\n"), "r.rec:13:1: error: text after the trace's 'end'");
  EXPECT_EQ(error_of(c + "stuff\n"), "r.rec:11:1: error: expected 'trace' or the end of the file after 'end'");
}

// A file claiming 2^40 steps is refused before anything is reserved for them.
TEST(RecordingV2, HugeStepCountsAreRefused) {
  EXPECT_EQ(error_of("hudsim-recording 2\nplugin p\nh 0.0013\nsteps 1099511627776\n"),
            "r.rec:4:7: error: steps 1099511627776 at h = 0.0013 s are 3.97e+05 h of simulated time; a recording holds at most 48 h");
  EXPECT_EQ(error_of("hudsim-recording 2\nplugin p\nh 0.0013\nsteps 1099511627777\n"),
            "r.rec:4:7: error: steps must be a step count, got '1099511627777'");
}

// 2^40 steps of a tiny h stay under 48 h: the step is bounded like a mechanism's, and a trace that
// ends long before the claimed last step gives the claim away (the file bounds the run).
TEST(RecordingV2, ClaimsBeyondTheFileAreRefused) {
  EXPECT_EQ(error_of("hudsim-recording 2\nplugin p\nh 1e-9\n"),
            "r.rec:3:3: error: h = 1e-9 s is outside the steps a machine may take (1e-07 s to 1 s)");
  EXPECT_EQ(error_of("hudsim-recording 2\nplugin p\nh 1e300\n"),
            "r.rec:3:3: error: h = 1e300 s is outside the steps a machine may take (1e-07 s to 1 s)");
  const std::string head = "hudsim-recording 2\nplugin p\nh 1.5e-7\nsteps 1099511627776\nsource s\nhash 0x1\nprogram 0.1\nbuild b\n";
  EXPECT_EQ(error_of(head + "controls\nend\ntrace 300000 a\n300000 1\n600000 2\nend\n"),
            "r.rec:11:1: error: the trace ends at step 600000 (a row every 300000 steps), but the header claims "
            "1099511627776 steps; a recording's trace runs to its last step");
  // A trace to the last step is consistent (the last row may be up to one period before it).
  const Recording r = parse_recording("hudsim-recording 2\nplugin p\nh 0.001\nsteps 250\nsource s\nhash 0x1\nprogram 0.1\n"
                                      "build b\ncontrols\nend\ntrace 100 a\n100 1\n200 2\nend\n",
                                      "r.rec");
  EXPECT_EQ(r.steps, 250);
}

TEST(RecordingV2, TruncatedFilesNeverCrash) {
  const std::string text = format_recording(v2_recording());
  int parsed = 0;
  for (std::size_t n = 0; n < text.size(); ++n) {
    try {
      parse_recording(text.substr(0, n), "t");
      ++parsed;
    } catch (const TextError&) {
    }
  }
  // The prefixes that end right after the controls' "end" (with or without its newline) and the
  // whole file without its last newline are complete recordings.
  EXPECT_EQ(parsed, 3);
  // Random bytes: an error, never a crash.
  std::mt19937 rng(3);
  for (int k = 0; k < 2000; ++k) {
    std::string t = text;
    for (int m = 0; m < 3; ++m) t[rng() % t.size()] = static_cast<char>(rng() % 128);
    try {
      parse_recording(t, "fuzz");
    } catch (const TextError&) {
    }
  }
}

}  // namespace
}  // namespace hudsim::engine
