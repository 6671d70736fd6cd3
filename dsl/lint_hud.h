// Layout, gauge and legibility checks of a HUD layout (used by hudlint and the hud schema loader),
// plus the geometry they share with hud/: the box each gauge occupies.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/desc_hud.h"

namespace hudsim::dsl {

// A box in area-height units: x in [0, aspect], y in [0, 1] (top-down).
struct HudBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() > 0 && height() > 0 ? width() * height() : 0.0; }
};
HudBox intersect(const HudBox& a, const HudBox& b);

// Approximate advance width of a DejaVu Sans string, in ems (digits 0.636, average letters ~0.6).
double text_width_em(const std::string& utf8);
// Cap height of DejaVu Sans as a fraction of the em (1493 / 2048).
inline constexpr double kCapHeightPerEm = 0.729;

// The box a gauge occupies (scale, labels, captions, digital value) at the given area aspect (w/h).
HudBox gauge_box(const GaugeDesc& g, double aspect);

// Where a bar gauge draws its parts, in units of its size (shared by gauge_box and hud/): tick labels
// left of the tape, the band column (warning, critical, recommended bands) right of it, then the
// recommended marks' wedges and texts; the caption above, the digital value below. The critical
// outline surrounds the whole box at outline_pad, so it never crosses a label or the caption.
namespace bar_metrics {
inline constexpr double label_gap = 0.10, label_em = 0.075;     // tick labels: right edge left of the tape
inline constexpr double column = 0.035;                          // band column: centre right of the tape
inline constexpr double mark_tip = 0.06, mark_base = 0.105, mark_half_height = 0.028;  // mark wedge
inline constexpr double mark_text = 0.12, mark_em = 0.065;      // mark text: left edge right of the tape
inline constexpr double caption_y = 0.10, caption_em = 0.07;    // caption centre above the tape
inline constexpr double digital_y = 0.085, digital_em = 0.09;   // value centre below the tape
inline constexpr double outline_pad = 0.03;                     // critical outline outside the box
}  // namespace bar_metrics

// Where a digital readout draws, in units of its size: the value's baseline below the centre, the
// unit (smaller) after the value, the caption above. Its box is as wide as the widest of: the value the
// format prints at either end of the gauge's `range` ("888" without one) followed by the unit, and the
// caption. The critical outline hugs the value actually drawn (and its unit), at outline_pad.
namespace digital_metrics {
inline constexpr double baseline = 0.36;                        // value baseline below the centre
inline constexpr double unit_em = 0.45, unit_gap = 0.12;        // the unit after the value
inline constexpr double caption_y = 0.72, caption_em = 0.34;    // caption centre above the centre
inline constexpr double value_top = 0.42, value_bottom = 0.42;  // the value's extent about the centre
inline constexpr double outline_pad = 0.10;
}  // namespace digital_metrics

// Does a caption already name the unit ("RPM x100" names rpm, "LOAD kg" names kg)? Compared case-
// insensitively as a whole word. Such a caption is not followed by the unit a second time.
bool caption_names_unit(const std::string& caption, const std::string& unit);

// WCAG 2 relative luminance of an sRGB colour and the contrast ratio of two colours (1..21).
double relative_luminance(HudColor c);
double contrast_ratio(HudColor a, HudColor b);
// `fg` over `bg` with opacity `alpha` (straight alpha, sRGB space, as the compositor does).
HudColor blend(HudColor fg, HudColor bg, double alpha);

// One finding of the HUD checks. Codes (shared with dsl/dsl_diag.cpp's table):
//  W107 gauge outside the HUD area       W108 gauges overlap
//  W109 clutter (coverage or count)      E035 range empty or inverted
//  W110 band outside the range           W111 ticks do not divide the range
//  W112 mark outside the range           W113 characters smaller than 16 arcmin (or strokes < 1 px)
//  W114 contrast below 4.5:1             W115 more than 4 colours
//  W116 blink rate outside 0.8..5 Hz or more than 3 flashes/s
//  W117 red without a second cue         E027 duplicate gauge name
//  E029 bad format string                E013 missing source signal
//  W118 banners in one slot that can hold at once at the same priority
struct HudFinding {
  bool error = true;  // the code's letter: E error, W warning
  std::string code;
  std::string gauge;  // empty for layout-wide findings
  std::string message;
  std::string file;
  int line = 0, column = 0;
};

// Limits of what a gauge may ask the renderer for (errors E026, documented in the reference): the width
// and the precision of a number format ("{:8.2f}": 8 and 2), and how fine a tick step may be against
// the magnitude of its range's ends (finer, the ticks cannot be told apart in double precision).
inline constexpr int kMaxFormatWidth = 64;
inline constexpr double kMinTickStepRelative = 1e-9;
// Empty when `format` keeps within kMaxFormatWidth, else what exceeds it ("width 1000000000").
std::string number_format_excess(std::string_view format);

struct HudLintLimits {
  double min_char_arcmin = 16.0;
  double min_contrast = 4.5;
  int max_colors = 4;
  double blink_min_hz = 0.8, blink_max_hz = 5.0, max_flashes_per_s = 3.0;
  double max_coverage = 0.30;   // fraction of the HUD area covered by gauge boxes
  int max_visible_gauges = 12;  // gauges visible at once (initially)
  double max_overlap = 0.02;    // overlap area allowed, as a fraction of the smaller box
};

// `signal` (optional) gives the signals' declared ranges, so that gauges whose `when`s exclude each
// other are not reported as overlapping. Gauges hidden at the start (visible = off) are shown by a
// scenario: their overlaps are checked per task by the scenario's lint (hud_overlaps below).
std::vector<HudFinding> lint_hud(const HudLayout& layout, const HudLintLimits& limits = {},
                                 const std::function<SignalInfo(std::string_view)>& signal = {});

// The conditions under which gauge g is drawn besides the scenario's visibility: its `when`, and
// for a brake sign `source > threshold` (built into `scratch`). Pointers into g and scratch.
std::vector<const ConditionProgram*> drawn_when(const GaugeDesc& g, ConditionProgram& scratch);

// Banners share a slot when their boxes overlap: in one slot only the highest priority banner that
// holds is drawn (ties: the runtime's banner, then the order of declaration); the others wait.
bool same_banner_slot(const HudBox& a, const HudBox& b);

// W108 for two gauges that may be shown together: empty when their boxes do not overlap beyond
// limits.max_overlap of the smaller, else the message naming both boxes (area fractions).
std::string overlap_message(const GaugeDesc& a, const GaugeDesc& b, double aspect, const HudLintLimits& limits);

}  // namespace hudsim::dsl
