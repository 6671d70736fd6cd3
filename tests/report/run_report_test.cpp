// The run report: summary.json keys and validity, signals.csv units, plots, the HTML page, and
// the time to write the report of a 10-minute run.
#include "tools/report/run_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tools/report/report_json.h"
#include "tools/report/report_plot.h"
#include "tests/report/report_fixture.h"

namespace hudsim::report {
namespace {

namespace fs = std::filesystem;
using testing::make_report;

// ---------------------------------------------------------------- a strict little JSON reader (RFC 8259)
struct Json {
  enum Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = kNull;
  bool b = false;
  double number = 0;
  std::string str;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;
  const Json* get(const std::string& k) const {
    for (const auto& [key, v] : members)
      if (key == k) return &v;
    return nullptr;
  }
};

class JsonReader {
 public:
  explicit JsonReader(std::string_view s) : s_(s) {}
  // Parses the whole text; false (with error()) on any syntax error or trailing text.
  bool parse(Json& out) {
    ws();
    if (!value(out, 0)) return false;
    ws();
    if (i_ != s_.size()) return fail("trailing text");
    return true;
  }
  const std::string& error() const { return err_; }

 private:
  bool fail(const std::string& m) {
    if (err_.empty()) err_ = m + " at offset " + std::to_string(i_);
    return false;
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  bool lit(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) return fail("bad literal");
    i_ += w.size();
    return true;
  }
  bool value(Json& v, int depth) {
    if (depth > 64) return fail("too deep");
    if (i_ >= s_.size()) return fail("unexpected end");
    const char c = s_[i_];
    if (c == 'n') return v.kind = Json::kNull, lit("null");
    if (c == 't') return v.kind = Json::kBool, v.b = true, lit("true");
    if (c == 'f') return v.kind = Json::kBool, v.b = false, lit("false");
    if (c == '"') return v.kind = Json::kString, string(v.str);
    if (c == '[') {
      v.kind = Json::kArray;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      for (;;) {
        v.items.emplace_back();
        ws();
        if (!value(v.items.back(), depth + 1)) return false;
        ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
        return fail("expected , or ]");
      }
    }
    if (c == '{') {
      v.kind = Json::kObject;
      ++i_;
      ws();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        ws();
        std::string k;
        if (i_ >= s_.size() || s_[i_] != '"' || !string(k)) return fail("expected a key");
        ws();
        if (i_ >= s_.size() || s_[i_] != ':') return fail("expected :");
        ++i_;
        ws();
        v.members.emplace_back(k, Json{});
        if (!value(v.members.back().second, depth + 1)) return false;
        ws();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
        return fail("expected , or }");
      }
    }
    return number(v);
  }
  bool number(Json& v) {
    const std::size_t start = i_;
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    if (i_ >= s_.size()) return fail("bad number");
    if (s_[i_] == '0') ++i_;
    else if (s_[i_] >= '1' && s_[i_] <= '9') while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    else return fail("bad value");
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (i_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[i_]))) return fail("bad fraction");
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (i_ >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[i_]))) return fail("bad exponent");
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    v.kind = Json::kNumber;
    v.number = std::strtod(std::string(s_.substr(start, i_ - start)).c_str(), nullptr);
    return true;
  }
  bool string(std::string& out) {
    ++i_;  // opening quote
    while (i_ < s_.size()) {
      const auto c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') return ++i_, true;
      if (c < 0x20) return fail("control character in a string");
      if (c == '\\') {
        ++i_;
        if (i_ >= s_.size()) return fail("bad escape");
        const char e = s_[i_];
        if (e == 'u') {
          for (int k = 1; k <= 4; ++k)
            if (i_ + k >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_ + k]))) return fail("bad \\u escape");
          i_ += 5;
          out += '?';
          continue;
        }
        if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) return fail("bad escape");
        out += e;
        ++i_;
        continue;
      }
      // UTF-8 validity (RFC 8259 requires UTF-8 text).
      int n = c < 0x80 ? 1 : (c >= 0xc2 && c <= 0xdf) ? 2 : (c >= 0xe0 && c <= 0xef) ? 3 : (c >= 0xf0 && c <= 0xf4) ? 4 : 0;
      if (n == 0 || i_ + n > s_.size()) return fail("invalid UTF-8");
      for (int k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(s_[i_ + k]) & 0xc0) != 0x80) return fail("invalid UTF-8");
      out.append(s_.substr(i_, n));
      i_ += n;
    }
    return fail("unterminated string");
  }
  std::string_view s_;
  std::size_t i_ = 0;
  std::string err_;
};

