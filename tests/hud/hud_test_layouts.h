// Layouts built in C++ for the HUD tests: one gauge of each kind, and the paper's default HUD
// (the same one content/hud/default.hud describes).
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <stdexcept>

#include "dsl/desc_hud.h"
#include "dsl/dsl.h"
#include "hud/hud_primitives.h"

namespace hudsim::hud::testing {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;
inline constexpr double kRpm = 2.0 * kPi / 60.0;  // rad/s per rpm
inline constexpr double kKmh = 1.0 / 3.6;         // m/s per km/h

inline dsl::DisplayUnit unit_rpm() { return {"rpm", 1.0 / kRpm, 0.0}; }
inline dsl::DisplayUnit unit_kmh() { return {"km/h", 3.6, 0.0}; }
inline dsl::DisplayUnit unit_deg() { return {"deg", 1.0 / kDeg, 0.0}; }
inline dsl::DisplayUnit unit_pct() { return {"%", 100.0, 0.0}; }

inline dsl::GaugeDesc gauge(std::string name, std::string source, dsl::HudVec2 at, double size, dsl::GaugeBody body) {
  dsl::GaugeDesc g;
  g.name = std::move(name);
  g.source = std::move(source);
  g.at = at;
  g.size = size;
  g.body = std::move(body);
  return g;
}

inline dsl::GaugeDesc tachometer(dsl::HudVec2 at, double size) {
  dsl::AnalogDialDesc d;
  d.range = {0, 2500 * kRpm};
  d.major_step = 500 * kRpm;
  d.minor_step = 100 * kRpm;
  d.label_scale = 100;
  d.critical = {{{2200 * kRpm, 2500 * kRpm}, dsl::CriticalCue::blink_and_outline, {2.0, 0.5}}};
  d.recommended = {{1800 * kRpm, "PTO"}};
  d.caption = "RPM x100";
  d.digital = true;
  auto g = gauge("tach", "engine.speed", at, size, d);
  g.unit = unit_rpm();
  g.damping = 0.08;
  return g;
}

inline dsl::GaugeDesc speedometer(dsl::HudVec2 at, double size) {
  dsl::AnalogDialDesc d;
  d.range = {0, 40 * kKmh};
  d.major_step = 10 * kKmh;
  d.minor_step = 2 * kKmh;
  d.caption = "km/h";
  d.digital = true;
  auto g = gauge("speed", "vehicle.speed", at, size, d);
  g.unit = unit_kmh();
  g.damping = 0.08;
  return g;
}

inline dsl::GaugeDesc fuel_gauge(dsl::HudVec2 at, double size) {
  dsl::AnalogDialDesc d;
  d.range = {0, 1};
  d.start_angle = -120 * kDeg;
  d.sweep = 240 * kDeg;
  d.major_step = 0.25;
  d.minor_step = 0.125;
  d.labels = {{0, "E"}, {0.5, "1/2"}, {1, "F"}};
  d.critical = {{{0, 0.10}, dsl::CriticalCue::blink_and_outline, {1.5, 0.5}}};
  d.caption = "FUEL";
  auto g = gauge("fuel", "fuel.level", at, size, d);
  g.unit = unit_pct();
  return g;
}

inline dsl::GaugeDesc roll_inclinometer(dsl::HudVec2 at, double size) {
  dsl::InclinometerDesc d;
  d.range = 45 * kDeg;
  d.limit = 20 * kDeg;
  d.major_step = 10 * kDeg;
  d.minor_step = 5 * kDeg;
  d.critical = {{15 * kDeg, 90 * kDeg}, dsl::CriticalCue::blink_and_outline, {2.0, 0.5}};
  auto g = gauge("roll", "cabin.roll", at, size, d);
  g.unit = unit_deg();
  return g;
}

inline dsl::GaugeDesc height_bar(dsl::HudVec2 at, double size) {
  dsl::BarDesc d;
  d.range = {-0.5, 3.5};
  d.major_step = 1.0;
  d.minor_step = 0.25;
  d.label_format = "{:.0f}";
  d.recommended_bands = {{0.1, 0.3}};
  d.recommended = {{0.2, "dig"}};
  d.caption = "LIFT m";
  d.digital_format = "{:.2f}";
  auto g = gauge("lift", "bucket.height", at, size, d);
  g.unit = {"m", 1.0, 0.0};
  return g;
}

inline dsl::GaugeDesc tilt_arc(dsl::HudVec2 at, double size) {
  dsl::ArcDesc d;
  d.range = {-45 * kDeg, 45 * kDeg};
  d.start_angle = -60 * kDeg;
  d.sweep = 120 * kDeg;
  d.major_step = 30 * kDeg;
  d.minor_step = 10 * kDeg;
  d.recommended = {{0.0, "level"}};
  d.recommended_bands = {{-5 * kDeg, 5 * kDeg}};
  d.caption = "TILT";
  auto g = gauge("tilt", "bucket.tilt", at, size, d);
  g.unit = unit_deg();
  return g;
}

inline dsl::GaugeDesc weight_digital(dsl::HudVec2 at, double size) {
  dsl::DigitalDesc d;
  d.format = "{:.0f}";
  d.caption = "LOAD";
  auto g = gauge("load", "bucket.mass", at, size, d);
  g.unit = {"kg", 1.0, 0.0};
  return g;
}

inline dsl::GaugeDesc gear_sign(dsl::HudVec2 at, double size) {
  return gauge("gear", "gear", at, size, dsl::GearSignDesc{});
}

inline dsl::GaugeDesc brake_sign(dsl::HudVec2 at, double size) {
  return gauge("brake", "brake.pedal", at, size, dsl::BrakeSignDesc{0.05, "P"});
}

inline dsl::GaugeDesc banner(std::string name, std::string text, std::string detail, dsl::BannerPriority prio,
                             dsl::HudVec2 at, double size) {
  dsl::BannerDesc b;
  b.text = std::move(text);
  b.detail = std::move(detail);
  b.priority = prio;
  auto g = gauge(std::move(name), "", at, size, b);
  if (prio == dsl::BannerPriority::danger) g.blink = {1.0, 0.7};
  return g;
}

inline std::string fuel_pump_png() { return std::string(HUDSIM_CONTENT_DIR) + "/images/fuel_pump.png"; }

// The paper's HUD (Table 1): tachometer, speedometer, roll inclinometer, gear indicator, fuel gauge,
// bucket height, tilt and weight, gear and brake signs; the scenario's message area and banner slot
// (content/hud/default.hud).
inline dsl::HudLayout default_layout() {
  dsl::HudLayout L;
  L.name = "default";
  L.gauges.push_back(tachometer({0.085, 0.80}, 0.27));
  L.gauges.push_back(speedometer({0.24, 0.80}, 0.27));
  L.gauges.push_back(fuel_gauge({0.375, 0.83}, 0.20));
  L.gauges.push_back(roll_inclinometer({0.50, 0.15}, 0.26));
  L.gauges.push_back(gear_sign({0.50, 0.84}, 0.15));
  L.gauges.push_back(brake_sign({0.59, 0.85}, 0.10));
  L.gauges.push_back(height_bar({0.785, 0.60}, 0.36));
  L.gauges.push_back(tilt_arc({0.925, 0.52}, 0.22));
  L.gauges.push_back(weight_digital({0.925, 0.78}, 0.08));
  L.messages = {{0.5, 0.62}, 0.06};
  L.alarms = {{0.5, 0.42}, 0.12};
  return L;
}

// The default layout with two banner gauges shown by their own conditions (out of fuel, rollover):
// the banner kind, for layouts without a scenario.
inline dsl::HudLayout banner_layout() {
  dsl::HudLayout L = default_layout();
  {
    auto g = banner("out_of_fuel", "OUT OF FUEL", "Breakdown: the engine stopped", dsl::BannerPriority::danger,
                    {0.5, 0.42}, 0.12);
    g.shown_when = dsl::comparison_condition("fuel.level", dsl::CondOp::Le, 0.01);
    std::get<dsl::BannerDesc>(g.body).image = fuel_pump_png();
    L.gauges.push_back(g);
  }
  {
    auto g = banner("rollover", "ROLLOVER", "Breakdown: roll limit 20\u00b0 exceeded", dsl::BannerPriority::danger,
                    {0.5, 0.42}, 0.12);
    g.shown_when = dsl::comparison_condition("cabin.roll", dsl::CondOp::Ge, 20 * kDeg, true);
    L.gauges.push_back(g);
  }
  return L;
}

// The product's default layout, loaded from content/hud/default.hud (throws with the diagnostics).
inline dsl::HudLayout load_default_hud() {
  dsl::Session session;
  dsl::HudLayout layout;
  bool ok = dsl::load_hud(session, std::string(HUDSIM_CONTENT_DIR) + "/hud/default.hud", layout);
  if (!ok || session.diags.warning_count() > 0) throw std::runtime_error(session.diags.render_text());
  return layout;
}

// Signal values by name -> the slot vector of a model (unknown names are ignored here).
inline std::vector<double> values_for(const HudModel& m, const std::map<std::string, double>& v) {
  std::vector<double> out(m.signals().size(), 0.0);
  for (const auto& [name, x] : v) {
    int s = m.slot(name);
    if (s >= 0) out[s] = x;
  }
  return out;
}

}  // namespace hudsim::hud::testing
