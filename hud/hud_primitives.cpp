// (layout, signal values, time) -> draw primitives. No pixels here; see hud_raster_opencv.cpp.
#include "hud/hud_primitives.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsl/lint_hud.h"

namespace hudsim::hud {
namespace {

using dsl::HudColor;
constexpr double kPi = 3.14159265358979323846;

Vec2 dir(double a) { return {std::sin(a), -std::cos(a)}; }
Vec2 at_radius(Vec2 c, double r, double a) {
  Vec2 d = dir(a);
  return {c.x + r * d.x, c.y + r * d.y};
}
// Rotates local point p (x right, y down) by angle a clockwise and moves it to c.
Vec2 rotated(Vec2 c, Vec2 p, double a) {
  double s = std::sin(a), k = std::cos(a);
  return {c.x + k * p.x - s * p.y, c.y + s * p.x + k * p.y};
}

// Ticks at the multiples of `step` inside [lo, hi] (a scale from -0.5 m with 1 m steps ticks 0, 1, 2).
std::vector<double> tick_values(double lo, double hi, double step) {
  std::vector<double> v;
  if (!(step > 0) || !(hi > lo)) return v;
  if ((hi - lo) / step > 400) return v;  // the lint reports absurd tick counts; never draw thousands
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  // Counted, not stepped: past 2^53 `k += 1` no longer moves k (a step tiny against the range's
  // magnitude looped until memory ran out).
  if (!(k1 - k0 <= 400)) return v;
  const int n = static_cast<int>(k1 - k0);
  for (int i = 0; i <= n; ++i) v.push_back((k0 + i) * step);
  return v;
}
bool on_step(double v, double step) {
  if (!(step > 0)) return false;
  double q = v / step;
  return std::abs(q - std::round(q)) < 1e-6;
}
double display(const dsl::DisplayUnit& u, double v) { return v * u.scale + u.offset; }

bool blink_on(const dsl::Blink& b, double time) {
  if (!b.enabled()) return true;
  double phase = time * b.frequency_hz;
  phase -= std::floor(phase);
  return phase < b.duty;
}

// Emits primitives for one gauge.
struct Builder {
  DrawList& out;
  const dsl::HudPalette& pal;
  int gauge;
  double stroke() const { return pal.stroke_width; }
  double fine() const { return pal.fine_stroke_width; }