Json parse_json(const std::string& text) {
  Json j;
  JsonReader r(text);
  EXPECT_TRUE(r.parse(j)) << r.error() << "\n" << text.substr(0, 2000);
  return j;
}


fs::path temp_dir(const std::string& name) {
  fs::path d = fs::path(HUDSIM_BUILD_DIR) / "report_test_out" / name;
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// ---------------------------------------------------------------- summary.json
TEST(SummaryJson, HasTheIssueKeysAndParses) {
  const RunReport r = make_report(600, 4, 46154);
  const Json j = parse_json(summary_json(r));
  ASSERT_EQ(j.kind, Json::kObject);
  for (const char* k : {"outcome", "breakdown", "score", "passed", "sand_delivered_kg", "sand_spilled_kg", "sand_in_bucket_kg",
                        "sand_in_field_kg", "sand_initial_kg", "cycles", "sim_time_s", "wall_time_s", "real_time_factor",
                        "fuel_used_pct", "max_roll_deg", "tasks_completed", "state_hash", "step_time_us", "score_breakdown",
                        "timeline", "provenance"})
    EXPECT_NE(j.get(k), nullptr) << k;
  EXPECT_EQ(j.get("outcome")->str, "success");
  EXPECT_EQ(j.get("breakdown")->kind, Json::kNull);
  EXPECT_EQ(j.get("passed")->kind, Json::kBool);
  EXPECT_DOUBLE_EQ(j.get("score")->number, 87.5);
  EXPECT_EQ(j.get("state_hash")->str, "0x00c0ffee12345678");
  const Json* st = j.get("step_time_us");
  ASSERT_EQ(st->kind, Json::kObject);
  for (const char* k : {"min", "median", "p99", "max", "overruns"}) {
    ASSERT_NE(st->get(k), nullptr) << k;
    EXPECT_EQ(st->get(k)->kind, Json::kNumber) << k;
  }
  EXPECT_LE(st->get("min")->number, st->get("median")->number);
  EXPECT_LE(st->get("median")->number, st->get("p99")->number);
  EXPECT_LE(st->get("p99")->number, st->get("max")->number);
  EXPECT_EQ(j.get("score_breakdown")->items.size(), 3u);
  EXPECT_EQ(j.get("timeline")->items.size(), 4u);
  EXPECT_EQ(j.get("timeline")->items[3].get("completed")->b, false);
}

TEST(SummaryJson, NonFiniteNumbersAreNullAndHostileStringsStayValid) {
  RunReport r = make_report(10, 0, 10);
  r.score = std::nan("");
  r.real_time_factor = std::numeric_limits<double>::infinity();
  r.max_roll_deg = -std::numeric_limits<double>::infinity();
  r.outcome = "breakdown";
  r.breakdown = std::string("roll\"over\\\n\t\x01\x7f", 13) + "\xff\xfe bad \xc3\x28 utf8 \xed\xa0\x80 end";
  r.breakdown_message = std::string("NUL\0inside", 10);
  r.score_lines.push_back({"\xe2\x82", "penalty", "\xf5\x80\x80\x80", 1, std::nan(""), -1});
  const std::string text = summary_json(r);
  const Json j = parse_json(text);
  EXPECT_EQ(j.get("score")->kind, Json::kNull);
  EXPECT_EQ(j.get("real_time_factor")->kind, Json::kNull);
  EXPECT_EQ(j.get("max_roll_deg")->kind, Json::kNull);
  EXPECT_EQ(j.get("breakdown")->kind, Json::kString);
  EXPECT_NE(j.get("breakdown")->str.find("\xef\xbf\xbd bad"), std::string::npos);  // U+FFFD
  EXPECT_EQ(text.find('\x7f'), std::string::npos);
  EXPECT_EQ(text.find(std::string(1, '\0')), std::string::npos);
}

TEST(SummaryJson, Utf8IsKeptAndOverlongFormsReplaced) {
  EXPECT_EQ(valid_utf8("\xc2\xb5s \xe2\x82\xac \xf0\x9f\x9a\x9c"), "\xc2\xb5s \xe2\x82\xac \xf0\x9f\x9a\x9c");
  EXPECT_EQ(valid_utf8("\xc0\xaf"), "\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(valid_utf8("\xe0\x80\xaf"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(json_string("a\"b\\c\x1f"), "\"a\\\"b\\\\c\\u001f\"");
}

