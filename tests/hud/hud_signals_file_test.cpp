// Signals files: CSV and JSON frames, units in CSV headers, and the errors with file:line:col.
#include "hud/hud_signals_file.h"

#include <gtest/gtest.h>

#include "hud_test_layouts.h"

namespace hudsim::hud::testing {
namespace {

HudModel model() {
  dsl::HudLayout L;
  L.gauges.push_back(tachometer({0.2, 0.5}, 0.3));
  L.gauges.push_back(weight_digital({0.7, 0.5}, 0.1));
  return HudModel(L);
}

std::string error_of(const HudModel& m, const std::string& text) {
  try {
    read_signals(m, "s.csv", text);
  } catch (const SignalsFileError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SignalsFile, CsvWithUnitsInTheHeader) {
  HudModel m = model();
  auto rows = read_signals(m, "s.csv", "# a comment\ntime, engine.speed [rpm], bucket.mass\n0, 1500, 0\n0.5, 600, 450\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 4);
  EXPECT_DOUBLE_EQ(rows[1].time, 0.5);
  EXPECT_NEAR(rows[0].values[static_cast<std::size_t>(m.slot("engine.speed"))], 1500 * kRpm, 1e-12);
  EXPECT_DOUBLE_EQ(rows[1].values[static_cast<std::size_t>(m.slot("bucket.mass"))], 450.0);
}

TEST(SignalsFile, JsonFrames) {
  HudModel m = model();
  auto rows = read_signals(m, "s.json", "[ {\"time\": 0, \"engine.speed\": 100.5},\n  {\"time\": 1.5, \"bucket.mass\": 2e2} ]");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].values[static_cast<std::size_t>(m.slot("engine.speed"))], 100.5);
  EXPECT_DOUBLE_EQ(rows[1].time, 1.5);
  EXPECT_DOUBLE_EQ(rows[1].values[static_cast<std::size_t>(m.slot("bucket.mass"))], 200.0);
  EXPECT_EQ(rows[1].line, 2);
}

TEST(SignalsFile, UnknownSignalNamesFileLineColumnAndSuggestion) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "time, engine.sped\n0, 1\n"),
            "s.csv:1:7: error: unknown signal 'engine.sped'; did you mean 'engine.speed'? (the layout reads: time, "
            "engine.speed, bucket.mass)");
  try {
    read_signals(m, "s.json", "[{\"time\": 0},\n {\"time\": 1, \"fuel.level\": 3}]");
    FAIL();
  } catch (const SignalsFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.json:2:14: error: unknown signal 'fuel.level'", 0), 0u) << e.what();
  }
}

// A known signal (a sensor of the input's machine) the layout does not draw: ignored, with a note at its
// column; a name that is no signal at all stays an error, with a suggestion among both.
TEST(SignalsFile, KnownSignalTheLayoutDoesNotDrawIsANote) {
  HudModel m = model();
  const std::vector<std::string> known{"engine.speed", "bucket.mass", "vehicle.speed", "cabin.roll"};
  std::vector<std::string> notes;
  auto rows = read_signals(m, "s.csv", "time, vehicle.speed [km/h], bucket.mass\n0, 12, 450\n1, 14, 460\n", known, &notes);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].values[static_cast<std::size_t>(m.slot("bucket.mass"))], 460.0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "s.csv:1:7: note: 'vehicle.speed' is not drawn by this layout; ignored");
  notes.clear();
  rows = read_signals(m, "s.json", "[{\"time\": 0, \"cabin.roll\": 0.1},\n {\"time\": 1, \"cabin.roll\": 0.2}]", known, &notes);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(notes.size(), 1u) << "noted once, not per frame";
  EXPECT_EQ(notes[0], "s.json:1:14: note: 'cabin.roll' is not drawn by this layout; ignored");
  try {
    read_signals(m, "s.csv", "time, cabin.rol\n0, 1\n", known, &notes);
    FAIL();
  } catch (const SignalsFileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.csv:1:7: error: unknown signal 'cabin.rol'; did you mean 'cabin.roll'? (the layout reads: time, "
              "engine.speed, bucket.mass)");
  }
}

// Frames are named by their time: sortable up to 9999.999 s, repeats numbered.
// A column's unit must have its signal's dimension: the sensors' (when given), else the display unit
// of the gauge that shows it; the time column's is a time.
TEST(SignalsFile, AUnitOfAnotherDimensionIsAnError) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "time, engine.speed [kg]\n0, 1\n"),
            "s.csv:1:7: error: 'engine.speed' is angular velocity, but the unit 'kg' is mass");
  EXPECT_EQ(error_of(m, "time [m], engine.speed\n0, 1\n"), "s.csv:1:1: error: 'time' is time, but the unit 'm' is length");
  const SignalDims sensors{{"bucket.mass", dsl::dims::mass}};
  try {
    read_signals(m, "s.csv", "time, bucket.mass [km/h]\n0, 1\n", {}, nullptr, &sensors);
    FAIL();
  } catch (const SignalsFileError& e) {
    EXPECT_STREQ(e.what(), "s.csv:1:7: error: 'bucket.mass' is mass, but the unit 'km/h' is velocity");
  }
  EXPECT_NO_THROW(read_signals(m, "s.csv", "time [min], engine.speed [rad/s], bucket.mass [t]\n0, 1, 2\n"));
}

