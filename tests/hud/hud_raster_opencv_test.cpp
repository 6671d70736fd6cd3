// Snapshot tests of the rendered HUD: every gauge kind in its normal, critical and recommended
// states, messages and banners, and the full default HUD in the paper's states, each over a
// bright-sky and a dark-soil background. Tolerances: see hud_snapshot.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "dsl/dsl.h"
#include "hud/hud.h"
#include "hud/hud_signals_file.h"
#include "hud_snapshot.h"
#include "hud_test_layouts.h"

namespace hudsim::hud::testing {
namespace {

// Bright sky: a pale gradient near the horizon's brightest. Dark soil: brown with furrows.
cv::Mat sky(cv::Size s) {
  cv::Mat m(s, CV_8UC3);
  for (int y = 0; y < s.height; ++y) {
    double t = double(y) / std::max(1, s.height - 1);
    cv::Vec3b c(static_cast<uchar>(235 + 12 * t), static_cast<uchar>(212 + 22 * t), static_cast<uchar>(178 + 42 * t));
    m.row(y).setTo(cv::Scalar(c[0], c[1], c[2]));
  }
  return m;
}
cv::Mat soil(cv::Size s) {
  cv::Mat m(s, CV_8UC3);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      double f = 0.5 + 0.5 * std::sin(0.21 * y + 0.03 * x) * std::sin(0.05 * x);
      m.at<cv::Vec3b>(y, x) = {static_cast<uchar>(30 + 12 * f), static_cast<uchar>(42 + 14 * f),
                               static_cast<uchar>(56 + 18 * f)};
    }
  return m;
}

struct Frame {
  std::map<std::string, double> values;
  double time = 0.0;
  std::vector<std::pair<std::string, Highlight>> highlights;
  std::string title, message;  // the scenario's message area
  RuntimeBanner banner;        // the scenario's banner slot
};

// Renders `layout` at `area` over sky and soil, side by side.
cv::Mat render_pair(const dsl::HudLayout& layout, const Frame& f, cv::Size area) {
  HudModel model(layout);
  HudRenderer renderer(model);
  std::vector<double> v = values_for(model, f.values);
  std::vector<Highlight> hl(model.gauge_count(), Highlight::none);
  for (const auto& [name, h] : f.highlights) hl[static_cast<std::size_t>(layout.index_of(name))] = h;
  FrameInput in;
  in.values = v;
  in.time = f.time;
  in.highlight = hl;
  in.title = f.title;
  in.message = f.message;
  in.banner = f.banner;
  if (!f.banner.image.empty()) renderer.preload_image(std::string(f.banner.image));
  const cv::Mat& layer = renderer.render(in, area);
  cv::Mat a = sky(area), b = soil(area), out;
  composite_over(layer, a, {0, 0, area.width, area.height});
  composite_over(layer, b, {0, 0, area.width, area.height});
  cv::hconcat(a, b, out);
  return out;
}

// One gauge alone in a square area.
dsl::HudLayout alone(dsl::GaugeDesc g, double size = 0.78) {
  dsl::HudLayout L;
  g.at = {0.5, 0.5};
  g.size = size;
  L.gauges.push_back(std::move(g));
  return L;
}

const cv::Size kTile{240, 240};

struct GaugeCase {
  std::string name;
  dsl::HudLayout layout;
  Frame frame;
  cv::Size size = kTile;
};

void PrintTo(const GaugeCase& c, std::ostream* os) { *os << c.name; }

std::vector<GaugeCase> gauge_cases() {
  std::vector<GaugeCase> c;
  auto tach = alone(tachometer({}, 0));
  c.push_back({"dial_normal", tach, {{{"engine.speed", 1250 * kRpm}}}});
  c.push_back({"dial_critical", tach, {{{"engine.speed", 2350 * kRpm}}, 0.1}});
  c.push_back({"dial_critical_blink_off", tach, {{{"engine.speed", 2350 * kRpm}}, 0.35}});
  c.push_back({"dial_recommended", tach, {{{"engine.speed", 1800 * kRpm}}, 0.0, {{"tach", Highlight::recommended}}}});
  auto speed = alone(speedometer({}, 0));
  c.push_back({"speedometer_normal", speed, {{{"vehicle.speed", 14 * kKmh}}}});
  auto fuel = alone(fuel_gauge({}, 0));
  c.push_back({"fuel_normal", fuel, {{{"fuel.level", 0.62}}}});
  c.push_back({"fuel_critical", fuel, {{{"fuel.level", 0.05}}, 0.1}});
  auto roll = alone(roll_inclinometer({}, 0));
  c.push_back({"inclinometer_normal", roll, {{{"cabin.roll", 6 * kDeg}}}});
  c.push_back({"inclinometer_critical", roll, {{{"cabin.roll", -17 * kDeg}}, 0.1}});
  c.push_back({"inclinometer_limit", roll, {{{"cabin.roll", 20 * kDeg}}, 0.1}});
  auto lift = alone(height_bar({}, 0), 0.62);
  c.push_back({"bar_normal", lift, {{{"bucket.height", 1.6}}}});
  c.push_back({"bar_recommended", lift, {{{"bucket.height", 0.2}}, 0.0, {{"lift", Highlight::recommended}}}});
  {
    auto g = height_bar({}, 0);
    std::get<dsl::BarDesc>(g.body).critical = {{{3.0, 3.5}, dsl::CriticalCue::outline, {}}};
    c.push_back({"bar_critical", alone(g, 0.62), {{{"bucket.height", 3.2}}}});
  }
  auto tilt = alone(tilt_arc({}, 0));
  c.push_back({"arc_normal", tilt, {{{"bucket.tilt", 25 * kDeg}}}});
  c.push_back({"arc_recommended", tilt, {{{"bucket.tilt", 0.0}}, 0.0, {{"tilt", Highlight::recommended}}}});
  {
    auto g = tilt_arc({}, 0);
    std::get<dsl::ArcDesc>(g.body).critical = {{{-45 * kDeg, -35 * kDeg}, dsl::CriticalCue::blink_and_outline, {2, 0.5}}};
    c.push_back({"arc_critical", alone(g), {{{"bucket.tilt", -40 * kDeg}}, 0.1}});
  }
  auto load = alone(weight_digital({}, 0), 0.22);
  c.push_back({"digital_normal", load, {{{"bucket.mass", 450}}}, {320, 160}});
  {
    auto g = weight_digital({}, 0);
    std::get<dsl::DigitalDesc>(g.body).critical = {{{600, 1e9}, dsl::CriticalCue::blink_and_outline, {2, 0.5}}};
    c.push_back({"digital_critical", alone(g, 0.22), {{{"bucket.mass", 640}}, 0.1}, {320, 160}});
  }
  c.push_back({"digital_recommended", load, {{{"bucket.mass", 300}}, 0.0, {{"load", Highlight::recommended}}}, {320, 160}});
  auto gear = alone(gear_sign({}, 0), 0.5);
  c.push_back({"gear_neutral", gear, {{{"gear", 0}}}});
  c.push_back({"gear_second", gear, {{{"gear", 2}}}});
  c.push_back({"gear_reverse", gear, {{{"gear", -1}}}});
  auto brake = alone(brake_sign({}, 0), 0.5);
  c.push_back({"brake_on", brake, {{{"brake.pedal", 1.0}}}, {160, 160}});
  {
    dsl::HudLayout L;
    L.gauges.push_back(gauge("icon", "", {0.5, 0.5}, 0.5, dsl::ImageDesc{fuel_pump_png()}));
    c.push_back({"image_png", L, {}, {160, 160}});
  }
  {
    dsl::HudLayout L;
    L.gauges.push_back(gauge("msg", "", {0.5, 0.5}, 0.16, dsl::TextDesc{"Lower the bucket to the marks"}));
    c.push_back({"text_message", L, {}, {480, 120}});
  }
  {
    dsl::HudLayout L;
    L.gauges.push_back(banner("b", "OUT OF FUEL", "Breakdown: the engine stopped", dsl::BannerPriority::danger,
                              {0.5, 0.5}, 0.5));
    c.push_back({"banner_danger", L, {{}, 0.1}, {480, 120}});
    std::get<dsl::BannerDesc>(L.gauges[0].body).image = fuel_pump_png();
    c.push_back({"banner_danger_image", L, {{}, 0.1}, {480, 120}});
    L.gauges[0] = banner("b", "LOW FUEL", "", dsl::BannerPriority::warning, {0.5, 0.5}, 0.5);
    c.push_back({"banner_warning", L, {}, {480, 120}});
    L.gauges[0] = banner("b", "TASK DONE", "1.5 t of sand moved", dsl::BannerPriority::info, {0.5, 0.5}, 0.5);
    c.push_back({"banner_info", L, {}, {480, 120}});
  }
  return c;
}

class GaugeSnapshot : public ::testing::TestWithParam<GaugeCase> {};

TEST_P(GaugeSnapshot, MatchesGolden) {
  const GaugeCase& c = GetParam();
  EXPECT_TRUE(matches_snapshot(c.name, render_pair(c.layout, c.frame, c.size)));
}

INSTANTIATE_TEST_SUITE_P(Hud, GaugeSnapshot, ::testing::ValuesIn(gauge_cases()),
                         [](const auto& info) { return info.param.name; });

// The warning (amber) state of every scale gauge: its amber band on the scale (the digital readout has
// none) and, with the value inside it, the live parts in amber; plus the digital readout whose caption
// names the unit (printed once) and a wide readout's critical outline hugging the value drawn.
std::vector<GaugeCase> warning_cases() {
  std::vector<GaugeCase> c;
  {
    auto g = tachometer({}, 0);
    std::get<dsl::AnalogDialDesc>(g.body).warning = {{1900 * kRpm, 2200 * kRpm}};
    c.push_back({"dial_warning", alone(g), {{{"engine.speed", 2000 * kRpm}}}});
  }
  {
    auto g = roll_inclinometer({}, 0);
    std::get<dsl::InclinometerDesc>(g.body).warning = {{8 * kDeg, 15 * kDeg}};
    c.push_back({"inclinometer_warning", alone(g), {{{"cabin.roll", -11 * kDeg}}}});
  }
  {
    auto g = height_bar({}, 0);
    std::get<dsl::BarDesc>(g.body).warning = {{2.5, 3.0}};
    std::get<dsl::BarDesc>(g.body).critical = {{{3.0, 3.5}, dsl::CriticalCue::outline, {}}};
    c.push_back({"bar_warning", alone(g, 0.62), {{{"bucket.height", 2.7}}}});
  }
  {
    auto g = tilt_arc({}, 0);
    std::get<dsl::ArcDesc>(g.body).warning = {{25 * kDeg, 35 * kDeg}};
    c.push_back({"arc_warning", alone(g), {{{"bucket.tilt", 30 * kDeg}}}});
  }
  {
    auto g = weight_digital({}, 0);
    std::get<dsl::DigitalDesc>(g.body).warning = {{400, 600}};
    c.push_back({"digital_warning", alone(g, 0.22), {{{"bucket.mass", 450}}}, {320, 160}});
  }
  {
    auto g = weight_digital({}, 0);
    std::get<dsl::DigitalDesc>(g.body).caption = "LOAD kg";
    c.push_back({"digital_caption_names_unit", alone(g, 0.22), {{{"bucket.mass", 450}}}, {320, 160}});
  }
  {
    auto g = weight_digital({}, 0);
    std::get<dsl::DigitalDesc>(g.body).range = {0, 20000};
    std::get<dsl::DigitalDesc>(g.body).critical = {{{600, 1e9}, dsl::CriticalCue::outline, {}}};
    c.push_back({"digital_wide_critical", alone(g, 0.22), {{{"bucket.mass", 640}}}, {320, 160}});
  }
  return c;
}

class WarningSnapshot : public ::testing::TestWithParam<GaugeCase> {};

TEST_P(WarningSnapshot, MatchesGolden) {
  const GaugeCase& c = GetParam();
  EXPECT_TRUE(matches_snapshot(c.name, render_pair(c.layout, c.frame, c.size)));
}

INSTANTIATE_TEST_SUITE_P(Hud, WarningSnapshot, ::testing::ValuesIn(warning_cases()),
                         [](const auto& info) { return info.param.name; });

// The full default HUD (content/hud/default.hud) in the states of the paper's Figs 8 and 12.
struct HudCase {
  std::string name;
  Frame frame;
};

void PrintTo(const HudCase& c, std::ostream* os) { *os << c.name; }

const std::string& fuel_pump_path() {
  static const std::string p = std::string(HUDSIM_CONTENT_DIR) + "/images/fuel.png";
  return p;
}

std::vector<HudCase> hud_cases() {
  auto base = [](std::map<std::string, double> over) {
    std::map<std::string, double> v{{"engine.speed", 1400 * kRpm}, {"vehicle.speed", 8 * kKmh}, {"cabin.roll", 2 * kDeg},
                                    {"gear", 2},  {"fuel.level", 0.62}, {"bucket.height", 0.9},
                                    {"bucket.tilt", 12 * kDeg},   {"bucket.mass", 0},  {"brake.pedal", 0}};
    for (auto& [k, x] : over) v[k] = x;
    return v;
  };
  return {
      {"default_approach", {base({})}},
      {"default_bucket_at_marks",
       {base({{"engine.speed", 1100 * kRpm}, {"vehicle.speed", 2 * kKmh}, {"gear", 1}, {"bucket.height", 0.2},
              {"bucket.tilt", 0.0}}),
        0.0,
        {{"lift", Highlight::recommended}, {"tilt", Highlight::recommended}}}},
      {"default_digging",
       {base({{"engine.speed", 1950 * kRpm}, {"vehicle.speed", 3 * kKmh}, {"gear", 1}, {"bucket.height", 0.15},
              {"bucket.tilt", -4 * kDeg}, {"bucket.mass", 230}})}},
      {"default_carrying_450kg",
       {base({{"engine.speed", 1500 * kRpm}, {"vehicle.speed", 5 * kKmh}, {"gear", -1}, {"bucket.height", 1.25},
              {"bucket.tilt", 32 * kDeg}, {"bucket.mass", 450}, {"cabin.roll", -4 * kDeg}})}},
      {"default_fuel_critical",
       {base({{"fuel.level", 0.04}, {"bucket.mass", 450}, {"bucket.height", 1.2}, {"bucket.tilt", 30 * kDeg}}), 0.1}},
      {"default_roll_limit",
       {base({{"cabin.roll", 20 * kDeg}, {"engine.speed", 1000 * kRpm}, {"vehicle.speed", 0}, {"gear", 0},
              {"brake.pedal", 1.0}}),
        0.1,
        {},
        "Carry the load to the dump zone",
        "",
        {true, "ROLLOVER", "The tractor tipped over: keep the bucket low when turning on a slope.", "",
         dsl::BannerPriority::danger, true}}},
      {"default_out_of_fuel",
       {base({{"fuel.level", 0.005}, {"engine.speed", 0}, {"vehicle.speed", 0}, {"gear", 0}, {"brake.pedal", 1.0}}),
        0.1,
        {},
        "Drive to the sand pile",
        "",
        {true, "OUT OF FUEL", "The tank is empty: the engine stopped.", fuel_pump_path(), dsl::BannerPriority::danger,
         true}}},
      {"default_task_message",
       {base({{"engine.speed", 2300 * kRpm}, {"vehicle.speed", 6 * kKmh}, {"gear", 1}}),
        0.1,
        {{"tach", Highlight::danger}},
        "Drive to the sand pile",
        "Ease off the throttle",
        {true, "ENGINE HOT", "Coolant above 105 \u00b0C: ease off and let it cool", "", dsl::BannerPriority::warning,
         false}}},
  };
}

class DefaultHudSnapshot : public ::testing::TestWithParam<HudCase> {};

TEST_P(DefaultHudSnapshot, MatchesGolden) {
  const HudCase& c = GetParam();
  static const dsl::HudLayout layout = load_default_hud();
  EXPECT_TRUE(matches_snapshot(c.name, render_pair(layout, c.frame, {640, 360})));
}

INSTANTIATE_TEST_SUITE_P(Hud, DefaultHudSnapshot, ::testing::ValuesIn(hud_cases()),
                         [](const auto& info) { return info.param.name; });

// A HUD layer over the bright sky and the dark soil, side by side (the two worst backgrounds).
cv::Mat over_sky_and_soil(const cv::Mat& layer, cv::Size area) {
  cv::Mat a = sky(area), b = soil(area), out;
  composite_over(layer, a, {0, 0, area.width, area.height});
  composite_over(layer, b, {0, 0, area.width, area.height});
  cv::hconcat(a, b, out);
  return out;
}

// The second shipped layout (content/hud/compact.hud, with the machine it imports) in the three states of
// content/inputs/compact_states.csv, read as hudsnap reads it: nominal, warning (every scale gauge in its
// amber band, its live parts amber), critical (red, the outlines on: the row's time is in the cue's on phase).
TEST(CompactHudSnapshot, NominalWarningCritical) {
  dsl::Session session;
  dsl::ContentTree tree;
  const std::string dir = HUDSIM_CONTENT_DIR;
  ASSERT_GE(dsl::load_any(session, dir + "/hud/compact.hud", tree), 0) << session.diags.render_text();
  ASSERT_EQ(session.diags.error_count() + session.diags.warning_count(), 0) << session.diags.render_text();
  ASSERT_GE(tree.machine_file, 0) << "the layout imports its machine";
  HudModel model(tree.hud);
  std::ifstream f(dir + "/inputs/compact_states.csv", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::string> known, notes;
  for (const auto& d : tree.machine.sensors.sensors) known.push_back(d.name);
  auto rows = read_signals(model, "compact_states.csv", text, known, &notes);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(notes, std::vector<std::string>{"compact_states.csv:6:158: note: 'hydraulics.pressure' is not drawn by "
                                            "this layout; ignored"});
  HudRenderer renderer(model);
  const char* names[] = {"compact_nominal", "compact_warning", "compact_critical"};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    FrameInput in;
    in.values = rows[k].values;
    in.time = rows[k].time;
    const cv::Size area{640, 360};
    const cv::Mat& layer = renderer.render(in, area);
    EXPECT_TRUE(matches_snapshot(names[k], over_sky_and_soil(layer, area)));
  }
}

// Banners in one slot queue by priority (issue 20): out of fuel (warning) and rollover (danger)
// hold together; only ROLLOVER is drawn, with "+1" for the one waiting, never one over the other.
TEST(BannerQueueSnapshot, OneSlotOneBanner) {
  dsl::HudLayout L = banner_layout();
  std::get<dsl::BannerDesc>(L.gauges[static_cast<std::size_t>(L.index_of("out_of_fuel"))].body).priority =
      dsl::BannerPriority::warning;
  HudModel model(L);
  std::vector<double> v(model.signals().size(), 0.0);
  v[static_cast<std::size_t>(model.slot("fuel.level"))] = 0.005;
  v[static_cast<std::size_t>(model.slot("cabin.roll"))] = 24 * kDeg;
  FrameInput in;
  in.values = v;
  in.time = 0.1;
  HudRenderer renderer(model);
  const cv::Size area{640, 360};
  const cv::Mat& layer = renderer.render(in, area);
  EXPECT_TRUE(matches_snapshot("banner_queue", over_sky_and_soil(layer, area)));
}

// A missing golden fails and is not created (outside the explicit refresh).
TEST(Snapshot, MissingGoldenFails) {
  if (updating_snapshots()) GTEST_SKIP() << "HUDSIM_UPDATE_SNAPSHOTS=1 creates goldens";
  cv::Mat img(8, 8, CV_8UC3, cv::Scalar(1, 2, 3));
  auto r = matches_snapshot("no_such_golden", img);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("missing golden"), std::string::npos) << r.message();
  EXPECT_FALSE(std::filesystem::exists(golden_dir() / "no_such_golden.png"));
}