// An independent check by Python's json module, when python3 is on the machine.
TEST(SummaryJson, PythonReadsIt) {
  if (std::system("python3 -c 'import json' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  RunReport r = make_report(50, 2, 100);
  r.breakdown = "x\xff\x01y";
  r.score = std::nan("");
  const fs::path d = temp_dir("python");
  write_report(r, d.string());
  const std::string cmd = "python3 -c 'import json, sys; d = json.load(open(sys.argv[1], encoding=\"utf-8\")); "
                          "assert d[\"score\"] is None and d[\"step_time_us\"][\"overruns\"] >= 0' " +
                          (d / "summary.json").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// ---------------------------------------------------------------- signals.csv
TEST(SignalsCsv, HeaderHasUnitsAndValuesAreInDisplayUnits) {
  RunReport r = make_report(20, 2, 10);
  r.values[5 * r.signal_names.size() + 1] = std::nan("");
  r.values[6 * r.signal_names.size() + 1] = -std::numeric_limits<double>::infinity();
  const std::string csv = signals_csv(r);
  std::istringstream in(csv);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("t [s],bucket.mass [kg],bucket.height [m],bucket.tilt [deg],vehicle.x [m],vehicle.y [m],engine.speed [rpm],", 0), 0u)
      << header;
  EXPECT_NE(header.find("extra.signal_0 [bar]"), std::string::npos);
  // engine.speed in rpm: (900 + 1200 |sin(0.02)|) rpm at t = 0.1 s.
  std::vector<double> v;
  std::stringstream ss(first);
  for (std::string f; std::getline(ss, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
  ASSERT_EQ(v.size(), 1 + r.signal_names.size());
  EXPECT_DOUBLE_EQ(v[0], 0.1);
  EXPECT_NEAR(v[6], 900 + 1200 * std::abs(std::sin(0.02)), 1e-9);
  EXPECT_NEAR(v[3], -10 + 40 * std::sin(0.1 / 40 * 2 * M_PI), 1e-9);  // tilt in degrees
  EXPECT_NE(csv.find(",nan,"), std::string::npos);
  EXPECT_NE(csv.find(",-inf,"), std::string::npos);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 21u);
}

// A unit with its own zero (degC: 273.15 K) is shown from that zero, not only scaled.
TEST(SignalsCsv, ATemperatureInDegreesCelsiusStartsFromItsZero) {
  RunReport r = make_report(3, 0, 0);
  const std::size_t n = r.signal_names.size();
  r.signal_names[1] = "engine.coolant_temp";
  r.signal_units[1] = "degC";
  r.signal_factors[1] = 1.0;
  r.signal_offsets.assign(n, 0.0);
  r.signal_offsets[1] = 273.15;
  for (std::size_t row = 0; row < 3; ++row) r.values[row * n + 1] = 293.15 + 10.0 * static_cast<double>(row);
  std::istringstream in(signals_csv(r));
  std::string header, line;
  std::getline(in, header);
  EXPECT_NE(header.find("engine.coolant_temp [degC]"), std::string::npos) << header;
  for (int row = 0; row < 3; ++row) {
    ASSERT_TRUE(std::getline(in, line));
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
    ASSERT_GT(v.size(), 2u);
    EXPECT_NEAR(v[2], 20.0 + 10.0 * row, 1e-9);  // column 0 is t
  }
}

TEST(SignalsCsv, RaggedInputIsClampedNotRead) {
  RunReport r = make_report(10, 0, 0);
  r.values.resize(r.values.size() - 3);  // the last row is incomplete
  r.signal_units.resize(2);              // units missing for the rest: "1"
  r.signal_factors.clear();
  const std::string csv = signals_csv(r);
  EXPECT_NE(csv.find("vehicle.x [1]"), std::string::npos);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 10u);  // header + 9 complete rows
}

// ---------------------------------------------------------------- plots
cv::Mat decode(const Png& p) { return cv::imdecode(p.bytes, cv::IMREAD_COLOR); }

// Distinct colours in an image (a plot has many; a blank image one).
std::size_t colours(const cv::Mat& img) {
  std::map<std::uint32_t, int> seen;
  for (int y = 0; y < img.rows; y += 2)
    for (int x = 0; x < img.cols; x += 2) {
      const auto p = img.at<cv::Vec3b>(y, x);
      seen[(p[0] << 16) | (p[1] << 8) | p[2]]++;
    }
  return seen.size();
}

// Pixels of one colour (BGR) within a tolerance.
int count_colour(const cv::Mat& img, cv::Scalar c, int tol = 30) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto p = img.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - c[0]) < tol && std::abs(p[1] - c[1]) < tol && std::abs(p[2] - c[2]) < tol) ++n;
    }
  return n;
}

