#include "engine/engine_input.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/engine_text.h"

namespace hudsim::engine {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_input_table(text, "in.csv");
  } catch (const TextError& e) {
    return e.what();
  }
  return "(no error)";
}

Controls sample(InputFileSource& s, double t) {
  Controls c;
  s.fill(0, t, SignalBus{}, c);
  return c;
}

TEST(InputFile, ParsesHeaderRowsCommentsAndHold) {
  InputTable t = parse_input_table(
      "# a drive\n"
      "hold = linear\n"
      "\n"
      "t, throttle, gear_select , parking_brake  # columns\r\n"
      "0, 0, 1, 1\n"
      "2.5, 0.5, 2, 0\n",
      "in.csv");
  EXPECT_EQ(t.hold, HoldMode::kLinear);
  ASSERT_EQ(t.fields.size(), 3u);
  EXPECT_EQ(control_fields()[t.fields[0]].name, "throttle");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.times[1], 2.5);
  EXPECT_EQ(t.value(1, 0), 0.5);
  EXPECT_EQ(t.value(1, 1), 2.0);
}

TEST(InputFile, StepAndLinearHold) {
  const char* rows = "t,throttle,steering,gear_select\n1,0,0,1\n3,1,-1,2\n";
  InputFileSource step(parse_input_table(rows, "s.csv"));
  InputFileSource linear(parse_input_table(std::string("hold = linear\n") + rows, "l.csv"));
  // Before the first row the first row holds.
  EXPECT_EQ(sample(step, 0.0).throttle, 0.0);
  EXPECT_EQ(sample(step, 0.0).gear_select, 1);
  EXPECT_EQ(sample(step, 2.0).throttle, 0.0);
  EXPECT_EQ(sample(step, 3.0).throttle, 1.0);
  EXPECT_EQ(sample(step, 99.0).steering, -1.0);  // after the last row the last row holds

  EXPECT_EQ(sample(linear, 0.5).throttle, 0.0);
  EXPECT_DOUBLE_EQ(sample(linear, 1.5).throttle, 0.25);
  EXPECT_DOUBLE_EQ(sample(linear, 2.0).steering, -0.5);
  EXPECT_EQ(sample(linear, 2.0).gear_select, 1);  // gears never interpolate
  EXPECT_EQ(sample(linear, 3.0).throttle, 1.0);
  EXPECT_EQ(sample(linear, 5.0).throttle, 1.0);
  // Controls without a column keep their defaults.
  EXPECT_EQ(sample(linear, 2.0).brake, 0.0);
  EXPECT_TRUE(sample(linear, 2.0).four_wheel_drive);
}

TEST(InputFile, EdgesFireOnceWhenTheirRowBecomesActive) {
  InputFileSource s(parse_input_table("t,gear_up\n0,0\n0.01,1\n0.0105,0\n0.02,1\n", "e.csv"));
  const double h = 0.0013;
  int ups = 0;
  std::int64_t first = -1;
  for (std::int64_t n = 0; n < 100; ++n) {
    Controls c;
    s.fill(n, static_cast<double>(n) * h, SignalBus{}, c);
    if (c.gear_up) {
      ++ups;
      if (first < 0) first = n;
    }
  }
  EXPECT_EQ(ups, 2);     // the row at 0.01 s lasts less than one step, and still fires once
  EXPECT_EQ(first, 8);   // first step with n h >= 0.01
}

TEST(InputFile, ErrorsGiveFileLineColumnAndMessage) {
  EXPECT_EQ(error_of(""), "in.csv:1: error: no header: expected a line 't, <control>, ...'");
  EXPECT_EQ(error_of("# only a comment\n"), "in.csv:2: error: no header: expected a line 't, <control>, ...'");
  EXPECT_EQ(error_of("time,throttle\n0,1\n"), "in.csv:1:1: error: the header must start with 't' (time in s), got 'time'");
  EXPECT_EQ(error_of("t\n0\n"),
            "in.csv:1:1: error: the header names no control (known: steering, throttle, brake, clutch, loader_lift, "
            "loader_tilt, gear_select, gear_up, gear_down, parking_brake, diff_lock, four_wheel_drive, alarm_ack)");
  EXPECT_EQ(error_of("t, throtle\n"), "in.csv:1:4: error: unknown control 'throtle' (did you mean 'throttle'?)");
  EXPECT_EQ(error_of("t,brake,brake\n"), "in.csv:1:9: error: duplicate column 'brake'");
  EXPECT_EQ(error_of("t,brake,\n"), "in.csv:1:9: error: empty column name");
  EXPECT_EQ(error_of("t,brake\n"), "in.csv:2: error: no data rows after the header");
  EXPECT_EQ(error_of("t,brake\n0,1\n1\n"), "in.csv:3:2: error: expected 2 fields (as in the header), got 1");
  EXPECT_EQ(error_of("t,brake\n0,1,2\n"), "in.csv:2:5: error: expected 2 fields (as in the header), got 3");
  EXPECT_EQ(error_of("t,brake\n0, abc\n"), "in.csv:2:4: error: expected a number for 'brake', got 'abc'");
  EXPECT_EQ(error_of("t,brake\n0,\n"), "in.csv:2:3: error: missing value for 'brake'");
  EXPECT_EQ(error_of("t,brake\n0,nan\n"), "in.csv:2:3: error: 'nan' is not a finite number ('brake')");
  EXPECT_EQ(error_of("t,throttle\n0,1.5\n"), "in.csv:2:3: error: throttle = 1.5 is outside 0..1");
  EXPECT_EQ(error_of("t,steering\n0,-2\n"), "in.csv:2:3: error: steering = -2 is outside -1..1");
  EXPECT_EQ(error_of("t,gear_select\n0,1.5\n"), "in.csv:2:3: error: gear_select must be an integer in -1..16, got '1.5'");
  EXPECT_EQ(error_of("t,diff_lock\n0,2\n"), "in.csv:2:3: error: diff_lock must be 0 or 1, got '2'");
  EXPECT_EQ(error_of("t,brake\n1,0\n1,1\n"), "in.csv:3:1: error: time 1 does not increase (the previous row is at 1)");
  EXPECT_EQ(error_of("t,brake\n-1,0\n"), "in.csv:2:1: error: time -1 is negative");
  EXPECT_EQ(error_of("t,brake\ninf,0\n"), "in.csv:2:1: error: time 'inf' is not finite");
  EXPECT_EQ(error_of("t,brake\nx,0\n"), "in.csv:2:1: error: expected a time in s, got 'x'");
  EXPECT_EQ(error_of("hold = cubic\nt,brake\n0,0\n"), "in.csv:1:8: error: unknown hold mode 'cubic' (expected 'step' or 'linear')");
  EXPECT_EQ(error_of("mode = step\n"), "in.csv:1:1: error: unknown setting 'mode' (expected 'hold')");
  EXPECT_EQ(error_of("hold = step\nhold = linear\n"), "in.csv:2:1: error: 'hold' is set twice");
  EXPECT_EQ(error_of(std::string_view("t,brake\n0,\0\n", 12)), "in.csv:2:3: error: unexpected NUL byte (binary file?)");
}