  Primitive& add(PrimKind k, const Style& s) {
    Primitive& p = out.prims.emplace_back();
    p.kind = k;
    p.style = s;
    p.gauge = gauge;
    return p;
  }
  static Style st(HudColor c, double width, double alpha = 1.0) {
    Style s;
    s.color = c;
    s.width = width;
    s.alpha = alpha;
    return s;
  }
  void line(Vec2 a, Vec2 b, HudColor c, double w, double alpha = 1.0) {
    add(PrimKind::line, st(c, w, alpha)).points = {a, b};
  }
  void polyline(std::vector<Vec2> pts, bool closed, HudColor c, double w, double alpha = 1.0) {
    Primitive& p = add(PrimKind::polyline, st(c, w, alpha));
    p.points = std::move(pts);
    p.closed = closed;
  }
  void polygon(std::vector<Vec2> pts, HudColor c, double alpha = 1.0) {
    add(PrimKind::polygon, st(c, 0, alpha)).points = std::move(pts);
  }
  void arc(Vec2 c, double r, double a0, double a1, HudColor col, double w) {
    if (a1 <= a0) return;
    Primitive& p = add(PrimKind::arc, st(col, w));
    p.center = c;
    p.radius = r;
    p.a0 = a0;
    p.a1 = a1;
  }
  void circle(Vec2 c, double r, HudColor col, double w, bool filled) {
    Primitive& p = add(PrimKind::circle, st(col, w));
    p.center = c;
    p.radius = r;
    p.filled = filled;
  }
  void text(std::string s, Vec2 at, double em, HudColor c, HAnchor h = HAnchor::center,
            VAnchor v = VAnchor::middle, double alpha = 1.0) {
    if (s.empty()) return;
    Primitive& p = add(PrimKind::text, st(c, 0, alpha));
    p.text = std::move(s);
    p.center = at;
    p.em = em;
    p.h = h;
    p.v = v;
  }
  void backdrop_circle(Vec2 c, double r, double alpha) {
    if (alpha <= 0) return;
    Style s = st(pal.halo, 0, alpha);
    s.halo = false;
    s.backdrop = true;
    Primitive& p = add(PrimKind::circle, s);
    p.center = c;
    p.radius = r;
    p.filled = true;
  }
  void backdrop_polygon(std::vector<Vec2> pts, double alpha) {
    if (alpha <= 0) return;
    Style s = st(pal.halo, 0, alpha);
    s.halo = false;
    s.backdrop = true;
    add(PrimKind::polygon, s).points = std::move(pts);
  }
  void image(const std::string& path, Vec2 c, double height) {
    Style s = st(pal.primary, 0);  // haloed like strokes: a light pictogram stays legible over sky
    Primitive& p = add(PrimKind::image, s);
    p.text = path;
    p.center = c;
    p.em = height;
  }
};

std::vector<Vec2> rounded_rect(double x0, double y0, double x1, double y1, double rad) {
  rad = std::min({rad, (x1 - x0) / 2, (y1 - y0) / 2});
  std::vector<Vec2> pts;
  const int n = 6;
  auto corner = [&](double cx, double cy, double a_start) {
    for (int i = 0; i <= n; ++i) {
      double a = a_start + (kPi / 2) * i / n;
      pts.push_back(at_radius({cx, cy}, rad, a));
    }
  };
  corner(x1 - rad, y0 + rad, 0.0);           // top-right: from up to right
  corner(x1 - rad, y1 - rad, kPi / 2);       // bottom-right
  corner(x0 + rad, y1 - rad, kPi);           // bottom-left
  corner(x0 + rad, y0 + rad, 3 * kPi / 2);   // top-left
  return pts;
}

// An angular scale: value -> angle.
struct Scale {
  double lo, hi, a0, sweep;
  double frac(double v) const { return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.0; }
  double angle(double v) const { return a0 + sweep * frac(v); }
};

// Geometry of a circular gauge: centre and radius in area-height units.
struct Round {
  Vec2 c;
  double r;
};

// ---- circular scale shared by dial and arc gauge --------------------------------------------------

struct ScaleParts {
  const std::vector<dsl::CriticalBand>* critical;
  const std::vector<dsl::ValueBand>* warning;
  const std::vector<dsl::ValueBand>* recommended_bands;
  const std::vector<dsl::ValueMark>* recommended;
  const std::vector<dsl::ValueMark>* labels;
  double major, minor, label_scale;
  const std::string* label_format;
};

void circular_scale_static(Builder& b, const dsl::GaugeDesc& g, Round o, const Scale& sc, const ScaleParts& sp) {
  const double r = o.r, rs = 0.90 * r;
  const HudColor prim = g.color.value_or(b.pal.primary);
  auto band_arc = [&](double lo, double hi, HudColor col) {
    double x0 = std::max(lo, sc.lo), x1 = std::min(hi, sc.hi);
    if (x1 <= x0) return;
    b.arc(o.c, rs + 0.05 * r, sc.angle(x0), sc.angle(x1), col, 0.055 * r);
  };
  for (const auto& w : *sp.warning) band_arc(w.lo, w.hi, b.pal.warning);
  for (const auto& cb : *sp.critical) band_arc(cb.band.lo, cb.band.hi, b.pal.danger);
  for (const auto& rb : *sp.recommended_bands) band_arc(rb.lo, rb.hi, b.pal.recommended);
  // Scale line and ticks (inward from the scale line).
  b.arc(o.c, rs, sc.a0, sc.a0 + sc.sweep, prim, b.fine());
  for (double v : tick_values(sc.lo, sc.hi, sp.minor)) {
    if (on_step(v, sp.major)) continue;
    double a = sc.angle(v);
    b.line(at_radius(o.c, rs, a), at_radius(o.c, rs - 0.07 * r, a), prim, b.fine());
  }
  const bool explicit_labels = !sp.labels->empty();
  for (double v : tick_values(sc.lo, sc.hi, sp.major)) {
    double a = sc.angle(v);
    b.line(at_radius(o.c, rs, a), at_radius(o.c, rs - 0.14 * r, a), prim, b.stroke());
    if (!explicit_labels) {
      double shown = display(g.unit, v) / (sp.label_scale != 0 ? sp.label_scale : 1.0);
      b.text(format_value(*sp.label_format, shown), at_radius(o.c, 0.64 * r, a), 0.19 * r, prim);
    }
  }
  for (const auto& m : *sp.labels)
    b.text(m.label, at_radius(o.c, 0.64 * r, sc.angle(m.value)), 0.19 * r, prim);
  // Recommended marks: a green wedge on the scale line pointing at the centre.
  for (const auto& m : *sp.recommended) {
    double a = sc.angle(m.value);
    Vec2 tip = at_radius(o.c, rs - 0.03 * r, a);
    Vec2 base = at_radius(o.c, rs + 0.10 * r, a);
    Vec2 side = dir(a + kPi / 2);
    double hw = 0.055 * r;
    b.polygon({tip, {base.x + hw * side.x, base.y + hw * side.y}, {base.x - hw * side.x, base.y - hw * side.y}},
              b.pal.recommended);
  }
}

// A tapered needle from the centre to `len`.
void needle(Builder& b, Round o, double a, double len, HudColor col) {
  const double r = o.r;
  Vec2 d = dir(a), s = dir(a + kPi / 2);
  auto P = [&](double along, double across) {
    return Vec2{o.c.x + along * d.x + across * s.x, o.c.y + along * d.y + across * s.y};
  };
  b.polygon({P(-0.14 * r, -0.022 * r), P(0.0, -0.038 * r), P(len, -0.010 * r), P(len, 0.010 * r),
             P(0.0, 0.038 * r), P(-0.14 * r, 0.022 * r)},
            col);
  b.circle(o.c, 0.065 * r, col, 0, true);
}

// ---- per-kind builders ----------------------------------------------------------------------------

struct Live {
  double value;
  bool critical;
  bool cue_outline;
  bool cue_on;  // blink phase of the cue (true when steady)
  HudColor color;
  bool warning = false;  // inside a warning band and no critical one (the live parts are amber)
};

// The warning bands of a scale gauge (inclinometer: of |roll|); null for the kinds without.
const std::vector<dsl::ValueBand>* warning_bands(const dsl::GaugeDesc& g) {
  if (auto* d = std::get_if<dsl::AnalogDialDesc>(&g.body)) return &d->warning;
  if (auto* d = std::get_if<dsl::InclinometerDesc>(&g.body)) return &d->warning;
  if (auto* d = std::get_if<dsl::BarDesc>(&g.body)) return &d->warning;
  if (auto* d = std::get_if<dsl::ArcDesc>(&g.body)) return &d->warning;
  if (auto* d = std::get_if<dsl::DigitalDesc>(&g.body)) return &d->warning;
  return nullptr;
}

Live live_state(const dsl::GaugeDesc& g, const dsl::HudPalette& pal, const std::vector<dsl::CriticalBand>& bands,
                double value, double time, bool use_abs = false) {
  Live l{value, false, false, true, g.color.value_or(pal.primary)};
  double v = use_abs ? std::abs(value) : value;
  for (const auto& cb : bands) {
    if (!cb.band.contains(v)) continue;
    l.critical = true;
    bool blink = cb.cue == dsl::CriticalCue::blink || cb.cue == dsl::CriticalCue::blink_and_outline;
    l.cue_outline = cb.cue == dsl::CriticalCue::outline || cb.cue == dsl::CriticalCue::blink_and_outline;
    l.cue_on = blink ? blink_on(cb.blink, time) : true;
    // Blink without outline: the live parts alternate red / normal. Otherwise they stay red.
    l.color = (blink && !l.cue_outline && !l.cue_on) ? g.color.value_or(pal.primary) : pal.danger;
    break;
  }
  // Inside a warning band (and no critical one): the live parts turn amber. Critical wins.
  if (!l.critical) {
    const std::vector<dsl::ValueBand>* warning = warning_bands(g);
    if (warning && std::any_of(warning->begin(), warning->end(), [&](const auto& w) { return w.contains(v); })) {
      l.warning = true;
      l.color = pal.warning;
    }
  }
  return l;
}

void critical_ring(Builder& b, Round o, const Live& l) {
  if (l.critical && l.cue_outline && l.cue_on) b.circle(o.c, 1.04 * o.r, b.pal.danger, 1.6 * b.stroke(), false);
}
void critical_rect(Builder& b, const dsl::HudBox& box, double pad, const Live& l) {
  if (l.critical && l.cue_outline && l.cue_on)
    b.polyline(rounded_rect(box.x0 - pad, box.y0 - pad, box.x1 + pad, box.y1 + pad, 0.012), true, b.pal.danger,
               1.6 * b.stroke());
}

std::string value_text(const dsl::GaugeDesc& g, const std::string& fmt, double v) {
  return format_value(fmt, display(g.unit, v));
}

// Analog dial ---------------------------------------------------------------------------------------
void dial_static(Builder& b, const dsl::GaugeDesc& g, const dsl::AnalogDialDesc& d, Round o) {
  b.backdrop_circle(o.c, o.r, b.pal.face_alpha);
  Scale sc{d.range.lo, d.range.hi, d.start_angle, d.sweep};
  ScaleParts sp{&d.critical, &d.warning, &d.recommended_bands, &d.recommended, &d.labels,
                d.major_step, d.minor_step, d.label_scale, &d.label_format};
  circular_scale_static(b, g, o, sc, sp);
  const HudColor prim = g.color.value_or(b.pal.primary);
  // Caption (and digital value) below the hub, where a dial's needle does not go (the gap of a
  // 270-degree dial is the bottom quarter): the digits first, the caption under them.
  double cap_y = d.digital ? 0.76 : 0.52;
  b.text(d.caption, {o.c.x, o.c.y + cap_y * o.r}, 0.14 * o.r, prim, HAnchor::center, VAnchor::middle, 0.85);
  if (d.digital && !g.unit.name.empty() && !dsl::caption_names_unit(d.caption, g.unit.name))
    b.text(g.unit.name, {o.c.x, o.c.y + 0.86 * o.r}, 0.12 * o.r, prim, HAnchor::center, VAnchor::middle, 0.85);
}
void dial_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::AnalogDialDesc& d, Round o, const Live& l) {
  Scale sc{d.range.lo, d.range.hi, d.start_angle, d.sweep};
  const double a = sc.angle(l.value);
  // The needle stops short of the label ring (0.64 r) and resumes as a pointer on the tick band: the
  // label it points at stays readable.
  needle(b, o, a, 0.48 * o.r, l.color);
  Vec2 tip = at_radius(o.c, 0.90 * o.r, a), base = at_radius(o.c, 0.76 * o.r, a), side = dir(a + kPi / 2);
  const double hw = 0.022 * o.r;
  b.polygon({tip, {base.x + hw * side.x, base.y + hw * side.y}, {base.x - hw * side.x, base.y - hw * side.y}}, l.color);
  if (d.digital) b.text(value_text(g, d.digital_format, l.value), {o.c.x, o.c.y + 0.52 * o.r}, 0.22 * o.r, l.color);
  critical_ring(b, o, l);
}

// Roll inclinometer ---------------------------------------------------------------------------------
void incl_static(Builder& b, const dsl::GaugeDesc& g, const dsl::InclinometerDesc& d, Round o) {
  const double r = o.r, rs = 0.90 * r;
  const HudColor prim = g.color.value_or(b.pal.primary);
  b.backdrop_circle(o.c, r, b.pal.face_alpha);
  b.arc(o.c, rs, -d.range, d.range, prim, b.fine());
  for (double v : tick_values(-d.range, d.range, d.minor_step)) {
    if (on_step(v, d.major_step)) continue;
    b.line(at_radius(o.c, rs, v), at_radius(o.c, rs - 0.07 * r, v), prim, b.fine());
  }
  for (double v : tick_values(-d.range, d.range, d.major_step)) {
    b.line(at_radius(o.c, rs, v), at_radius(o.c, rs - 0.14 * r, v), prim, b.stroke());
  }
  // Warning bands of |roll|: amber arcs on both sides, on the ring of the red zone.
  for (const auto& w : d.warning) {
    double lo = std::max(0.0, w.lo), hi = std::min(w.hi, d.range);
    if (hi <= lo) continue;
    b.arc(o.c, rs + 0.035 * r, lo, hi, b.pal.warning, 0.045 * r);
    b.arc(o.c, rs + 0.035 * r, -hi, -lo, b.pal.warning, 0.045 * r);
  }
  // Rollover limits: long, heavy red marks with their value, and the zone beyond them.
  b.arc(o.c, rs + 0.035 * r, d.limit, d.range, b.pal.danger, 0.045 * r);
  b.arc(o.c, rs + 0.035 * r, -d.range, -d.limit, b.pal.danger, 0.045 * r);
  for (double s : {-1.0, 1.0}) {
    double a = s * d.limit;
    b.line(at_radius(o.c, rs + 0.07 * r, a), at_radius(o.c, rs - 0.20 * r, a), b.pal.danger, 2.0 * b.stroke());
    // The value sits under the red zone, clear of the mark and the pointer.
    double a_label = s * (d.limit + 0.5 * (d.range - d.limit));
    b.text(format_value("{:.0f}", std::abs(display(g.unit, d.limit))) + "\u00b0", at_radius(o.c, 0.64 * r, a_label),
           0.15 * r, b.pal.danger);
  }
  // Level reference: short horizontal lines either side of the silhouette.
  double yg = o.c.y + 0.30 * r;
  b.line({o.c.x - 0.78 * r, yg}, {o.c.x - 0.56 * r, yg}, prim, b.stroke());
  b.line({o.c.x + 0.56 * r, yg}, {o.c.x + 0.78 * r, yg}, prim, b.stroke());
}
void incl_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::InclinometerDesc& d, Round o, const Live& l) {
  const double r = o.r, rs = 0.90 * r;
  double a = std::clamp(l.value, -d.range, d.range);
  // Pointer under the scale, pointing at the roll angle.
  Vec2 tip = at_radius(o.c, rs - 0.02 * r, a), base = at_radius(o.c, rs - 0.16 * r, a);
  Vec2 s = dir(a + kPi / 2);
  double hw = 0.065 * r;
  b.polygon({tip, {base.x + hw * s.x, base.y + hw * s.y}, {base.x - hw * s.x, base.y - hw * s.y}}, l.color);
  // Rear view of the tractor, rotated about the centre.
  Vec2 pivot{o.c.x, o.c.y + 0.30 * r};  // rotates about the ground contact line
  auto R = [&](double x, double y) { return rotated(pivot, {x * r, (y - 0.30) * r}, a); };
  auto box = [&](double x0, double y0, double x1, double y1) {
    return std::vector<Vec2>{R(x0, y0), R(x1, y0), R(x1, y1), R(x0, y1)};
  };
  b.polyline(box(-0.50, -0.06, -0.30, 0.30), true, l.color, b.stroke());  // left rear wheel
  b.polyline(box(0.30, -0.06, 0.50, 0.30), true, l.color, b.stroke());    // right rear wheel
  b.polyline(box(-0.30, 0.04, 0.30, 0.16), true, l.color, b.stroke());    // axle housing
  b.polyline({R(-0.22, 0.04), R(-0.17, -0.32), R(0.17, -0.32), R(0.22, 0.04)}, false, l.color, b.stroke());  // cab
  b.line(R(-0.19, -0.16), R(0.19, -0.16), l.color, b.fine());  // window line
  if (d.digital) b.text(value_text(g, d.digital_format, l.value), {o.c.x, o.c.y + 0.64 * r}, 0.24 * r, l.color);
  critical_ring(b, o, l);
}