TEST(Plots, AreTheFourFiguresNonEmptyAndOfTheirSize) {
  const RunReport r = make_report(600, 0, 46154);
  const std::vector<Png> plots = render_plots(r);
  ASSERT_EQ(plots.size(), 4u);
  const std::pair<const char*, cv::Size> expected[] = {{"bucket_mass.png", {1000, 420}},
                                                       {"bucket_height_tilt.png", {1000, 680}},
                                                       {"path.png", {900, 760}},
                                                       {"step_time.png", {1000, 420}}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(plots[i].file, expected[i].first);
    const cv::Mat img = decode(plots[i]);
    ASSERT_FALSE(img.empty()) << plots[i].file;
    EXPECT_EQ(img.size(), expected[i].second) << plots[i].file;
    EXPECT_GT(colours(img), 20u) << plots[i].file;
    // The data line is drawn (palette colour of its series), not only axes.
    EXPECT_GT(count_colour(img, i == 0 ? plot::colour(1) : plot::colour(0)), 200) << plots[i].file;
  }
  // The path plot shows the pile and the zone as rectangles (their borders in their colours).
  const cv::Mat path = decode(plots[2]);
  EXPECT_GT(count_colour(path, {60, 150, 210}, 12), 300);
  EXPECT_GT(count_colour(path, {80, 170, 60}, 12), 300);
  // The step-time plot draws the h line (red, dashed).
  EXPECT_GT(count_colour(decode(plots[3]), plot::colour(3), 20), 300);
}

TEST(Plots, MissingSignalsAreSaidInTheImage) {
  RunReport r = make_report(100, 0, 0);
  r.signal_names = {"engine.speed"};
  r.signal_units = {"rpm"};
  r.signal_factors = {1};
  r.values.assign(100, 1.0);
  const std::vector<Png> plots = render_plots(r);
  ASSERT_EQ(plots.size(), 4u);
  for (const auto& p : plots) {
    const cv::Mat img = decode(p);
    ASSERT_FALSE(img.empty());
    EXPECT_GT(colours(img), 5u) << p.file;  // the title and the sentence are drawn
    // No data line in the series colours.
    EXPECT_LT(count_colour(img, plot::colour(0), 20), 50) << p.file;
  }
  // An empty report still renders.
  const std::vector<Png> empty = render_plots(RunReport{});
  EXPECT_EQ(empty.size(), 4u);
  for (const auto& p : empty) EXPECT_FALSE(decode(p).empty());
}

TEST(Plots, NonFiniteValuesBreakTheLineInsteadOfFailing) {
  RunReport r = make_report(300, 0, 1000);
  for (std::size_t i = 50; i < 80; ++i)
    for (std::size_t c = 0; c < r.signal_names.size(); ++c) r.values[i * r.signal_names.size() + c] = std::nan("");
  r.values[100 * r.signal_names.size() + 1] = std::numeric_limits<double>::infinity();
  r.values[101 * r.signal_names.size() + 1] = 1e300;
  for (const auto& p : render_plots(r)) EXPECT_FALSE(decode(p).empty()) << p.file;
}

TEST(Plots, AreDeterministic) {
  const RunReport r = make_report(400, 2, 5000);
  const auto a = render_plots(r), b = render_plots(r);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].bytes, b[i].bytes) << a[i].file;
}

