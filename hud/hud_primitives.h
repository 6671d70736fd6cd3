// What to draw: (layout, signal values, time) -> draw primitives, without pixels.
//
// Coordinates are area-height units: x in [0, aspect], y in [0, 1] top-down, so a draw list holds for
// any resolution of the same aspect; the rasterizer multiplies by the pixel height of the HUD area.
// Angles follow the layout: rad, clockwise from 12 o'clock.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <string>
#include <vector>

#include "dsl/desc_hud.h"

namespace hudsim::hud {

struct Vec2 {
  double x = 0, y = 0;
};

enum class PrimKind { line, polyline, polygon, circle, arc, text, image };
enum class HAnchor { left, center, right };
enum class VAnchor { baseline, middle, top };

// Drawing passes: every backdrop first, then every halo, then every fill, so halos never cut
// through strokes drawn earlier.
struct Style {
  dsl::HudColor color;
  double alpha = 1.0;   // 0..1
  double width = 0.0;   // stroke width (lines, polylines, arcs, unfilled circles)
  bool halo = true;     // dark outline behind (palette.halo, halo_width each side)
  bool backdrop = false;  // drawn in the first pass (dial faces, banner plates), never haloed
};

struct Primitive {
  PrimKind kind = PrimKind::line;
  Style style;
  std::vector<Vec2> points;  // line (2), polyline, polygon
  bool closed = false;       // polyline
  bool filled = false;       // circle
  Vec2 center;               // circle, arc, text anchor point, image centre
  double radius = 0;         // circle, arc
  double a0 = 0, a1 = 0;     // arc from a0 to a1 (rad, clockwise from up)
  std::string text;          // text (UTF-8) or image path
  double em = 0;             // text: em height; image: height
  HAnchor h = HAnchor::center;
  VAnchor v = VAnchor::baseline;
  int gauge = -1;            // index of the gauge that produced it
};

struct DrawList {
  double aspect = 16.0 / 9.0;
  std::vector<Primitive> prims;
  void clear() { prims.clear(); }
};

// A layout compiled for drawing: the signals it reads, one slot per distinct name, in order of
// first use; per gauge the slot of its source, -1 when none (and the slots of its `when`'s signals).
class HudModel {
 public:
  explicit HudModel(dsl::HudLayout layout);
  const dsl::HudLayout& layout() const { return layout_; }
  const std::vector<std::string>& signals() const { return signals_; }
  int slot(std::string_view signal) const;  // -1 if the layout does not read it
  int source_slot(std::size_t gauge) const { return source_slot_[gauge]; }
  // Slot of each signal of gauge i's `when` program (ConditionProgram::signals order).
  const std::vector<int>& condition_slots(std::size_t gauge) const { return condition_slots_[gauge]; }
  std::size_t gauge_count() const { return layout_.gauges.size(); }
  // A gauge whose static parts may be cached (no shown_when, no whole-gauge blinking).
  bool cacheable(std::size_t gauge) const { return cacheable_[gauge]; }

 private:
  dsl::HudLayout layout_;
  std::vector<std::string> signals_;
  std::vector<int> source_slot_;
  std::vector<std::vector<int>> condition_slots_;
  std::vector<bool> cacheable_;
};

enum class Highlight : std::uint8_t { none, recommended, warning, danger, primary };

// The banner the scenario runtime shows in the layout's banner slot.
struct RuntimeBanner {
  bool active = false;
  std::string_view text, detail, image;  // image: a resolved path (preload it into the renderer)
  dsl::BannerPriority priority = dsl::BannerPriority::warning;
  bool blink = false;  // blinks at 1 Hz (70 % on) until acknowledged
};

// Everything a frame depends on besides the layout. Per-gauge spans of another length than the
// layout's gauge count are ignored; non-finite values are drawn as 0 (conditions on them never hold).
struct FrameInput {
  std::span<const double> values;      // one per HudModel::signals(), SI
  double time = 0.0;                   // s, drives blinking
  std::span<const std::uint8_t> visible;   // one per gauge (0/1) from the scenario; empty: layout's
  std::span<const Highlight> highlight;    // one per gauge; empty: none
  std::span<const double> displayed;   // one per gauge: damped value shown (NeedleFilter); empty: raw
  std::span<const std::uint8_t> when;  // one per gauge: its `when` holds (GaugeConditions); empty: this frame's
  std::string_view title, message;     // the scenario's message area (empty: not drawn)
  RuntimeBanner banner;                // the scenario's banner slot
};

// The truth of every gauge's `when` over time: the HUD's second piece of state (a `for` or a
// deadband remembers), kept, like NeedleFilter, outside the pure render function. Gauges without a
// `when` hold always. Update once per frame, pass holds() as FrameInput::when.
class GaugeConditions {
 public:
  explicit GaugeConditions(const HudModel& model);
  void update(std::span<const double> values, double time);
  void reset();
  std::span<const std::uint8_t> holds() const { return holds_; }

 private:
  const HudModel* model_;
  std::vector<dsl::ConditionEvaluator> eval_;  // one per gauge (empty program: none)
  std::vector<std::uint8_t> holds_;
};

// Is gauge i shown in this frame (scenario visibility AND its `when`)? Without FrameInput::when the
// `when` is evaluated on this frame's values alone (a `for` has then not held yet).
bool gauge_shown(const HudModel& model, std::size_t gauge, const FrameInput& in);
// The same, whatever the phase of the gauge's own blinking (a blinking banner holds its slot).
bool gauge_holds(const HudModel& model, std::size_t gauge, const FrameInput& in);
// The value gauge i shows (damped if `displayed` is given).
double gauge_value(const HudModel& model, std::size_t gauge, const FrameInput& in);
// Is gauge i's value inside one of its critical bands?
bool gauge_critical(const HudModel& model, std::size_t gauge, const FrameInput& in);

// Static parts (faces, scales, ticks, labels, bands, marks) of the visible cacheable gauges.
void build_static(const HudModel& model, double aspect, std::span<const std::uint8_t> visible, DrawList& out);
// Everything that moves: needles, pointers, values, critical cues, highlights, signs, banners,
// and the static parts of non-cacheable gauges.
void build_dynamic(const HudModel& model, double aspect, const FrameInput& in, DrawList& out);
// build_static followed by build_dynamic: the whole frame.
void build_frame(const HudModel& model, double aspect, const FrameInput& in, DrawList& out);

// First-order needle damping, the only state of the HUD: kept outside the pure render function.
// displayed += (1 - exp(-dt / tau)) * (value - displayed), per gauge with damping > 0.
class NeedleFilter {
 public:
  explicit NeedleFilter(const HudModel& model);
  // Sets every displayed value to the current signal value (first frame, after a jump).
  void reset(std::span<const double> values);
  void update(std::span<const double> values, double dt);
  std::span<const double> displayed() const { return displayed_; }

 private:
  const HudModel* model_;
  std::vector<double> displayed_;
  bool primed_ = false;
};

// fmt-style formatting of one number that never throws ("?" on a bad format) and never prints "-0".
std::string format_value(const std::string& format, double value);

}  // namespace hudsim::hud