// Vertical bar / tape -------------------------------------------------------------------------------
struct BarGeo {
  double x0, x1, y0, y1;  // track
  double s;
  double y_of(double v, const dsl::ValueBand& rg) const {
    double f = rg.hi > rg.lo ? std::clamp((v - rg.lo) / (rg.hi - rg.lo), 0.0, 1.0) : 0.0;
    return y1 - f * (y1 - y0);
  }
};
BarGeo bar_geo(const dsl::GaugeDesc& g, const dsl::BarDesc& d, Vec2 c) {
  double s = g.size, wb = s * d.aspect;
  return {c.x - wb / 2, c.x + wb / 2, c.y - s / 2, c.y + s / 2, s};
}
void bar_static(Builder& b, const dsl::GaugeDesc& g, const dsl::BarDesc& d, const BarGeo& q) {
  namespace k = dsl::bar_metrics;
  const HudColor prim = g.color.value_or(b.pal.primary);
  const double s = q.s;
  b.backdrop_polygon(rounded_rect(q.x0 - 0.01 * s, q.y0 - 0.01 * s, q.x1 + 0.01 * s, q.y1 + 0.01 * s, 0.02 * s),
                     b.pal.face_alpha);
  b.polyline({{q.x0, q.y0}, {q.x1, q.y0}, {q.x1, q.y1}, {q.x0, q.y1}}, true, prim, b.fine());
  for (double v : tick_values(d.range.lo, d.range.hi, d.minor_step)) {
    if (on_step(v, d.major_step)) continue;
    double y = q.y_of(v, d.range);
    b.line({q.x0, y}, {q.x0 - 0.035 * s, y}, prim, b.fine());
  }
  for (double v : tick_values(d.range.lo, d.range.hi, d.major_step)) {
    double y = q.y_of(v, d.range);
    b.line({q.x0, y}, {q.x0 - 0.07 * s, y}, prim, b.stroke());
    b.text(value_text(g, d.label_format, v), {q.x0 - k::label_gap * s, y}, k::label_em * s, prim, HAnchor::right);
  }
  // The band column right of the tape: warning (amber), critical (red), recommended (green).
  const double xb = q.x1 + k::column * s;
  auto segment = [&](double lo, double hi, HudColor col) {
    lo = std::max(lo, d.range.lo), hi = std::min(hi, d.range.hi);
    if (hi > lo) b.line({xb, q.y_of(lo, d.range)}, {xb, q.y_of(hi, d.range)}, col, 2.2 * b.stroke());
  };
  for (const auto& w : d.warning) segment(w.lo, w.hi, b.pal.warning);
  for (const auto& cb : d.critical) segment(cb.band.lo, cb.band.hi, b.pal.danger);
  for (const auto& rb : d.recommended_bands) segment(rb.lo, rb.hi, b.pal.recommended);
  // Recommended marks: a green tick across the tape, a wedge beyond the band column pointing at it,
  // and the mark's text after the wedge.
  for (const auto& m : d.recommended) {
    if (m.value < d.range.lo || m.value > d.range.hi) continue;
    double y = q.y_of(m.value, d.range);
    b.line({q.x0, y}, {q.x1, y}, b.pal.recommended, b.fine());
    const double hh = k::mark_half_height * s;
    b.polygon({{q.x1 + k::mark_tip * s, y}, {q.x1 + k::mark_base * s, y - hh}, {q.x1 + k::mark_base * s, y + hh}},
              b.pal.recommended);
    b.text(m.label, {q.x1 + k::mark_text * s, y}, k::mark_em * s, b.pal.recommended, HAnchor::left);
  }
  b.text(d.caption, {(q.x0 + q.x1) / 2, q.y0 - k::caption_y * s}, k::caption_em * s, prim, HAnchor::center,
         VAnchor::middle, 0.85);
}
void bar_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::BarDesc& d, const BarGeo& q, const Live& l) {
  namespace k = dsl::bar_metrics;
  const double s = q.s, xm = (q.x0 + q.x1) / 2, hw = (q.x1 - q.x0) * 0.20;
  double base = std::clamp(0.0, d.range.lo, d.range.hi);
  double yb = q.y_of(base, d.range), yv = q.y_of(l.value, d.range);
  if (std::abs(yv - yb) > 1e-6)
    b.polygon({{xm - hw, std::min(yb, yv)}, {xm + hw, std::min(yb, yv)}, {xm + hw, std::max(yb, yv)},
               {xm - hw, std::max(yb, yv)}},
              l.color);
  b.line({q.x0 + 0.01 * s, yv}, {q.x1 - 0.01 * s, yv}, l.color, 1.5 * b.stroke());
  if (d.digital)
    b.text(value_text(g, d.digital_format, l.value), {xm, q.y1 + k::digital_y * s}, k::digital_em * s, l.color);
  // The outline encloses the whole box (labels, caption, marks, value) with room to spare.
  critical_rect(b, dsl::gauge_box(g, b.out.aspect), k::outline_pad * s, l);
}

