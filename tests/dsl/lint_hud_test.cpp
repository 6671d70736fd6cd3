// HUD layout checks: each check fires on a layout made to break it, and the default layout is clean.
#include "dsl/lint_hud.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../hud/hud_test_layouts.h"

namespace hudsim::dsl {
namespace {

using namespace hudsim::hud::testing;

std::vector<HudFinding> with_code(const std::vector<HudFinding>& f, const std::string& code) {
  std::vector<HudFinding> out;
  for (const auto& x : f)
    if (x.code == code) out.push_back(x);
  return out;
}
std::string dump(const std::vector<HudFinding>& f) {
  std::string s;
  for (const auto& x : f) s += x.code + " " + x.message + "\n";
  return s;
}

HudLayout single(GaugeDesc g) {
  HudLayout L;
  g.at = {0.5, 0.5};
  g.size = 0.3;
  L.gauges.push_back(std::move(g));
  return L;
}

TEST(LintHud, DefaultLayoutIsClean) {
  auto f = lint_hud(default_layout());
  EXPECT_TRUE(f.empty()) << dump(f);
}

TEST(LintHud, GaugeOutsideTheArea) {
  HudLayout L = single(tachometer({}, 0));
  L.gauges[0].at = {0.02, 0.5};
  auto f = with_code(lint_hud(L), "W107");
  ASSERT_EQ(f.size(), 1u) << dump(lint_hud(L));
  EXPECT_EQ(f[0].gauge, "tach");
  EXPECT_NE(f[0].message.find("extends outside the HUD area"), std::string::npos);
}

TEST(LintHud, Overlap) {
  HudLayout L = single(tachometer({}, 0));
  L.gauges.push_back(speedometer({0.55, 0.5}, 0.3));
  auto f = with_code(lint_hud(L), "W108");
  ASSERT_EQ(f.size(), 1u);
  // Both boxes are named (issue 20), in HUD area fractions.
  EXPECT_EQ(f[0].message,
            "gauges 'tach' (x 0.416..0.584, y 0.350..0.650) and 'speed' (x 0.466..0.634, y 0.350..0.650) overlap "
            "(70% of the smaller; area fractions)");
  // Banners share their slot without complaint.
  HudLayout B = default_layout();
  EXPECT_TRUE(with_code(lint_hud(B), "W108").empty());
}

TEST(LintHud, Clutter) {
  HudLayout L;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      auto g = tachometer({0.1 + 0.8 * i / 3.0, 0.15 + 0.7 * j / 3.0}, 0.2);
      g.name = "t" + std::to_string(i) + std::to_string(j);
      L.gauges.push_back(g);
    }
  auto f = with_code(lint_hud(L), "W109");
  ASSERT_EQ(f.size(), 2u) << dump(lint_hud(L));  // coverage and count
  EXPECT_FALSE(f[0].error);
}

TEST(LintHud, InvertedRange) {
  auto g = tachometer({}, 0);
  std::get<AnalogDialDesc>(g.body).range = {2000, 100};
  auto f = with_code(lint_hud(single(g)), "E035");
  ASSERT_GE(f.size(), 1u);
  EXPECT_NE(f[0].message.find("inverted"), std::string::npos) << f[0].message;
}

TEST(LintHud, BandOutsideRange) {
  auto g = tachometer({}, 0);
  std::get<AnalogDialDesc>(g.body).critical[0].band = {2200 * kRpm, 2800 * kRpm};
  auto f = with_code(lint_hud(single(g)), "W110");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].message, "gauge 'tach': critical band 2200 rpm..2800 rpm lies outside the range 0 rpm..2500 rpm");
}

TEST(LintHud, TicksThatDoNotDivide) {
  auto g = tachometer({}, 0);
  std::get<AnalogDialDesc>(g.body).major_step = 300 * kRpm;
  auto f = with_code(lint_hud(single(g)), "W111");
  ASSERT_EQ(f.size(), 1u) << dump(f);  // 300 does not divide 2500; 100 still divides 300
  std::get<AnalogDialDesc>(g.body).major_step = 500 * kRpm;
  std::get<AnalogDialDesc>(g.body).minor_step = 150 * kRpm;
  f = with_code(lint_hud(single(g)), "W111");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].message.find("minor tick step 150 rpm does not divide the major step 500 rpm"), std::string::npos)
      << f[0].message;
}

TEST(LintHud, MarkOutsideRange) {
  auto g = height_bar({}, 0);
  std::get<BarDesc>(g.body).recommended = {{4.0, "high"}};
  auto f = with_code(lint_hud(single(g)), "W112");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].message.find("recommended mark at 4 m lies outside the range -0.5 m..3.5 m"), std::string::npos)
      << f[0].message;
}

