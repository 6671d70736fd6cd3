// Typed description of a HUD layout: viewing geometry, palette, gauges, images, messages, banners.
// Plain data in SI units, filled by the hud schema loader in dsl/ (schema_hud.cpp) and read by hud/.
//
// Conventions
//  * Signal values are SI (rad, rad/s, m, m/s, kg, fraction 0..1 for levels). Every range, band, tick
//    step and mark below is in the SI unit of the gauge's source signal. `DisplayUnit` converts a
//    value for labels and digital readouts only (display = value * scale + offset).
//  * Windshield-relative geometry: the HUD area is the part of the windshield the HUD draws into.
//    Positions `at` are fractions of the area: x in [0,1] left to right, y in [0,1] top to bottom.
//    Lengths (`size`, font heights, stroke widths) are fractions of the area HEIGHT, so dials stay
//    round at any aspect ratio and resolution.
//  * Angles are rad. Dial angles are measured clockwise from 12 o'clock (screen up).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dsl/dsl_condition.h"

namespace hudsim::dsl {

// sRGB colour, 8 bits per channel.
struct HudColor {
  std::uint8_t r = 255, g = 255, b = 255;
  friend constexpr bool operator==(HudColor, HudColor) = default;
};

struct HudVec2 {
  double x = 0.0, y = 0.0;
};

// A rectangle in fractions of an enclosing area (x, y top-left corner; w, h extent).
struct HudRect {
  double x = 0.0, y = 0.0, w = 1.0, h = 1.0;
};

// How values of the source signal are shown: display = value * scale + offset, printed with `name`.
// E.g. rad/s -> rpm: scale 60/(2 pi), name "rpm"; fraction -> %: scale 100, name "%".
struct DisplayUnit {
  std::string name;  // "rpm", "km/h", "deg", "%", "kg", "m"; empty for none
  double scale = 1.0;
  double offset = 0.0;
};

// A closed value interval [lo, hi] in the source signal's SI unit.
struct ValueBand {
  double lo = 0.0, hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
};

// A value with an optional short label ("dig", "E", "F").
struct ValueMark {
  double value = 0.0;
  std::string label;
};

// Blinking: on for `duty` of each period. frequency_hz == 0 means steady.
struct Blink {
  double frequency_hz = 0.0;
  double duty = 0.5;
  bool enabled() const { return frequency_hz > 0.0; }
};

// The second cue that accompanies red (colour alone must never carry a critical state).
enum class CriticalCue { none, blink, outline, blink_and_outline };

// A value band drawn in the danger colour; while the value is inside, the gauge's live parts turn
// red and show `cue`.
struct CriticalBand {
  ValueBand band;
  CriticalCue cue = CriticalCue::blink_and_outline;
  Blink blink{2.0, 0.5};
};

// Colour roles of the palette. A layout uses at most these four hues (plus the neutral halo).
enum class HudColorRole { primary, recommended, warning, danger };

struct HudPalette {
  HudColor primary{236, 244, 250};     // near-white: scales, needles, text
  HudColor recommended{64, 224, 128};  // green: recommended marks and bands, highlights
  HudColor warning{255, 176, 32};      // amber: warning banners, caution
  HudColor danger{255, 59, 48};        // red: critical bands and values, danger banners
  HudColor halo{0, 0, 0};              // dark outline behind every stroke and glyph
  double halo_alpha = 0.88;            // opacity of the halo
  double halo_width = 0.0028;          // extra width of the halo on each side (area heights)
  double stroke_width = 0.0034;        // standard stroke (area heights)
  double fine_stroke_width = 0.0022;   // minor ticks
  double face_alpha = 0.34;            // opacity of the dark disc behind dials (0 = none)
  const HudColor& of(HudColorRole role) const {
    switch (role) {
      case HudColorRole::recommended: return recommended;
      case HudColorRole::warning: return warning;
      case HudColorRole::danger: return danger;
      default: return primary;
    }
  }
};

// Where the HUD is seen from, used by the legibility checks and to place the area in the view.
struct HudViewing {
  double eye_distance = 0.9;        // m, eye to the HUD's (virtual) image plane
  double area_width = 1.10;         // m, physical width of the HUD area on the windshield
  double area_height = 0.62;        // m, physical height of the HUD area
  double pixels_per_degree = 20.0;  // angular resolution of the target display at the eye
  double reference_aspect = 16.0 / 9.0;  // aspect (w/h) at which layouts are checked for overlaps
  double clutter_limit = 0.30;      // share of the HUD area gauges may cover before hudlint warns
  int max_visible_gauges = 12;      // gauges visible at once before hudlint warns
  HudRect area_in_view{0.0, 0.0, 1.0, 1.0};  // the HUD area inside the view image (fractions)
  // Worst-case backgrounds the HUD must stay legible over (bright sky, dark soil, ...).
  std::vector<HudColor> worst_backgrounds{{214, 230, 245}, {58, 46, 36}};
};

enum class GaugeKind {
  analog_dial,
  inclinometer,
  bar,
  arc,
  digital,
  image,
  text,
  gear_sign,
  brake_sign,
  banner,
};

// Analog dial: tachometer, speedometer, fuel.
struct AnalogDialDesc {
  ValueBand range;                    // lo..hi (lo < hi)
  double start_angle = -2.356194490;  // angle of range.lo (default -135 deg)
  double sweep = 4.712388980;         // angle from lo to hi (default 270 deg), clockwise positive
  double major_step = 0.0;            // tick spacing; 0 = no major ticks
  double minor_step = 0.0;            // 0 = no minor ticks
  double label_scale = 1.0;           // labels print display value / label_scale (rpm x100)
  std::string label_format = "{:.0f}";
  std::vector<ValueMark> labels;      // explicit labels; replace the per-major-tick labels if set
  std::vector<CriticalBand> critical;
  std::vector<ValueBand> warning;     // amber arcs; inside one the live parts turn amber
  std::vector<ValueMark> recommended;
  std::vector<ValueBand> recommended_bands;
  std::string caption;                // small text inside ("RPM x100", "km/h", "FUEL")
  bool digital = false;               // digital value inside the dial
  std::string digital_format = "{:.0f}";
};

// Roll inclinometer: a rear-view tractor silhouette that tilts, on a scale with limit marks.
struct InclinometerDesc {
  double range = 0.6981317008;   // scale shows -range..+range (default 40 deg)
  double limit = 0.3490658504;   // rollover limit (default 20 deg), drawn as red marks on both sides
  double major_step = 0.1745329252;  // 10 deg
  double minor_step = 0.0872664626;  // 5 deg
  CriticalBand critical{{0.2617993878, 1e9}, CriticalCue::blink_and_outline, {2.0, 0.5}};  // |roll| >= 15 deg
  std::vector<ValueBand> warning;  // amber bands of |roll|; inside one the live parts turn amber
  bool digital = true;
  std::string digital_format = "{:.0f}\u00b0";
};

// Vertical bar / tape: bucket height.
struct BarDesc {
  ValueBand range;
  double aspect = 0.16;  // width / height of the bar's box
  double major_step = 0.0;
  double minor_step = 0.0;
  std::string label_format = "{:.1f}";
  std::vector<ValueBand> recommended_bands;
  std::vector<ValueMark> recommended;
  std::vector<CriticalBand> critical;
  std::vector<ValueBand> warning;  // amber bands; inside one the live parts turn amber
  std::string caption;
  bool digital = true;
  std::string digital_format = "{:.2f}";
};

// Arc gauge: bucket tilt, a pointer on a circular scale.
struct ArcDesc {
  ValueBand range;
  double start_angle = -1.0471975512;  // -60 deg
  double sweep = 2.0943951024;         // 120 deg
  double major_step = 0.0;
  double minor_step = 0.0;
  std::string label_format = "{:.0f}";
  std::vector<ValueMark> recommended;
  std::vector<ValueBand> recommended_bands;
  std::vector<CriticalBand> critical;
  std::vector<ValueBand> warning;  // amber bands; inside one the live parts turn amber
  std::string caption;
  bool digital = true;
  std::string digital_format = "{:.0f}\u00b0";
};

enum class TextAnchor { left, center, right };

// Digital readout: weight, speed, gear number.
struct DigitalDesc {
  std::string format = "{:.0f}";  // fmt-style, applied to the display value
  TextAnchor anchor = TextAnchor::center;
  std::string caption;            // small label above ("LOAD"); naming the unit, it replaces the unit after the value
  std::vector<CriticalBand> critical;
  std::vector<ValueBand> warning;  // amber bands; inside one the value turns amber
  ValueBand range;                 // the values expected, for the box's width (lo == hi: none, "888" is assumed)
};

struct ImageDesc {
  std::string path;  // PNG with alpha, resolved against the layout file's folder by the loader
};

struct TextDesc {
  std::string text;
  TextAnchor anchor = TextAnchor::center;
};

// Gear sign: the current gear large, with the gate (R N 1 2 3 4) small underneath.
struct GearSignDesc {
  std::vector<ValueMark> gears{{-1, "R"}, {0, "N"}, {1, "1"}, {2, "2"}, {3, "3"}, {4, "4"}};
};

// Brake sign (ISO 7000-0239 style: circle, side arcs, letter inside); shown while source > threshold.
struct BrakeSignDesc {
  double threshold = 0.05;
  std::string letter = "P";
};

enum class BannerPriority { info, warning, danger };

// Alarm / breakdown banner: a framed message across the centre.
struct BannerDesc {
  std::string text;
  std::string detail;  // second, smaller line
  BannerPriority priority = BannerPriority::warning;
  std::string image;   // optional icon PNG
};

// Alternatives in the order of GaugeKind.
using GaugeBody = std::variant<AnalogDialDesc, InclinometerDesc, BarDesc, ArcDesc, DigitalDesc, ImageDesc,
                               TextDesc, GearSignDesc, BrakeSignDesc, BannerDesc>;

struct GaugeDesc {
  std::string name;     // unique; the scenario addresses gauges by it (show/hide/highlight)
  std::string source;   // bound signal name (empty for image/text/banner without a value)
  DisplayUnit unit;     // labels and digital values
  HudVec2 at{0.5, 0.5}; // centre of the gauge (area fractions)
  double size = 0.1;    // overall height (dial diameter, bar height, text em height; area heights)
  std::optional<HudColor> color;  // overrides palette.primary for this gauge's live parts
  double damping = 0.0;  // needle time constant (s), first order; 0 = none
  bool visible = true;   // initial visibility; the scenario may show/hide by name
  // `when <condition>`: shown only while it holds (any condition: and, or, not, for, deadband), in
  // addition to the scenario's visibility. Empty: always.
  ConditionProgram shown_when;
  Blink blink;           // whole-gauge blinking (banners, messages)
  GaugeBody body;
  // The kind follows the body (GaugeBody lists the kinds in GaugeKind's order).
  GaugeKind kind() const { return static_cast<GaugeKind>(body.index()); }
  // Source positions for diagnostics (filled by the loader; 0 when built in code).
  std::string file;
  int line = 0, column = 0;
};

// Where the scenario runtime draws what it says: the message area (the task's title and one
// message) and the banner slot (the breakdown that ended the run, or the most important alarm).
struct HudSlot {
  HudVec2 at{0.5, 0.5};  // centre (area fractions)
  double size = 0.1;     // height (area heights)
};

struct HudLayout {
  std::string name;
  std::string source_file;
  HudViewing viewing;
  HudPalette palette;
  HudSlot messages{{0.5, 0.07}, 0.05};
  HudSlot alarms{{0.5, 0.42}, 0.12};
  std::vector<GaugeDesc> gauges;

  bool empty() const { return gauges.empty(); }
  const GaugeDesc* find(const std::string& gauge_name) const {
    for (const auto& g : gauges)
      if (g.name == gauge_name) return &g;
    return nullptr;
  }
  int index_of(const std::string& gauge_name) const {
    for (std::size_t i = 0; i < gauges.size(); ++i)
      if (gauges[i].name == gauge_name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace hudsim::dsl