// Arc gauge (bucket tilt) ---------------------------------------------------------------------------
void arc_static(Builder& b, const dsl::GaugeDesc& g, const dsl::ArcDesc& d, Round o) {
  b.backdrop_circle(o.c, o.r, b.pal.face_alpha);
  Scale sc{d.range.lo, d.range.hi, d.start_angle, d.sweep};
  static const std::vector<dsl::ValueMark> no_labels;
  ScaleParts sp{&d.critical, &d.warning, &d.recommended_bands, &d.recommended, &no_labels,
                d.major_step, d.minor_step, 1.0, &d.label_format};
  circular_scale_static(b, g, o, sc, sp);
  const HudColor prim = g.color.value_or(b.pal.primary);
  b.text(d.caption, {o.c.x, o.c.y + 0.86 * o.r}, 0.12 * o.r, prim, HAnchor::center, VAnchor::middle, 0.85);
}
void arc_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::ArcDesc& d, Round o, const Live& l) {
  const double r = o.r;
  Scale sc{d.range.lo, d.range.hi, d.start_angle, d.sweep};
  double a = sc.angle(l.value);
  // Pointer: a wedge riding inside the scale.
  Vec2 tip = at_radius(o.c, 0.88 * r, a), base = at_radius(o.c, 0.62 * r, a);
  Vec2 s = dir(a + kPi / 2);
  double hw = 0.05 * r;
  b.polygon({tip, {base.x + hw * s.x, base.y + hw * s.y}, {base.x - hw * s.x, base.y - hw * s.y}}, l.color);
  // Side view of the bucket, turned by the tilt angle (0 = floor level, positive = curled back).
  double t = std::clamp(l.value, d.range.lo, d.range.hi);
  Vec2 piv{o.c.x, o.c.y + 0.05 * r};
  auto R = [&](double x, double y) { return rotated(piv, {x * r, y * r}, -t); };
  b.polyline({R(-0.04, -0.25), R(-0.27, -0.23), R(-0.32, -0.10), R(-0.30, 0.02), R(-0.23, 0.11), R(-0.12, 0.15),
              R(0.34, 0.15)},
             false, l.color, 1.3 * b.stroke());
  b.line(R(-0.04, -0.25), R(0.34, 0.15), l.color, b.fine(), 0.6);  // side plate edge
  b.line(R(0.34, 0.15), R(0.42, 0.13), l.color, b.stroke());       // tooth
  if (d.digital) b.text(value_text(g, d.digital_format, l.value), {o.c.x, o.c.y + 0.52 * r}, 0.24 * r, l.color);
  critical_ring(b, o, l);
}

