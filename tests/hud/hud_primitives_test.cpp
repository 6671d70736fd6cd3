// Draw-list tests: what the HUD draws for given values and time, checked without pixels.
#include "hud/hud_primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsl/lint_hud.h"
#include "hud_test_layouts.h"

namespace hudsim::hud::testing {
namespace {

dsl::HudLayout one(dsl::GaugeDesc g) {
  dsl::HudLayout L;
  g.at = {0.5, 0.5};
  g.size = 0.8;
  L.gauges.push_back(std::move(g));
  return L;
}

DrawList frame(const HudModel& m, const std::map<std::string, double>& values, double time = 0.0,
               std::span<const Highlight> hl = {}) {
  std::vector<double> v = values_for(m, values);
  FrameInput in;
  in.values = v;
  in.time = time;
  in.highlight = hl;
  DrawList out;
  build_frame(m, 1.0, in, out);
  return out;
}

std::vector<const Primitive*> of_kind(const DrawList& l, PrimKind k) {
  std::vector<const Primitive*> out;
  for (const auto& p : l.prims)
    if (p.kind == k) out.push_back(&p);
  return out;
}
std::vector<std::string> texts(const DrawList& l) {
  std::vector<std::string> out;
  for (const auto* p : of_kind(l, PrimKind::text)) out.push_back(p->text);
  return out;
}
bool has_text(const DrawList& l, const std::string& s) {
  auto t = texts(l);
  return std::find(t.begin(), t.end(), s) != t.end();
}
// The needle: the six-point polygon; its tip is the middle of points 2 and 3.
Vec2 needle_tip(const DrawList& l) {
  for (const auto* p : of_kind(l, PrimKind::polygon))
    if (p->points.size() == 6) return {(p->points[2].x + p->points[3].x) / 2, (p->points[2].y + p->points[3].y) / 2};
  return {};
}
bool same(dsl::HudColor a, dsl::HudColor b) { return a == b; }

TEST(HudModel, BindsEachSignalOnceInOrderOfFirstUse) {
  HudModel m(banner_layout());
  ASSERT_GE(m.signals().size(), 9u);
  EXPECT_EQ(m.signals()[0], "engine.speed");
  EXPECT_EQ(m.signals()[1], "vehicle.speed");
  std::vector<std::string> sorted = m.signals();
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a signal is bound twice";
  EXPECT_EQ(m.slot("bucket.mass"), m.source_slot(static_cast<std::size_t>(m.layout().index_of("load"))));
  EXPECT_EQ(m.slot("no.such"), -1);
  // The rollover banner reads cabin.roll through its condition and shares the inclinometer's slot.
  EXPECT_EQ(m.condition_slots(static_cast<std::size_t>(m.layout().index_of("rollover"))), std::vector<int>{m.slot("cabin.roll")});
}

TEST(DialPrimitives, TicksAndLabelsFollowTheRange) {
  HudModel m(one(tachometer({}, 0)));
  DrawList l = frame(m, {{"engine.speed", 0.0}});
  // 0..2500 rpm: majors every 500 (6), minors every 100 that are not majors (20).
  const double r = 0.4;
  int major = 0, minor = 0;
  for (const auto* p : of_kind(l, PrimKind::line)) {
    double len = std::hypot(p->points[1].x - p->points[0].x, p->points[1].y - p->points[0].y);
    if (std::abs(len - 0.14 * r) < 1e-9) ++major;
    if (std::abs(len - 0.07 * r) < 1e-9) ++minor;
  }
  EXPECT_EQ(major, 6);
  EXPECT_EQ(minor, 20);
  for (const char* s : {"0", "5", "10", "15", "20", "25", "RPM x100"}) EXPECT_TRUE(has_text(l, s)) << s;
  EXPECT_TRUE(has_text(l, "0")) << "digital value at 0 rpm";
}

// The live pointer's tip on the tick band: the first point of the 3-point polygon that lies 0.90 r
// from the centre and is not a (green) recommended wedge.
Vec2 pointer_tip(const DrawList& l, Vec2 c, double r) {
  for (const auto* p : of_kind(l, PrimKind::polygon))
    if (p->points.size() == 3 && std::abs(std::hypot(p->points[0].x - c.x, p->points[0].y - c.y) - 0.90 * r) < 1e-9 &&
        p->style.color != dsl::HudPalette{}.recommended)
      return p->points[0];
  return {};
}

TEST(DialPrimitives, NeedleAngleIsLinearInTheValue) {
  HudModel m(one(tachometer({}, 0)));
  const Vec2 c{0.5, 0.5};
  const double r = 0.4, len = 0.48 * r, tip_r = 0.90 * r;
  // Mid-range (1250 rpm) is straight up; the low end is at -135 deg, the high end at +135 deg.
  for (auto [rpm, deg] : {std::pair{1250.0, 0.0}, {0.0, -135.0}, {2500.0, 135.0}, {625.0, -67.5}}) {
    DrawList l = frame(m, {{"engine.speed", rpm * kRpm}});
    Vec2 tip = needle_tip(l), pointer = pointer_tip(l, c, r);
    double a = deg * kDeg;
    EXPECT_NEAR(tip.x, c.x + len * std::sin(a), 1e-9) << rpm;
    EXPECT_NEAR(tip.y, c.y - len * std::cos(a), 1e-9) << rpm;
    EXPECT_NEAR(pointer.x, c.x + tip_r * std::sin(a), 1e-9) << rpm;
    EXPECT_NEAR(pointer.y, c.y - tip_r * std::cos(a), 1e-9) << rpm;
  }
  // Out of range values pin at the ends.
  Vec2 over = needle_tip(frame(m, {{"engine.speed", 9000 * kRpm}}));
  EXPECT_NEAR(over.x, c.x + len * std::sin(135 * kDeg), 1e-9);
}

// Nothing the needle sweeps over is hidden: the needle ends inside the label ring (labels at 0.64 r,
// 0.19 r high), the pointer starts outside it; the caption and the digits sit below the hub, in the
// quarter a 270-degree dial's needle never enters.
TEST(DialPrimitives, NeedleLeavesLabelsCaptionAndDigitsFree) {
  HudModel m(one(tachometer({}, 0)));
  const Vec2 c{0.5, 0.5};
  const double r = 0.4;
  DrawList l = frame(m, {{"engine.speed", 1500 * kRpm}});
  for (const auto* p : of_kind(l, PrimKind::polygon)) {
    if (p->points.size() == 6) {
      for (const auto& q : p->points) EXPECT_LE(std::hypot(q.x - c.x, q.y - c.y), 0.64 * r - 0.5 * 0.19 * r);
    }
    if (p->points.size() == 3 && p->style.color == dsl::HudPalette{}.primary) {
      for (const auto& q : p->points) EXPECT_GE(std::hypot(q.x - c.x, q.y - c.y), 0.64 * r + 0.5 * 0.19 * r);
    }
  }
  for (const auto* p : of_kind(l, PrimKind::text))
    if (p->text == "RPM x100" || p->text == "1500") {
      EXPECT_GT(p->center.y, c.y + 0.3 * r) << p->text << " below the hub";
      EXPECT_NEAR(p->center.x, c.x, 1e-12) << p->text;
    }
  EXPECT_FALSE(has_text(l, "rpm")) << "the caption RPM x100 names the unit: not printed again";
}

TEST(DialPrimitives, DigitalValueInDisplayUnits) {
  HudModel m(one(tachometer({}, 0)));
  EXPECT_TRUE(has_text(frame(m, {{"engine.speed", 1450 * kRpm}}), "1450"));
  HudModel s(one(speedometer({}, 0)));
  EXPECT_TRUE(has_text(frame(s, {{"vehicle.speed", 12.4 * kKmh}}), "12"));
}

// A value in a critical band turns red AND shows a second cue (the outline ring, blinking at 2 Hz).
TEST(CriticalState, RedWithABlinkingOutline) {
  HudModel m(one(tachometer({}, 0)));
  const auto& pal = m.layout().palette;
  auto rings = [&](const DrawList& l) {
    int n = 0;
    for (const auto* p : of_kind(l, PrimKind::circle))
      if (!p->filled && std::abs(p->radius - 1.04 * 0.4) < 1e-9 && same(p->style.color, pal.danger)) ++n;
    return n;
  };
  DrawList normal = frame(m, {{"engine.speed", 1500 * kRpm}}, 0.1);
  DrawList on = frame(m, {{"engine.speed", 2300 * kRpm}}, 0.1);    // phase 0.2: cue on
  DrawList off = frame(m, {{"engine.speed", 2300 * kRpm}}, 0.35);  // phase 0.7: cue off
  EXPECT_EQ(rings(normal), 0);
  EXPECT_EQ(rings(on), 1);
  EXPECT_EQ(rings(off), 0);
  // The needle is red in both blink phases (the value never disappears).
  for (const DrawList* l : {&on, &off}) {
    bool red_needle = false;
    for (const auto* p : of_kind(*l, PrimKind::polygon))
      if (p->points.size() == 6 && same(p->style.color, pal.danger)) red_needle = true;
    EXPECT_TRUE(red_needle);
  }
  for (const auto* p : of_kind(normal, PrimKind::polygon)) {
    if (p->points.size() == 6) {
      EXPECT_TRUE(same(p->style.color, pal.primary));
    }
  }
}

TEST(CriticalState, BlinkOnlyCueAlternatesTheColour) {
  auto g = weight_digital({}, 0);
  std::get<dsl::DigitalDesc>(g.body).critical = {{{600, 1e9}, dsl::CriticalCue::blink, {1.0, 0.5}}};
  HudModel m(one(g));
  const auto& pal = m.layout().palette;
  auto value_color = [&](double t) {
    for (const auto& p : frame(m, {{"bucket.mass", 650}}, t).prims)
      if (p.kind == PrimKind::text && p.text == "650") return p.style.color;
    return dsl::HudColor{0, 0, 0};
  };
  EXPECT_TRUE(same(value_color(0.2), pal.danger));
  EXPECT_TRUE(same(value_color(0.7), pal.primary));
  EXPECT_TRUE(same(value_color(1.2), pal.danger));
}

TEST(CriticalState, InclinometerUsesTheMagnitude) {
  HudModel m(one(roll_inclinometer({}, 0)));
  std::vector<double> v = values_for(m, {{"cabin.roll", -17 * kDeg}});
  FrameInput in;
  in.values = v;
  EXPECT_TRUE(gauge_critical(m, 0, in));
  v[0] = 10 * kDeg;
  EXPECT_FALSE(gauge_critical(m, 0, in));
  EXPECT_TRUE(has_text(frame(m, {{"cabin.roll", -17 * kDeg}}), "-17\u00b0"));
}

// Every scale gauge with its warning band drawn in amber, and a value inside it.
struct WarningCase {
  dsl::GaugeDesc g;
  std::string signal;
  double inside, outside, critical;  // values: in the warning band, in neither, in a critical band too
};
std::vector<WarningCase> warning_cases() {
  std::vector<WarningCase> c;
  {
    auto g = tachometer({}, 0);
    std::get<dsl::AnalogDialDesc>(g.body).warning = {{1900 * kRpm, 2300 * kRpm}};
    c.push_back({g, "engine.speed", 2000 * kRpm, 1500 * kRpm, 2250 * kRpm});
  }
  {
    auto g = roll_inclinometer({}, 0);
    std::get<dsl::InclinometerDesc>(g.body).warning = {{8 * kDeg, 16 * kDeg}};
    c.push_back({g, "cabin.roll", -11 * kDeg, 3 * kDeg, 15.5 * kDeg});
  }
  {
    auto g = height_bar({}, 0);
    std::get<dsl::BarDesc>(g.body).warning = {{2.5, 3.2}};
    std::get<dsl::BarDesc>(g.body).critical = {{{3.0, 3.5}, dsl::CriticalCue::outline, {}}};
    c.push_back({g, "bucket.height", 2.7, 1.0, 3.1});
  }
  {
    auto g = tilt_arc({}, 0);
    std::get<dsl::ArcDesc>(g.body).warning = {{25 * kDeg, 40 * kDeg}};
    std::get<dsl::ArcDesc>(g.body).critical = {{{35 * kDeg, 45 * kDeg}, dsl::CriticalCue::outline, {}}};
    c.push_back({g, "bucket.tilt", 30 * kDeg, 0.0, 38 * kDeg});
  }
  {
    auto g = weight_digital({}, 0);
    std::get<dsl::DigitalDesc>(g.body).warning = {{400, 700}};
    std::get<dsl::DigitalDesc>(g.body).critical = {{{600, 1e9}, dsl::CriticalCue::outline, {}}};
    c.push_back({g, "bucket.mass", 450, 200, 650});
  }
  return c;
}

TEST(WarningState, EveryScaleGaugeDrawsItsBandInAmber) {
  for (const auto& k : warning_cases()) {
    if (k.g.kind() == dsl::GaugeKind::digital) continue;  // no scale: only the value turns amber
    HudModel m(one(k.g));
    const auto& pal = m.layout().palette;
    int amber = 0;
    for (const auto& p : frame(m, {{k.signal, k.outside}}).prims)
      if ((p.kind == PrimKind::arc || p.kind == PrimKind::line) && same(p.style.color, pal.warning)) ++amber;
    // The inclinometer draws its band of |roll| on both sides.
    EXPECT_EQ(amber, k.g.kind() == dsl::GaugeKind::inclinometer ? 2 : 1) << k.g.name;
  }
}

TEST(WarningState, LivePartsTurnAmberInsideAndCriticalWins) {
  for (const auto& k : warning_cases()) {
    HudModel m(one(k.g));
    const auto& pal = m.layout().palette;
    // The colour of the live parts: every primitive that is not static (values change it).
    auto live = [&](double v) {
      DrawList stat;
      build_static(m, 1.0, {}, stat);
      DrawList l = frame(m, {{k.signal, v}});
      std::vector<dsl::HudColor> out;
      for (std::size_t i = stat.prims.size(); i < l.prims.size(); ++i)
        if (l.prims[i].kind != PrimKind::text || l.prims[i].style.alpha == 1.0) out.push_back(l.prims[i].style.color);
      return out;
    };
    auto all = [&](const std::vector<dsl::HudColor>& cs, dsl::HudColor c) {
      return !cs.empty() && std::all_of(cs.begin(), cs.end(), [&](auto x) { return same(x, c); });
    };
    EXPECT_TRUE(all(live(k.inside), pal.warning)) << k.g.name;
    EXPECT_TRUE(all(live(k.outside), pal.primary)) << k.g.name;
    EXPECT_TRUE(all(live(k.critical), pal.danger)) << k.g.name << ": critical wins over warning";
  }
}

// A bar's recommended band sits in the column beside the tape, its mark is a tick across the tape
// and a wedge beyond the band, with the mark's text after it.
TEST(BarPrimitives, BandAndMarkWithItsText) {
  HudModel m(one(height_bar({}, 0)));
  const auto& pal = m.layout().palette;
  DrawList l = frame(m, {{"bucket.height", 1.0}});
  const double s = 0.8, x1 = 0.5 + 0.5 * 0.16 * s;
  int band = 0, tick = 0;
  for (const auto* p : of_kind(l, PrimKind::line)) {
    if (!same(p->style.color, pal.recommended)) continue;
    if (std::abs(p->points[0].x - (x1 + dsl::bar_metrics::column * s)) < 1e-9) ++band;
    if (std::abs(p->points[0].y - p->points[1].y) < 1e-12 && p->points[1].x <= x1 + 1e-12) ++tick;
  }
  EXPECT_EQ(band, 1);
  EXPECT_EQ(tick, 1);
  const Primitive* dig = nullptr;
  for (const auto* p : of_kind(l, PrimKind::text))
    if (p->text == "dig") dig = p;
  ASSERT_NE(dig, nullptr) << "the mark's text is drawn";
  EXPECT_GT(dig->center.x, x1 + dsl::bar_metrics::mark_base * s);
  for (const auto* p : of_kind(l, PrimKind::polygon))
    if (same(p->style.color, pal.recommended)) {
      for (const auto& q : p->points) EXPECT_GE(q.x, x1 + dsl::bar_metrics::column * s) << "the wedge leaves the band free";
    }
}

// The bar's critical outline encloses its caption and labels with room to spare.
TEST(BarPrimitives, CriticalOutlineClearsCaptionAndLabels) {
  auto g = height_bar({}, 0);
  std::get<dsl::BarDesc>(g.body).critical = {{{3.0, 3.5}, dsl::CriticalCue::outline, {}}};
  HudModel m(one(g));
  DrawList l = frame(m, {{"bucket.height", 3.2}});
  double ox0 = 1e9, oy0 = 1e9;
  for (const auto* p : of_kind(l, PrimKind::polyline))
    if (same(p->style.color, m.layout().palette.danger))
      for (const auto& q : p->points) ox0 = std::min(ox0, q.x), oy0 = std::min(oy0, q.y);
  ASSERT_LT(ox0, 1e9) << "an outline is drawn";
  for (const auto* p : of_kind(l, PrimKind::text)) {
    double half = 0.5 * p->em, left = p->h == HAnchor::right ? p->center.x - dsl::text_width_em(p->text) * p->em
                                : p->h == HAnchor::center ? p->center.x - 0.5 * dsl::text_width_em(p->text) * p->em
                                                          : p->center.x;
    EXPECT_GT(p->center.y - half, oy0) << p->text << " below the outline's top";
    EXPECT_GT(left, ox0) << p->text << " right of the outline's left side";
  }
}

// A digital readout: the unit is printed once, after the value, unless the caption names it; the
// critical outline hugs the value drawn, not the widest value the box leaves room for.
TEST(DigitalPrimitives, UnitOnceAndOutlineHugsTheValue) {
  auto g = weight_digital({}, 0);
  HudModel plain(one(g));
  EXPECT_TRUE(has_text(frame(plain, {{"bucket.mass", 450}}), "kg"));
  std::get<dsl::DigitalDesc>(g.body).caption = "LOAD kg";
  HudModel named(one(g));
  DrawList l = frame(named, {{"bucket.mass", 450}});
  EXPECT_TRUE(has_text(l, "LOAD kg"));
  EXPECT_FALSE(has_text(l, "kg")) << "the caption names the unit";
  g = weight_digital({}, 0);
  std::get<dsl::DigitalDesc>(g.body).range = {0, 20000};
  std::get<dsl::DigitalDesc>(g.body).critical = {{{600, 1e9}, dsl::CriticalCue::outline, {}}};
  HudModel m(one(g));
  auto outline_width = [&](double v) {
    double x0 = 1e9, x1 = -1e9;
    for (const auto* p : of_kind(frame(m, {{"bucket.mass", v}}), PrimKind::polyline))
      if (same(p->style.color, m.layout().palette.danger))
        for (const auto& q : p->points) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    return x1 - x0;
  };
  const double s = 0.8, pad = 2 * dsl::digital_metrics::outline_pad * s;
  const double unit = dsl::digital_metrics::unit_gap * s + dsl::text_width_em("kg") * dsl::digital_metrics::unit_em * s;
  EXPECT_NEAR(outline_width(650), dsl::text_width_em("650") * s + unit + pad, 1e-9);
  EXPECT_NEAR(outline_width(15000), dsl::text_width_em("15000") * s + unit + pad, 1e-9);
  EXPECT_LT(outline_width(650), dsl::gauge_box(m.layout().gauges[0], 1.0).width());
}

TEST(RecommendedMarks, AreGreenWedgesAtTheirValue) {
  HudModel m(one(tilt_arc({}, 0)));
  const auto& pal = m.layout().palette;
  int wedges = 0;
  for (const auto& p : frame(m, {{"bucket.tilt", 0.3}}).prims)
    if (p.kind == PrimKind::polygon && same(p.style.color, pal.recommended)) {
      ++wedges;
      // The 0 deg mark of a -60..+60 deg arc points straight up: tip and base share x.
      EXPECT_NEAR(p.points[0].x, 0.5, 1e-9);
      EXPECT_LT(p.points[0].y, 0.5);
    }
  EXPECT_EQ(wedges, 1);
}

TEST(Highlight, DrawsARingInTheRequestedColour) {
  HudModel m(one(height_bar({}, 0)));
  const auto& pal = m.layout().palette;
  std::vector<Highlight> hl{Highlight::recommended};
  auto count = [&](const DrawList& l) {
    int n = 0;
    for (const auto* p : of_kind(l, PrimKind::polyline))
      if (p->closed && same(p->style.color, pal.recommended)) ++n;
    return n;
  };
  EXPECT_EQ(count(frame(m, {{"bucket.height", 0.2}}, 0.0, hl)), 1);
  EXPECT_EQ(count(frame(m, {{"bucket.height", 0.2}})), 0);
}

TEST(Visibility, MaskConditionsAndBrakeThreshold) {
  HudModel m(banner_layout());
  const std::size_t fuel_banner = static_cast<std::size_t>(m.layout().index_of("out_of_fuel"));
  const std::size_t roll_banner = static_cast<std::size_t>(m.layout().index_of("rollover"));
  const std::size_t brake = static_cast<std::size_t>(m.layout().index_of("brake"));
  const std::size_t tach = static_cast<std::size_t>(m.layout().index_of("tach"));
  auto shown = [&](std::map<std::string, double> v, std::size_t g, double t = 0.1,
                   std::span<const std::uint8_t> vis = {}) {
    std::vector<double> vals = values_for(m, v);
    FrameInput in;
    in.values = vals;
    in.time = t;
    in.visible = vis;
    return gauge_shown(m, g, in);
  };
  EXPECT_FALSE(shown({{"fuel.level", 0.5}}, fuel_banner));
  EXPECT_TRUE(shown({{"fuel.level", 0.005}}, fuel_banner));
  EXPECT_FALSE(shown({{"fuel.level", 0.005}}, fuel_banner, 0.85)) << "danger banner blinks at 1 Hz, 70% on";
  EXPECT_TRUE(shown({{"cabin.roll", -21 * kDeg}, {"fuel.level", 0.5}}, roll_banner)) << "|roll| >= 20 deg";
  EXPECT_FALSE(shown({{"cabin.roll", 19 * kDeg}, {"fuel.level", 0.5}}, roll_banner));
  EXPECT_FALSE(shown({{"brake.pedal", 0.0}}, brake));
  EXPECT_TRUE(shown({{"brake.pedal", 0.6}}, brake));
  std::vector<std::uint8_t> vis(m.gauge_count(), 1);
  vis[tach] = 0;
  EXPECT_FALSE(shown({}, tach, 0.0, vis));
  EXPECT_TRUE(shown({}, tach, 0.0));
  // Hidden gauges draw nothing at all.
  std::vector<double> vals = values_for(m, {});
  FrameInput in;
  in.values = vals;
  in.visible = vis;
  DrawList l;
  build_frame(m, 16.0 / 9.0, in, l);
  for (const auto& p : l.prims) EXPECT_NE(p.gauge, static_cast<int>(tach));
}

// The static list never depends on the values; the dynamic list never repeats a static part.
TEST(StaticDynamicSplit, StaticPartsIgnoreValues) {
  HudModel m(default_layout());
  DrawList a, b;
  build_static(m, 16.0 / 9.0, {}, a);
  build_static(m, 16.0 / 9.0, {}, b);
  ASSERT_EQ(a.prims.size(), b.prims.size());
  EXPECT_GT(a.prims.size(), 100u);
  std::vector<double> v1 = values_for(m, {{"engine.speed", 100.0}}), v2 = values_for(m, {{"engine.speed", 200.0}});
  FrameInput i1, i2;
  i1.values = v1;
  i2.values = v2;
  DrawList d1, d2;
  build_dynamic(m, 16.0 / 9.0, i1, d1);
  build_dynamic(m, 16.0 / 9.0, i2, d2);
  EXPECT_EQ(d1.prims.size(), d2.prims.size());
  EXPECT_LT(d1.prims.size(), a.prims.size()) << "most of the HUD is static";
}

TEST(GaugeKinds, EveryKindDrawsSomething) {
  std::vector<dsl::GaugeDesc> gauges{tachometer({}, 0), roll_inclinometer({}, 0), height_bar({}, 0), tilt_arc({}, 0),
                                     weight_digital({}, 0), gear_sign({}, 0), brake_sign({}, 0),
                                     banner("b", "ROLLOVER", "", dsl::BannerPriority::info, {}, 0),
                                     gauge("t", "", {}, 0.1, dsl::TextDesc{"Fill the bucket"}),
                                     gauge("i", "", {}, 0.1, dsl::ImageDesc{"x.png"})};
  for (const auto& g : gauges) {
    HudModel m(one(g));
    DrawList l = frame(m, {{"brake.pedal", 1.0}, {"gear", 1}});
    EXPECT_FALSE(l.prims.empty()) << g.name;
    for (const auto& p : l.prims) EXPECT_EQ(p.gauge, 0);
  }
}

TEST(GearSign, ShowsTheEngagedGearAndTheGate) {
  HudModel m(one(gear_sign({}, 0)));
  DrawList l = frame(m, {{"gear", -1}});
  // The big letter is the first text; the gate follows with the engaged gear at full opacity.
  auto t = of_kind(l, PrimKind::text);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[0]->text, "R");
  EXPECT_DOUBLE_EQ(t[1]->style.alpha, 1.0);  // R in the gate
  EXPECT_DOUBLE_EQ(t[2]->style.alpha, 0.5);  // N
}

TEST(NeedleFilter, FirstOrderStepResponse) {
  HudModel m(one(tachometer({}, 0)));  // damping 0.08 s
  NeedleFilter f(m);
  std::vector<double> v{0.0};
  f.update(v, 0.01);  // the first update primes
  EXPECT_EQ(f.displayed()[0], 0.0);
  v[0] = 100.0;
  for (int i = 0; i < 8; ++i) f.update(v, 0.01);  // one time constant
  EXPECT_NEAR(f.displayed()[0], 100.0 * (1.0 - std::exp(-1.0)), 1e-9);
  f.reset(v);
  EXPECT_EQ(f.displayed()[0], 100.0);
  // Undamped gauges follow immediately.
  HudModel u(one(weight_digital({}, 0)));
  NeedleFilter g(u);
  g.update(std::vector<double>{3.0}, 0.01);
  g.update(std::vector<double>{7.0}, 0.01);
  EXPECT_EQ(g.displayed()[0], 7.0);
}

TEST(NeedleFilter, DisplayedValuesDriveTheNeedle) {
  HudModel m(one(tachometer({}, 0)));
  std::vector<double> raw{2500 * kRpm}, shown{1250 * kRpm};
  FrameInput in;
  in.values = raw;
  in.displayed = shown;
  EXPECT_DOUBLE_EQ(gauge_value(m, 0, in), 1250 * kRpm);
}

TEST(FormatValue, NeverThrowsNeverNegativeZero) {
  EXPECT_EQ(format_value("{:.0f}", -0.3), "0");
  EXPECT_EQ(format_value("{:.1f} m", -0.04), "0.0 m");
  EXPECT_EQ(format_value("{:.0f}", -12.6), "-13");
  EXPECT_EQ(format_value("{:.2f", 1.0), "?");
  EXPECT_EQ(format_value("{:.0f}", std::nan("")), "--");
}

TEST(Determinism, SameInputSameDrawList) {
  HudModel m(default_layout());
  auto a = frame(m, {{"engine.speed", 123.0}, {"fuel.level", 0.05}}, 1.23);
  auto b = frame(m, {{"engine.speed", 123.0}, {"fuel.level", 0.05}}, 1.23);
  ASSERT_EQ(a.prims.size(), b.prims.size());
  for (std::size_t i = 0; i < a.prims.size(); ++i) {
    ASSERT_EQ(a.prims[i].points.size(), b.prims[i].points.size());
    for (std::size_t k = 0; k < a.prims[i].points.size(); ++k) {
      EXPECT_EQ(a.prims[i].points[k].x, b.prims[i].points[k].x);
      EXPECT_EQ(a.prims[i].points[k].y, b.prims[i].points[k].y);
    }
    EXPECT_EQ(a.prims[i].text, b.prims[i].text);
  }
}


// Issue 19: a number format of a huge width and a tick step tiny against its range's magnitude
// are errors in hudlint (E026); the renderer draws them bounded all the same (no 1 GB string, no
// endless tick loop).
TEST(RenderLimits, HugeFormatWidthIsNotFormatted) {
  EXPECT_EQ(format_value("{:1000000000.0f}", 1.0), "?");
  EXPECT_EQ(format_value("{:.999f}", 1.0), "?");
  EXPECT_EQ(format_value("{:8.2f}", 1.0), "    1.00");
  EXPECT_EQ(format_value("{{:99}} {:.0f}", 2.0), "{:99} 2");
}

TEST(RenderLimits, TinyTickStepAgainstTheRangeIsBounded) {
  dsl::GaugeDesc g = tachometer({}, 0);
  auto& d = std::get<dsl::AnalogDialDesc>(g.body);
  d.range = {1e17, 1e17 + 256};
  d.major_step = 1;
  d.minor_step = 0.5;
  d.critical.clear();
  d.recommended.clear();
  HudModel m(one(g));
  DrawList l = frame(m, {{"engine.speed", 1e17}});
  EXPECT_LT(l.prims.size(), 2000u);
}

}  // namespace
}  // namespace hudsim::hud::testing