TEST(InputFile, EveryPrefixAndMangledVariantHasTheOutcomeDerivedByHand) {
  // Every prefix of a valid file, and two mangled variants of it. Expected by hand: a prefix
  // parses exactly when its lines after the header are complete data rows (the last one may lack
  // its newline) and there is at least one; it then holds those rows. Replacing the last
  // character by ',' (variant 1) always leaves an extra empty field, an empty column name or a
  // bad token, and a 0xff byte (variant 2, on top of variant 1) is in no valid token: both fail
  // with a located error.
  const std::string good = "hold = linear\nt, throttle, brake, gear_up\n0, 0.1, 0, 0\n1.5, 0.2, 1, 1\n";
  const std::string rows[2] = {"0, 0.1, 0, 0", "1.5, 0.2, 1, 1"};
  const std::size_t data_start = good.find("0, 0.1");
  int parsed = 0, failed = 0;
  for (std::size_t n = 0; n <= good.size(); ++n) {
    std::string text = good.substr(0, n);
    // the hand-derived outcome of the unmangled prefix
    std::size_t expected_rows = 0;
    bool expect_ok = false;
    if (n >= data_start) {
      const std::string data = text.substr(data_start);
      const std::size_t nl = data.find('\n');
      const std::string first = data.substr(0, nl), rest = nl == std::string::npos ? "" : data.substr(nl + 1);
      const std::string second = rest.substr(0, rest.find('\n'));
      expect_ok = first == rows[0] && (second.empty() || second == rows[1]);
      expected_rows = second.empty() ? 1 : 2;
    }
    for (int variant = 0; variant < 3; ++variant) {
      if (variant == 1 && n > 0) text[n - 1] = ',';
      if (variant == 2 && n > 0) text[n / 2] = '\xff';
      const bool ok = variant == 0 ? expect_ok : false;
      try {
        const InputTable t = parse_input_table(text, "g.csv");
        ++parsed;
        ASSERT_TRUE(ok) << "variant " << variant << " parsed: '" << text << "'";
        EXPECT_EQ(t.hold, HoldMode::kLinear);
        ASSERT_EQ(t.rows(), expected_rows) << text;
        ASSERT_EQ(t.fields.size(), 3u);
        EXPECT_EQ(t.times[0], 0.0);
        EXPECT_EQ(t.value(0, 0), 0.1);
        if (expected_rows == 2) {
          EXPECT_EQ(t.times[1], 1.5);
          EXPECT_EQ(t.value(1, 0), 0.2);
          EXPECT_EQ(t.value(1, 2), 1.0);
        }
      } catch (const TextError& e) {
        ++failed;
        EXPECT_FALSE(ok) << "variant " << variant << " failed: '" << text << "': " << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("g.csv:", 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find(": error: "), std::string::npos) << e.what();
      }
    }
  }
  // four prefixes parse: the first row with or without its newline, both rows with or without
  EXPECT_EQ(parsed, 4);
  EXPECT_EQ(parsed + failed, 3 * static_cast<int>(good.size() + 1));
}

TEST(InputFile, MissingFileIsAClearError) {
  try {
    load_input_table("/nonexistent/drive.csv");
    FAIL();
  } catch (const TextError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/drive.csv: error: cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace hudsim::engine

namespace hudsim::engine {
namespace {

TEST(InputFile, TheShippedExampleParses) {
  InputTable t = load_input_table(std::string(HUDSIM_CONTENT_DIR) + "/inputs/engine_test_drive.csv");
  EXPECT_EQ(t.rows(), 11u);
  EXPECT_EQ(t.fields.size(), 5u);
  EXPECT_EQ(t.hold, HoldMode::kLinear);
  EXPECT_EQ(t.times.back(), 20.0);
}

}  // namespace
}  // namespace hudsim::engine