// Digital readout ----------------------------------------------------------------------------------
void digital_static(Builder& b, const dsl::GaugeDesc& g, const dsl::DigitalDesc& d, Vec2 c) {
  namespace k = dsl::digital_metrics;
  const HudColor prim = g.color.value_or(b.pal.primary);
  double s = g.size;
  double x = d.anchor == dsl::TextAnchor::left ? dsl::gauge_box(g, b.out.aspect).x0
             : d.anchor == dsl::TextAnchor::right ? dsl::gauge_box(g, b.out.aspect).x1
                                                   : c.x;
  HAnchor h = d.anchor == dsl::TextAnchor::left ? HAnchor::left
              : d.anchor == dsl::TextAnchor::right ? HAnchor::right
                                                    : HAnchor::center;
  b.text(d.caption, {x, c.y - k::caption_y * s}, k::caption_em * s, prim, h, VAnchor::middle, 0.85);
}
void digital_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::DigitalDesc& d, Vec2 c, const Live& l) {
  namespace k = dsl::digital_metrics;
  double s = g.size;
  std::string value = value_text(g, d.format, l.value);
  // A caption that names the unit ("LOAD kg") stands for it: the unit is not printed again.
  const std::string unit = dsl::caption_names_unit(d.caption, g.unit.name) ? std::string() : g.unit.name;
  double unit_em = k::unit_em * s, gap = k::unit_gap * s;
  double w_val = dsl::text_width_em(value) * s;
  double w_unit = unit.empty() ? 0.0 : gap + dsl::text_width_em(unit) * unit_em;
  // The value is right-aligned at `split`, the unit left-aligned after it.
  double split = d.anchor == dsl::TextAnchor::left    ? c.x + w_val
                 : d.anchor == dsl::TextAnchor::right ? c.x - w_unit
                                                      : c.x + (w_val - w_unit) / 2;
  const double yb = c.y + k::baseline * s;
  b.text(value, {split, yb}, s, l.color, HAnchor::right, VAnchor::baseline);
  if (!unit.empty()) b.text(unit, {split + gap, yb}, unit_em, l.color, HAnchor::left, VAnchor::baseline);
  // The critical outline hugs what is drawn: the value's digits (cap height) and the unit (with its
  // descenders), not the widest value the box leaves room for.
  const double pad = k::outline_pad * s;
  dsl::HudBox drawn{split - w_val, yb - dsl::kCapHeightPerEm * s, split + w_unit, yb + (unit.empty() ? 0.0 : 0.22 * unit_em)};
  critical_rect(b, drawn, pad, l);
}

// Gear sign ----------------------------------------------------------------------------------------
void gear_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::GearSignDesc& d, Vec2 c, double value) {
  const HudColor prim = g.color.value_or(b.pal.primary);
  const double s = g.size;
  int idx = -1;
  double best = 0.5;
  for (std::size_t i = 0; i < d.gears.size(); ++i) {
    double e = std::abs(d.gears[i].value - value);
    if (e < best) best = e, idx = static_cast<int>(i);
  }
  b.backdrop_polygon(rounded_rect(c.x - 0.34 * s, c.y - 0.46 * s, c.x + 0.34 * s, c.y + 0.22 * s, 0.08 * s),
                     b.pal.face_alpha);
  b.polyline(rounded_rect(c.x - 0.34 * s, c.y - 0.46 * s, c.x + 0.34 * s, c.y + 0.22 * s, 0.08 * s), true, prim,
             b.stroke());
  b.text(idx >= 0 ? d.gears[idx].label : "-", {c.x, c.y - 0.12 * s}, 0.58 * s, prim);
  // The gate underneath: every gear small, the engaged one bright and underlined.
  const double pitch = 0.21 * s, em = 0.17 * s;
  double x = c.x - pitch * (static_cast<double>(d.gears.size()) - 1) / 2;
  for (std::size_t i = 0; i < d.gears.size(); ++i, x += pitch) {
    bool on = static_cast<int>(i) == idx;
    b.text(d.gears[i].label, {x, c.y + 0.40 * s}, em, prim, HAnchor::center, VAnchor::middle, on ? 1.0 : 0.5);
    if (on) b.line({x - 0.05 * s, c.y + 0.52 * s}, {x + 0.05 * s, c.y + 0.52 * s}, prim, b.fine());
  }
}