TEST(SignalsFile, ADuplicatedColumnIsAnError) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "time, engine.speed, bucket.mass, engine.speed [rpm]\n0, 1, 2, 3\n"),
            "s.csv:1:34: error: column 'engine.speed [rpm]' gives the same signal as column 7 ('engine.speed')");
  EXPECT_EQ(error_of(m, "time, time\n0, 1\n"), "s.csv:1:7: error: column 'time' gives the same signal as column 1 ('time')");
  try {
    read_signals(m, "s.json", "[{\"time\": 0, \"bucket.mass\": 1, \"bucket.mass\": 2}]");
    FAIL();
  } catch (const SignalsFileError& e) {
    EXPECT_STREQ(e.what(), "s.json:1:32: error: \"bucket.mass\" appears twice in one frame (first at s.json:1:14)");
  }
}

TEST(SignalsFile, AValueOverflowingInSiIsAnError) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "time, bucket.mass [t]\n0, 1e306\n"),
            "s.csv:2:4: error: '1e306' overflows when converted to SI (the largest value is about 1.8e308)");
  EXPECT_EQ(error_of(m, "time [h], bucket.mass\n1e305, 1\n"),
            "s.csv:2:1: error: '1e305' overflows when converted to SI (the largest value is about 1.8e308)");
}

TEST(SignalsFile, FrameNamesFollowTheTime) {
  EXPECT_EQ(frame_file_name(12.5), "frame_t0012.500s.png");
  EXPECT_EQ(frame_file_name(0.0), "frame_t0000.000s.png");
  EXPECT_EQ(frame_file_name(-0.0001), "frame_t0000.000s.png");
  EXPECT_EQ(frame_file_name(1234.5678), "frame_t1234.568s.png");
  EXPECT_EQ(frame_file_name(-1.0), "frame_t-001.000s.png");
  EXPECT_EQ(frame_file_name(12.5, 1), "frame_t0012.500s_2.png");
  EXPECT_LT(frame_file_name(9.5), frame_file_name(10.0));
  EXPECT_LT(frame_file_name(999.999), frame_file_name(1000.0));
  EXPECT_LT(frame_file_name(12.5), frame_file_name(12.5, 1));
}

TEST(SignalsFile, BadRowsAreErrors) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "engine.speed\n1\n"), "s.csv:1:1: error: the header has no 'time' column");
  EXPECT_EQ(error_of(m, "time, bucket.mass\n0, 1, 2\n"), "s.csv:2:1: error: 3 values, the header has 2 columns");
  EXPECT_EQ(error_of(m, "time, bucket.mass\n0, heavy\n"), "s.csv:2:4: error: 'heavy' is not a number");
  EXPECT_EQ(error_of(m, "time, bucket.mass [furlong]\n"), "s.csv:1:7: error: unknown unit 'furlong'");
  EXPECT_EQ(error_of(m, ""), "s.csv:1:1: error: the signals file is empty");
  try {
    read_signals(m, "s.json", "[{\"time\": 0, \"bucket.mass\": }]");
    FAIL();
  } catch (const SignalsFileError& e) {
    EXPECT_EQ(std::string(e.what()), "s.json:1:29: error: expected a number");
  }
}

// A finite value that its column's unit makes infinite (found by signals_fuzz) is an error, not a
// frame at t = inf.
TEST(SignalsFile, AValueThatOverflowsInSiUnitsIsAnError) {
  HudModel m = model();
  EXPECT_EQ(error_of(m, "time [h], engine.speed\n0, 5\n1e306, 5\n"),
            "s.csv:3:1: error: '1e306' overflows when converted to SI (the largest value is about 1.8e308)");
  try {
    read_signals(m, "s.json", "[{\"time\": 0, \"engine.speed [rpm]\": 1e308}]");
    read_signals(m, "s.json", "[{\"time [h]\": 1e306}]");
    ADD_FAILURE() << "no error";
  } catch (const SignalsFileError& e) {
    EXPECT_EQ(std::string(e.what()), "s.json:1:3: error: 'time [h]' overflows when converted to SI (the largest value is about 1.8e308)");
  }
}

}  // namespace
}  // namespace hudsim::hud::testing