namespace hudsim::hud::testing {
namespace {

// The texts a frame draws.
std::vector<std::string> texts(const HudModel& m, const FrameInput& in) {
  DrawList out;
  build_frame(m, 16.0 / 9.0, in, out);
  std::vector<std::string> t;
  for (const auto& p : out.prims)
    if (p.kind == PrimKind::text) t.push_back(p.text);
  return t;
}
bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// Banners in one slot queue (issue 20): the highest priority that holds is drawn, "+N" counts the
// others; at the same priority the one declared first; a blinking banner keeps its place in its
// off phase; the scenario's banner joins the queue of the layout's banner slot.
TEST(BannerQueue, OneSlotDrawsOneBannerByPriority) {
  dsl::HudLayout L = banner_layout();  // out_of_fuel then rollover, both danger, one slot
  HudModel m(L);
  std::vector<double> v(m.signals().size(), 0.0);
  v[static_cast<std::size_t>(m.slot("fuel.level"))] = 0.005;
  v[static_cast<std::size_t>(m.slot("cabin.roll"))] = 25 * kDeg;
  FrameInput in;
  in.values = v;
  in.time = 0.1;
  auto t = texts(m, in);
  EXPECT_TRUE(has(t, "OUT OF FUEL"));
  EXPECT_FALSE(has(t, "ROLLOVER")) << "never drawn over each other";
  EXPECT_TRUE(has(t, "+1"));
  in.time = 0.85;  // out_of_fuel blinks off: rollover still waits
  t = texts(m, in);
  EXPECT_FALSE(has(t, "ROLLOVER"));
  EXPECT_FALSE(has(t, "OUT OF FUEL"));
  // A higher priority wins whatever the order.
  std::get<dsl::BannerDesc>(L.gauges[static_cast<std::size_t>(L.index_of("out_of_fuel"))].body).priority =
      dsl::BannerPriority::warning;
  HudModel w(L);
  in.time = 0.1;
  t = texts(w, in);
  EXPECT_TRUE(has(t, "ROLLOVER"));
  EXPECT_FALSE(has(t, "OUT OF FUEL"));
  // Alone, a banner has no count.
  v[static_cast<std::size_t>(m.slot("cabin.roll"))] = 0.0;
  t = texts(m, in);
  EXPECT_TRUE(has(t, "OUT OF FUEL"));
  EXPECT_FALSE(has(t, "+1"));
  // The scenario's banner (a breakdown) wins a tie with the layout's banners in its slot.
  in.banner.active = true;
  in.banner.text = "ENGINE STALLED";
  in.banner.priority = dsl::BannerPriority::danger;
  t = texts(m, in);
  EXPECT_TRUE(has(t, "ENGINE STALLED"));
  EXPECT_FALSE(has(t, "OUT OF FUEL"));
  EXPECT_TRUE(has(t, "+1"));
}

// A gauge's `when` with a hold time needs memory across frames: GaugeConditions keeps it.
TEST(GaugeConditions, AHoldTimeHoldsAcrossFrames) {
  dsl::HudLayout L = banner_layout();
  dsl::GaugeDesc& oof = L.gauges[static_cast<std::size_t>(L.index_of("out_of_fuel"))];
  dsl::CondNode hold;
  hold.op = dsl::CondOp::Hold;
  hold.a = static_cast<int32_t>(oof.shown_when.nodes.size()) - 1;
  hold.k = 2.0;  // fuel.level <= 1 % for 2 s
  oof.shown_when.nodes.push_back(hold);
  HudModel m(L);
  const auto i = static_cast<std::size_t>(m.layout().index_of("out_of_fuel"));
  GaugeConditions c(m);
  std::vector<double> v(m.signals().size(), 0.0);
  v[static_cast<std::size_t>(m.slot("fuel.level"))] = 0.005;
  c.update(v, 0.0);
  EXPECT_EQ(c.holds()[i], 0);
  c.update(v, 1.9);
  EXPECT_EQ(c.holds()[i], 0);
  c.update(v, 2.0);
  EXPECT_EQ(c.holds()[i], 1);
  FrameInput in;
  in.values = v;
  in.time = 2.0;
  in.when = c.holds();
  EXPECT_TRUE(gauge_holds(m, i, in));
  in.when = {};  // without the state, this frame alone: the hold has not begun
  EXPECT_FALSE(gauge_holds(m, i, in));
  // A non-finite value never holds.
  v[static_cast<std::size_t>(m.slot("fuel.level"))] = std::nan("");
  c.update(v, 2.1);
  EXPECT_EQ(c.holds()[i], 0);
}

}  // namespace
}  // namespace hudsim::hud::testing