// Brake sign ---------------------------------------------------------------------------------------
void brake_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::BrakeSignDesc& d, Vec2 c) {
  const HudColor col = g.color.value_or(b.pal.warning);
  const double s = g.size;
  b.backdrop_circle(c, 0.48 * s, b.pal.face_alpha);
  b.circle(c, 0.27 * s, col, b.stroke(), false);
  b.arc(c, 0.40 * s, -2.45, -0.69, col, b.stroke());  // left bracket
  b.arc(c, 0.40 * s, 0.69, 2.45, col, b.stroke());    // right bracket
  b.text(d.letter, c, 0.30 * s, col);
}

// Banner -------------------------------------------------------------------------------------------
// `waiting`: banners of the same slot queued behind this one (drawn as "+N" at its right end).
void banner_dynamic(Builder& b, const dsl::GaugeDesc& g, const dsl::BannerDesc& d, double aspect, int waiting = 0) {
  const HudColor col = d.priority == dsl::BannerPriority::danger    ? b.pal.danger
                       : d.priority == dsl::BannerPriority::warning ? b.pal.warning
                                                                    : b.pal.primary;
  dsl::HudBox box = dsl::gauge_box(g, aspect);
  const double s = g.size;
  b.backdrop_polygon(rounded_rect(box.x0, box.y0, box.x1, box.y1, 0.12 * s), std::max(0.55, b.pal.face_alpha));
  b.polyline(rounded_rect(box.x0, box.y0, box.x1, box.y1, 0.12 * s), true, col, 1.6 * b.stroke());
  double x_text = (box.x0 + box.x1) / 2;
  if (!d.image.empty()) {
    b.image(d.image, {box.x0 + 0.55 * s, (box.y0 + box.y1) / 2}, 0.62 * s);
    x_text += 0.45 * s;
  }
  double cy = (box.y0 + box.y1) / 2;
  if (d.detail.empty()) {
    b.text(d.text, {x_text, cy}, 0.42 * s, col);
  } else {
    b.text(d.text, {x_text, cy - 0.12 * s}, 0.40 * s, col);
    b.text(d.detail, {x_text, cy + 0.25 * s}, 0.18 * s, b.pal.primary, HAnchor::center, VAnchor::middle, 0.9);
  }
  if (waiting > 0)
    b.text(fmt::format("+{}", waiting), {box.x1 - 0.14 * s, box.y0 + 0.22 * s}, 0.20 * s, b.pal.primary, HAnchor::right,
           VAnchor::middle, 0.9);
}

// Highlight requested by the scenario: a ring or frame in the role's colour.
void highlight(Builder& b, const dsl::GaugeDesc& g, Highlight h, double aspect) {
  if (h == Highlight::none) return;
  HudColor col = h == Highlight::recommended ? b.pal.recommended
                 : h == Highlight::warning   ? b.pal.warning
                 : h == Highlight::danger    ? b.pal.danger
                                             : b.pal.primary;
  dsl::HudBox box = dsl::gauge_box(g, aspect);
  switch (g.kind()) {
    case dsl::GaugeKind::analog_dial:
    case dsl::GaugeKind::inclinometer:
    case dsl::GaugeKind::arc:
      b.circle({g.at.x * aspect, g.at.y}, 0.5 * g.size * 1.10, col, 1.6 * b.stroke(), false);
      break;
    default:
    {
      // Digits are measured by estimate: give readouts room for the real glyphs.
      const double pad = g.kind() == dsl::GaugeKind::digital ? std::max(0.008, 0.12 * g.size) : 0.008;
      b.polyline(rounded_rect(box.x0 - pad, box.y0 - pad, box.x1 + pad, box.y1 + pad, 0.015), true, col,
                 1.6 * b.stroke());
    }
  }
}

enum class Part { statics, dynamics, both };

void build_gauge(const HudModel& m, std::size_t i, double aspect, const FrameInput* in, Part part, DrawList& out,
                 int banners_waiting = 0) {
  const dsl::HudLayout& L = m.layout();
  const dsl::GaugeDesc& g = L.gauges[i];
  Builder b{out, L.palette, static_cast<int>(i)};
  const Vec2 c{g.at.x * aspect, g.at.y};
  const Round o{c, 0.5 * g.size};
  const bool S = part != Part::dynamics, D = part != Part::statics;
  const double value = in ? gauge_value(m, i, *in) : 0.0;
  const double time = in ? in->time : 0.0;
  std::visit(
      [&](const auto& body) {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, dsl::AnalogDialDesc>) {
          if (S) dial_static(b, g, body, o);
          if (D) dial_dynamic(b, g, body, o, live_state(g, L.palette, body.critical, value, time));
        } else if constexpr (std::is_same_v<T, dsl::InclinometerDesc>) {
          if (S) incl_static(b, g, body, o);
          if (D) incl_dynamic(b, g, body, o, live_state(g, L.palette, {body.critical}, value, time, true));
        } else if constexpr (std::is_same_v<T, dsl::BarDesc>) {
          BarGeo q = bar_geo(g, body, c);
          if (S) bar_static(b, g, body, q);
          if (D) bar_dynamic(b, g, body, q, live_state(g, L.palette, body.critical, value, time));
        } else if constexpr (std::is_same_v<T, dsl::ArcDesc>) {
          if (S) arc_static(b, g, body, o);
          if (D) arc_dynamic(b, g, body, o, live_state(g, L.palette, body.critical, value, time));
        } else if constexpr (std::is_same_v<T, dsl::DigitalDesc>) {
          if (S) digital_static(b, g, body, c);
          if (D) digital_dynamic(b, g, body, c, live_state(g, L.palette, body.critical, value, time));
        } else if constexpr (std::is_same_v<T, dsl::ImageDesc>) {
          if (S) b.image(body.path, c, g.size);
        } else if constexpr (std::is_same_v<T, dsl::TextDesc>) {
          HAnchor h = body.anchor == dsl::TextAnchor::left    ? HAnchor::left
                      : body.anchor == dsl::TextAnchor::right ? HAnchor::right
                                                              : HAnchor::center;
          if (S) b.text(body.text, c, g.size, g.color.value_or(L.palette.primary), h);
        } else if constexpr (std::is_same_v<T, dsl::GearSignDesc>) {
          if (D) gear_dynamic(b, g, body, c, value);
        } else if constexpr (std::is_same_v<T, dsl::BrakeSignDesc>) {
          if (D) brake_dynamic(b, g, body, c);
        } else if constexpr (std::is_same_v<T, dsl::BannerDesc>) {
          if (D) banner_dynamic(b, g, body, aspect, banners_waiting);
        }
      },
      g.body);
  if (D && in && in->highlight.size() == m.gauge_count()) highlight(b, g, in->highlight[i], aspect);
}