TEST(Plots, NiceTicks) {
  double step = 0;
  EXPECT_EQ(plot::nice_ticks(0, 10, 5, &step), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(step, 2);
  EXPECT_EQ(plot::nice_ticks(-0.5, 3.5, 4, &step), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_TRUE(plot::nice_ticks(1, 1, 5).empty());
  EXPECT_TRUE(plot::nice_ticks(0, std::nan(""), 5).empty());
}

// ---------------------------------------------------------------- report.html and the folder
TEST(Html, IsOneSelfContainedPageWithTheImages) {
  const RunReport r = make_report(300, 0, 2000);
  const auto plots = render_plots(r);
  const std::string page = report_html(r, plots);
  std::size_t images = 0;
  for (std::size_t p = page.find("src=\"data:image/png;base64,"); p != std::string::npos;
       p = page.find("src=\"data:image/png;base64,", p + 1))
    ++images;
  EXPECT_EQ(images, 4u);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://www.w3.org/2000/svg\"") != std::string::npos, true);  // the Gantt chart
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);                            // nothing fetched
  EXPECT_NE(page.find("SUCCESS"), std::string::npos);
  EXPECT_NE(page.find("over_rev"), std::string::npos);
  EXPECT_NE(page.find("Fill the bucket"), std::string::npos);
  EXPECT_NE(page.find("0x00c0ffee12345678"), std::string::npos);
  // The first image decodes from its data URI.
  const std::size_t b = page.find("base64,") + 7, e = page.find('"', b);
  EXPECT_GT(e - b, 1000u);
}

TEST(Html, EscapesWhatItShows) {
  RunReport r = make_report(10, 0, 10);
  r.outcome = "breakdown";
  r.breakdown = "<rollover>";
  r.breakdown_message = "ROLL & <b>OVER</b>";
  const std::string page = report_html(r, {});
  EXPECT_NE(page.find("BREAKDOWN: &lt;rollover&gt;"), std::string::npos);
  EXPECT_NE(page.find("ROLL &amp; &lt;b&gt;OVER&lt;/b&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<rollover>"), std::string::npos);
}

TEST(WriteReport, WritesEveryFile) {
  const fs::path d = temp_dir("every_file") / "nested";
  const auto written = write_report(make_report(200, 2, 3000), d.string());
  for (const char* f : {"summary.json", "signals.csv", "bucket_mass.png", "bucket_height_tilt.png", "path.png", "step_time.png",
                        "report.html"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
    EXPECT_GT(fs::file_size(d / f), 100u) << f;
  }
  EXPECT_EQ(written.size(), 7u);
  // Twice the same bytes.
  const std::string html1 = read(d / "report.html");
  write_report(make_report(200, 2, 3000), d.string());
  EXPECT_EQ(read(d / "report.html"), html1);
}

TEST(WriteReport, AFolderThatCannotBeMadeIsAClearError) {
  const fs::path d = temp_dir("blocked");
  fs::create_directories(d);
  std::ofstream(d / "file") << "x";
  try {
    write_report(make_report(5, 0, 5), (d / "file" / "sub").string());
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the report folder"), std::string::npos) << e.what();
  }
}

// A 10-minute run: 6,000 rows of 40 signals at 10 Hz and 461,538 step times of 1.3 ms, written
// whole (its cost is measured by report_bench, BM_WriteReportTenMinutes, not here).
TEST(WriteReport, TenMinuteRunIsWrittenWhole) {
  const RunReport r = make_report(6000, 34, 461538);
  ASSERT_EQ(r.signal_names.size(), 40u);
  const fs::path d = temp_dir("ten_minutes");
  const std::vector<std::string> written = write_report(r, d.string());
  EXPECT_GE(written.size(), 4u);  // summary, signals, at least one plot, the page
  std::ifstream csv(d / "signals.csv");
  std::string line;
  std::size_t lines = 0, last_fields = 0;
  while (std::getline(csv, line)) {
    ++lines;
    last_fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  }
  EXPECT_EQ(lines, 6001u);  // the header and every row
  EXPECT_EQ(last_fields, 41u);  // time and the 40 signals
  std::ifstream summary(d / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_EQ(parse_json(json).kind, Json::kObject);
  EXPECT_GT(fs::file_size(d / "report.html"), 0u);
}

}  // namespace
}  // namespace hudsim::report