// A changed image fails with the first differing pixel; small anti-aliasing noise passes.
TEST(Snapshot, ToleranceAndFirstDifferingPixel) {
  if (updating_snapshots()) GTEST_SKIP() << "HUDSIM_UPDATE_SNAPSHOTS=1 rewrites goldens";
  cv::Mat golden = cv::imread((golden_dir() / "brake_on.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(golden.empty());
  cv::Mat noisy = golden.clone();
  for (int i = 0; i < kMaxDifferingPixels; ++i) noisy.at<cv::Vec3b>(i, i) += cv::Vec3b(40, 40, 40);
  noisy.at<cv::Vec3b>(100, 100)[1] = static_cast<uchar>(std::min(255, noisy.at<cv::Vec3b>(100, 100)[1] + kChannelTolerance));
  EXPECT_TRUE(matches_snapshot("brake_on", noisy));
  cv::Mat changed = golden.clone();
  changed(cv::Rect(10, 20, 30, 30)).setTo(cv::Scalar(0, 0, 255));
  auto r = matches_snapshot("brake_on", changed);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("first at (10, 20)"), std::string::npos) << r.message();
}

// The cache is a memo: cached and cold rendering give the same pixels, frame after frame.
TEST(HudRenderer, CachedEqualsCold) {
  HudModel model(default_layout());
  HudRenderer cached(model), cold(model);
  cold.set_cache_enabled(false);
  // A sequence in which needles move, digits change, cues blink and banners come and go: the cached
  // renderer restores only what the previous frame touched, and must still match a cold render.
  const std::vector<std::map<std::string, double>> frames{
      {{"engine.speed", 900 * kRpm}, {"fuel.level", 0.05}, {"gear", 1}},
      {{"engine.speed", 2400 * kRpm}, {"fuel.level", 0.005}, {"gear", -1}, {"brake.pedal", 1}},
      {{"engine.speed", 1700 * kRpm}, {"fuel.level", 0.5}, {"cabin.roll", -25 * kDeg}, {"bucket.mass", 1450}},
      {{"engine.speed", 1000 * kRpm}, {"fuel.level", 0.5}, {"bucket.height", 3.4}, {"bucket.tilt", -0.7}},
      {{"engine.speed", 0.0}, {"fuel.level", 0.9}},
  };
  int k = 0;
  for (const auto& f : frames) {
    auto v = values_for(model, f);
    FrameInput in;
    in.values = v;
    in.time = 0.37 * k++;
    cv::Mat a = cached.render(in, {640, 360}).clone();
    const cv::Mat& b = cold.render(in, {640, 360});
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "frame " << k;
  }
  EXPECT_EQ(cached.static_builds(), 1);
  EXPECT_EQ(cold.static_builds(), static_cast<int>(frames.size()));
}

// Changing the visibility rebuilds the static layer; hidden gauges leave no pixels.
TEST(HudRenderer, HiddenGaugeLeavesNoPixels) {
  dsl::HudLayout L = alone(tachometer({}, 0));
  HudModel model(L);
  HudRenderer r(model);
  std::vector<double> v = values_for(model, {{"engine.speed", 1000 * kRpm}});
  std::vector<std::uint8_t> hidden{0}, shown{1};
  FrameInput in;
  in.values = v;
  in.visible = shown;
  EXPECT_GT(cv::countNonZero(r.render(in, {200, 200}).reshape(1)), 1000);
  in.visible = hidden;
  EXPECT_EQ(cv::countNonZero(r.render(in, {200, 200}).reshape(1)), 0);
  EXPECT_EQ(r.static_builds(), 2);
}

// Composition: a transparent layer leaves the view unchanged; an opaque pixel replaces it.
TEST(Composite, OverPremultipliedLayer) {
  cv::Mat view(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat layer(2, 2, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  layer.at<cv::Vec4b>(0, 0) = {200, 100, 50, 255};
  layer.at<cv::Vec4b>(1, 1) = {0, 0, 0, 128};  // half-transparent black halo
  composite_over(layer, view, {1, 1, 2, 2});
  EXPECT_EQ(view.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(view.at<cv::Vec3b>(1, 1), cv::Vec3b(200, 100, 50));
  EXPECT_EQ(view.at<cv::Vec3b>(1, 2), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(view.at<cv::Vec3b>(2, 2), cv::Vec3b(5, 10, 15));
}

TEST(Composite, HudAreaFromViewing) {
  dsl::HudViewing v;
  v.area_in_view = {0.1, 0.05, 0.8, 0.5};
  cv::Rect r = hud_area(v, {1000, 800});
  EXPECT_EQ(r, cv::Rect(100, 40, 800, 400));
}

// Broken inputs never crash: NaN and infinite values, short per-gauge spans, absurd sizes.
TEST(HudRenderer, BadInputsAreSafe) {
  HudModel model(banner_layout());
  HudRenderer r(model);
  std::vector<double> v(model.signals().size(), std::nan(""));
  v[0] = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> short_mask{1, 0};
  std::vector<double> short_displayed{1.0};
  FrameInput in;
  in.values = v;
  in.visible = short_mask;
  in.displayed = short_displayed;
  in.time = std::nan("");
  EXPECT_GT(cv::countNonZero(r.render(in, {320, 180}).reshape(1)), 1000);
  EXPECT_THROW(r.render(in, {0, 100}), std::invalid_argument);
  EXPECT_FALSE(gauge_shown(model, static_cast<std::size_t>(model.layout().index_of("rollover")), in));
}

TEST(Rasterizer, MissingImageIsAClearError) {
  dsl::HudLayout L;
  L.gauges.push_back(gauge("logo", "", {0.5, 0.5}, 0.3, dsl::ImageDesc{"/nonexistent/logo.png"}));
  HudModel model(L);
  try {
    HudRenderer r(model);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/logo.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hudsim::hud::testing

namespace hudsim::hud::testing {
// The one reading of HUD images names why one cannot be drawn (hudlint reports it at the `image`
// key, E044, before hudsnap would fail on it); a shipped PNG reads.
TEST(HudImage, ProblemsAreNamed) {
  const std::filesystem::path dir = std::filesystem::path(HUDSIM_BUILD_DIR) / "hud_image_problems";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "text.png") << "not a PNG";
  std::ofstream(dir / "empty.png").flush();
  EXPECT_EQ(image_problem((dir / "text.png").string()), "not an image OpenCV can decode (PNG, JPEG, BMP, ...)");
  EXPECT_EQ(image_problem((dir / "empty.png").string()), "the file is empty");
  EXPECT_EQ(image_problem((dir / "missing.png").string()), "no such file");
  EXPECT_EQ(image_problem(dir.string()), "not a regular file");
  EXPECT_EQ(image_problem(std::string(HUDSIM_CONTENT_DIR) + "/images/fuel.png"), "");
  Rasterizer r;
  try {
    r.preload_image((dir / "text.png").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an image OpenCV can decode"), std::string::npos) << e.what();
  }
}
}  // namespace hudsim::hud::testing