// Per-gauge inputs of the wrong length are ignored (the layout's defaults apply).
bool visible_in(const HudModel& m, std::size_t i, std::span<const std::uint8_t> visible) {
  return visible.size() != m.gauge_count() ? m.layout().gauges[i].visible : visible[i] != 0;
}

}  // namespace

// ---- HudModel -------------------------------------------------------------------------------------

HudModel::HudModel(dsl::HudLayout layout) : layout_(std::move(layout)) {
  auto bind = [&](const std::string& name) -> int {
    if (name.empty()) return -1;
    int s = slot(name);
    if (s >= 0) return s;
    signals_.push_back(name);
    return static_cast<int>(signals_.size()) - 1;
  };
  for (const auto& g : layout_.gauges) {
    source_slot_.push_back(bind(g.source));
    std::vector<int> slots;
    for (const auto& name : g.shown_when.signals) slots.push_back(bind(name));
    condition_slots_.push_back(std::move(slots));
    bool sign = g.kind() == dsl::GaugeKind::gear_sign || g.kind() == dsl::GaugeKind::brake_sign ||
                g.kind() == dsl::GaugeKind::banner;
    cacheable_.push_back(g.shown_when.empty() && !g.blink.enabled() && !sign);
  }
}

int HudModel::slot(std::string_view signal) const {
  for (std::size_t i = 0; i < signals_.size(); ++i)
    if (signals_[i] == signal) return static_cast<int>(i);
  return -1;
}

// ---- frame queries --------------------------------------------------------------------------------

double gauge_value(const HudModel& m, std::size_t i, const FrameInput& in) {
  if (in.displayed.size() == m.gauge_count()) return std::isfinite(in.displayed[i]) ? in.displayed[i] : 0.0;
  int s = m.source_slot(i);
  if (s < 0 || static_cast<std::size_t>(s) >= in.values.size()) return 0.0;
  double v = in.values[s];
  return std::isfinite(v) ? v : 0.0;
}

// Gauge i's `when` on one frame's values, without memory. A condition on a missing or non-finite
// value never holds.
static bool condition_now(const HudModel& m, std::size_t i, std::span<const double> values, double t) {
  const dsl::ConditionProgram& p = m.layout().gauges[i].shown_when;
  const std::vector<int>& slots = m.condition_slots(i);
  std::vector<double> v(slots.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < slots.size(); ++k)
    if (slots[k] >= 0 && static_cast<std::size_t>(slots[k]) < values.size()) v[k] = values[slots[k]];
  for (double x : v)
    if (!std::isfinite(x)) return false;
  dsl::ConditionEvaluator e(p);
  return e.update(v.data(), t);
}

GaugeConditions::GaugeConditions(const HudModel& model) : model_(&model), holds_(model.gauge_count(), 1) {
  for (std::size_t i = 0; i < model.gauge_count(); ++i) {
    eval_.emplace_back(model.layout().gauges[i].shown_when);
    const std::vector<int>& slots = model.condition_slots(i);
    eval_.back().bind([&](std::string_view name) {
      const auto& names = model.layout().gauges[i].shown_when.signals;
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return slots[k];
      return -1;
    });
  }
}

void GaugeConditions::reset() {
  for (auto& e : eval_) e.reset();
  std::fill(holds_.begin(), holds_.end(), 1);
}

void GaugeConditions::update(std::span<const double> values, double time) {
  // Every slot the layout reads is present (values has one per HudModel::signals()); a short span
  // (a caller without those signals) reads as NaN, so the conditions on them do not hold.
  const double* data = values.data();
  std::vector<double> padded;
  if (values.size() < model_->signals().size()) {
    padded.assign(model_->signals().size(), std::numeric_limits<double>::quiet_NaN());
    std::copy(values.begin(), values.end(), padded.begin());
    data = padded.data();
  }
  for (std::size_t i = 0; i < eval_.size(); ++i) {
    if (model_->layout().gauges[i].shown_when.empty()) continue;
    bool finite = true;
    for (int slot : model_->condition_slots(i)) finite = finite && slot >= 0 && std::isfinite(data[slot]);
    holds_[i] = finite && eval_[i].update(data, time) ? 1 : 0;
  }
}

bool gauge_shown(const HudModel& m, std::size_t i, const FrameInput& in) {
  return gauge_holds(m, i, in) && blink_on(m.layout().gauges[i].blink, in.time);
}

bool gauge_holds(const HudModel& m, std::size_t i, const FrameInput& in) {
  const dsl::GaugeDesc& g = m.layout().gauges[i];
  if (!visible_in(m, i, in.visible)) return false;
  if (!g.shown_when.empty()) {
    if (in.when.size() == m.gauge_count()) {
      if (!in.when[i]) return false;
    } else if (!condition_now(m, i, in.values, in.time)) {
      return false;
    }
  }
  if (const auto* brake = std::get_if<dsl::BrakeSignDesc>(&g.body)) {
    if (!(gauge_value(m, i, in) > brake->threshold)) return false;
  }
  return true;
}

bool gauge_critical(const HudModel& m, std::size_t i, const FrameInput& in) {
  const dsl::GaugeDesc& g = m.layout().gauges[i];
  double v = gauge_value(m, i, in);
  auto any = [&](const std::vector<dsl::CriticalBand>& bands, double x) {
    return std::any_of(bands.begin(), bands.end(), [&](const auto& cb) { return cb.band.contains(x); });
  };
  if (auto* d = std::get_if<dsl::AnalogDialDesc>(&g.body)) return any(d->critical, v);
  if (auto* d = std::get_if<dsl::InclinometerDesc>(&g.body)) return d->critical.band.contains(std::abs(v));
  if (auto* d = std::get_if<dsl::BarDesc>(&g.body)) return any(d->critical, v);
  if (auto* d = std::get_if<dsl::ArcDesc>(&g.body)) return any(d->critical, v);
  if (auto* d = std::get_if<dsl::DigitalDesc>(&g.body)) return any(d->critical, v);
  return false;
}

// ---- draw lists -----------------------------------------------------------------------------------

void build_static(const HudModel& m, double aspect, std::span<const std::uint8_t> visible, DrawList& out) {
  out.aspect = aspect;
  for (std::size_t i = 0; i < m.gauge_count(); ++i)
    if (m.cacheable(i) && visible_in(m, i, visible)) build_gauge(m, i, aspect, nullptr, Part::statics, out);
}