TEST(LintHud, CharacterHeight) {
  HudLayout L = single(weight_digital({}, 0));
  L.gauges[0].size = 0.01;  // 0.01 area heights: far below 16 arcmin
  auto f = with_code(lint_hud(L), "W113");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].message.find("arcmin"), std::string::npos);
  // Twice the viewing distance halves the angle: a layout legible at 0.9 m can fail at 3 m.
  HudLayout far = default_layout();
  far.viewing.eye_distance = 3.0;
  EXPECT_FALSE(with_code(lint_hud(far), "W113").empty());
}

TEST(LintHud, StrokesCoverAPixelOfTheDisplay) {
  HudLayout L = default_layout();
  L.viewing.pixels_per_degree = 5.0;  // 38 deg of area height -> 190 px: a 0.0022 stroke is 0.42 px
  auto f = with_code(lint_hud(L), "W113");
  ASSERT_EQ(f.size(), 1u) << dump(lint_hud(L));
  EXPECT_EQ(f[0].message, "the fine stroke is 0.42 px wide on a display of 5 pixels per degree; at least 1 px");
}

TEST(LintHud, ContrastOverWorstBackground) {
  HudLayout L = single(tachometer({}, 0));
  L.palette.halo_alpha = 0.0;  // no halo: white over bright sky fails
  auto f = with_code(lint_hud(L), "W114");
  EXPECT_FALSE(f.empty());
  L.palette.halo_alpha = 0.88;
  EXPECT_TRUE(with_code(lint_hud(L), "W114").empty()) << dump(lint_hud(L));
  // The contrast ratio itself: WCAG's white on black is 21:1.
  EXPECT_NEAR(contrast_ratio({255, 255, 255}, {0, 0, 0}), 21.0, 1e-9);
  EXPECT_NEAR(contrast_ratio({119, 119, 119}, {255, 255, 255}), 4.48, 0.01);
}

TEST(LintHud, AtMostFourColours) {
  HudLayout L = single(weight_digital({}, 0));
  L.gauges[0].color = HudColor{40, 255, 128};
  auto f = with_code(lint_hud(L), "W115");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].message, "the layout uses 5 colours; at most 4 (the palette's roles)");
}

TEST(LintHud, BlinkRates) {
  HudLayout L = banner_layout();
  L.gauges[static_cast<std::size_t>(L.index_of("rollover"))].blink = {6.0, 0.5};
  L.gauges[static_cast<std::size_t>(L.index_of("out_of_fuel"))].blink = {4.0, 0.5};
  auto f = with_code(lint_hud(L), "W116");
  ASSERT_EQ(f.size(), 2u) << dump(f);
  EXPECT_EQ(f[0].message, "gauge 'out_of_fuel': the gauge flashes 4 times per second; at most 3 (photosensitivity)");
  EXPECT_EQ(f[1].message, "gauge 'rollover': the gauge blinks at 6 Hz, outside 0.8..5 Hz");
}

TEST(LintHud, RedNeedsASecondCue) {
  auto g = tachometer({}, 0);
  std::get<AnalogDialDesc>(g.body).critical[0].cue = CriticalCue::none;
  auto f = with_code(lint_hud(single(g)), "W117");
  ASSERT_EQ(f.size(), 1u);
  HudLayout L = banner_layout();
  L.gauges[static_cast<std::size_t>(L.index_of("rollover"))].blink = {};
  EXPECT_EQ(with_code(lint_hud(L), "W117").size(), 1u);
}

TEST(LintHud, DuplicateNamesBadFormatsMissingSources) {
  HudLayout L = default_layout();
  L.gauges.push_back(L.gauges[0]);
  L.gauges.back().at = {0.5, 0.6};
  EXPECT_EQ(with_code(lint_hud(L), "E027").size(), 1u);
  auto g = weight_digital({}, 0);
  std::get<DigitalDesc>(g.body).format = "{:.0q}";
  g.source.clear();
  auto f = lint_hud(single(g));
  EXPECT_EQ(with_code(f, "E029").size(), 1u) << dump(f);
  EXPECT_EQ(with_code(f, "E013").size(), 1u) << dump(f);
}

TEST(GaugeBox, DialIsItsDiameterSquare) {
  auto g = tachometer({0.25, 0.5}, 0.4);
  HudBox b = gauge_box(g, 2.0);
  EXPECT_DOUBLE_EQ(b.x0, 0.3);
  EXPECT_DOUBLE_EQ(b.x1, 0.7);
  EXPECT_DOUBLE_EQ(b.y0, 0.3);
  EXPECT_DOUBLE_EQ(b.y1, 0.7);
}

}  // namespace
}  // namespace hudsim::dsl