// Banners that share a slot (dsl::same_banner_slot) queue: only the highest priority one that holds
// is drawn (ties: the scenario's runtime banner, then the order of declaration), with "+N" for the
// N waiting behind it. Per gauge: -1 waits (not drawn), else how many wait behind it; `runtime`
// the same for the scenario's banner in the layout's banner slot.
struct BannerQueue {
  std::vector<int> gauge;
  int runtime = 0;
};

static dsl::GaugeDesc runtime_banner_gauge(const dsl::HudLayout& L, const RuntimeBanner& rb) {
  dsl::GaugeDesc g;
  g.name = "alarms";
  g.at = L.alarms.at;
  g.size = L.alarms.size;
  dsl::BannerDesc d;
  d.text = std::string(rb.text);
  d.detail = std::string(rb.detail);
  d.image = std::string(rb.image);
  d.priority = rb.priority;
  g.body = d;
  return g;
}

static BannerQueue queue_banners(const HudModel& m, double aspect, const FrameInput& in) {
  const dsl::HudLayout& L = m.layout();
  const int n = static_cast<int>(m.gauge_count());
  BannerQueue q;
  q.gauge.assign(static_cast<std::size_t>(n), 0);
  struct Candidate {
    int index;  // gauge index; n: the runtime banner
    dsl::HudBox box;
    int priority;
  };
  std::vector<Candidate> c;
  for (int i = 0; i < n; ++i) {
    const dsl::GaugeDesc& g = L.gauges[static_cast<std::size_t>(i)];
    // In the queue while it holds, whatever its blink phase (a blinking banner keeps its place).
    if (const auto* d = std::get_if<dsl::BannerDesc>(&g.body); d && gauge_holds(m, static_cast<std::size_t>(i), in))
      c.push_back({i, dsl::gauge_box(g, aspect), static_cast<int>(d->priority)});
  }
  if (in.banner.active)
    c.push_back({n, dsl::gauge_box(runtime_banner_gauge(L, in.banner), aspect), static_cast<int>(in.banner.priority)});
  if (c.size() < 2) return q;
  // Ahead in the queue: higher priority, then the runtime banner, then declared first.
  auto ahead = [&](const Candidate& a, const Candidate& b) {
    if (a.priority != b.priority) return a.priority > b.priority;
    if ((a.index == n) != (b.index == n)) return a.index == n;
    return a.index < b.index;
  };
  auto set = [&](int index, int v) {
    if (index == n) q.runtime = v;
    else q.gauge[static_cast<std::size_t>(index)] = v;
  };
  for (const Candidate& a : c) {
    int behind = 0;
    bool waits = false;
    for (const Candidate& b : c) {
      if (&a == &b || !dsl::same_banner_slot(a.box, b.box)) continue;
      if (ahead(b, a)) waits = true;
      else ++behind;
    }
    set(a.index, waits ? -1 : behind);
  }
  return q;
}

// The scenario's message area (title, message) and banner slot, drawn over the gauges. Their
// primitives carry the gauge numbers gauge_count() (messages) and gauge_count() + 1 (banner).
static void build_runtime(const HudModel& m, double aspect, const FrameInput& in, int banner_waiting,
                          DrawList& out) {
  const dsl::HudLayout& L = m.layout();
  const int n = static_cast<int>(m.gauge_count());
  if (!in.title.empty() || !in.message.empty()) {
    Builder b{out, L.palette, n};
    const double s = L.messages.size;
    const Vec2 c{L.messages.at.x * aspect, L.messages.at.y};
    b.text(std::string(in.title), {c.x, c.y - 0.22 * s}, 0.42 * s, L.palette.primary, HAnchor::center,
           VAnchor::middle, 0.9);
    b.text(std::string(in.message), {c.x, c.y + 0.30 * s}, 0.50 * s, L.palette.warning, HAnchor::center,
           VAnchor::middle);
  }
  if (in.banner.active && banner_waiting >= 0 && (!in.banner.blink || std::fmod(std::max(0.0, in.time), 1.0) < 0.7)) {
    Builder b{out, L.palette, n + 1};
    dsl::GaugeDesc g = runtime_banner_gauge(L, in.banner);
    banner_dynamic(b, g, std::get<dsl::BannerDesc>(g.body), aspect, banner_waiting);
  }
}

void build_dynamic(const HudModel& m, double aspect, const FrameInput& in, DrawList& out) {
  out.aspect = aspect;
  const BannerQueue queue = queue_banners(m, aspect, in);
  for (std::size_t i = 0; i < m.gauge_count(); ++i) {
    if (queue.gauge[i] < 0 || !gauge_shown(m, i, in)) continue;
    build_gauge(m, i, aspect, &in, m.cacheable(i) ? Part::dynamics : Part::both, out, queue.gauge[i]);
  }
  build_runtime(m, aspect, in, queue.runtime, out);
}

void build_frame(const HudModel& m, double aspect, const FrameInput& in, DrawList& out) {
  out.clear();
  build_static(m, aspect, in.visible, out);
  build_dynamic(m, aspect, in, out);
}

// ---- needle damping -------------------------------------------------------------------------------

NeedleFilter::NeedleFilter(const HudModel& model) : model_(&model), displayed_(model.gauge_count(), 0.0) {}

void NeedleFilter::reset(std::span<const double> values) {
  FrameInput in;
  in.values = values;
  for (std::size_t i = 0; i < displayed_.size(); ++i) displayed_[i] = gauge_value(*model_, i, in);
  primed_ = true;
}

void NeedleFilter::update(std::span<const double> values, double dt) {
  if (!primed_) return reset(values);
  FrameInput in;
  in.values = values;
  for (std::size_t i = 0; i < displayed_.size(); ++i) {
    double target = gauge_value(*model_, i, in);
    double tau = model_->layout().gauges[i].damping;
    if (!(tau > 0) || !(dt > 0)) {
      displayed_[i] = target;
      continue;
    }
    displayed_[i] += (1.0 - std::exp(-dt / tau)) * (target - displayed_[i]);
  }
}

std::string format_value(const std::string& format, double value) {
  if (!std::isfinite(value)) return "--";
  if (!dsl::number_format_excess(format).empty()) return "?";  // hudlint: E026 (a width of 1e9 is 1 GB of text)
  std::string s;
  try {
    s = fmt::format(fmt::runtime(format), value);
  } catch (const fmt::format_error&) {
    return "?";
  }
  // "-0", "-0.0": a value that rounds to zero has no sign.
  if (!s.empty() && s[0] == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace hudsim::hud
