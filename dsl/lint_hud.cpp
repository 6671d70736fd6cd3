// HUD layout checks: geometry, scales, legibility (character size, contrast, colours, blinking).
#include "dsl/lint_hud.h"

#include <fmt/format.h>

#include <cctype>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace hudsim::dsl {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt_or(const std::string& format, double v, const std::string& fallback) {
  if (!number_format_excess(format).empty()) return fallback;
  try {
    return fmt::format(fmt::runtime(format), v);
  } catch (const fmt::format_error&) {
    return fallback;
  }
}

// Widest value a gauge is expected to print, for box estimates.
double widest_value(const GaugeDesc& g) {
  auto range_of = [&]() -> std::pair<double, double> {
    if (auto* d = std::get_if<AnalogDialDesc>(&g.body)) return {d->range.lo, d->range.hi};
    if (auto* d = std::get_if<BarDesc>(&g.body)) return {d->range.lo, d->range.hi};
    if (auto* d = std::get_if<ArcDesc>(&g.body)) return {d->range.lo, d->range.hi};
    return {0.0, 888.0};
  };
  auto [lo, hi] = range_of();
  double a = std::abs(lo * g.unit.scale + g.unit.offset), b = std::abs(hi * g.unit.scale + g.unit.offset);
  return std::max(a, b);
}

}  // namespace

HudBox intersect(const HudBox& a, const HudBox& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

double text_width_em(const std::string& s) {
  double w = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned char ch = static_cast<unsigned char>(s[i]);
    if (ch >= 0x80) {  // a multi-byte code point (degree sign, ...): count once
      if ((ch & 0xC0) == 0xC0) w += 0.50;
      continue;
    }
    if (ch >= '0' && ch <= '9') w += 0.636;
    else if (ch == ' ' || ch == '.' || ch == ',' || ch == ':') w += 0.318;
    else if (ch == '-') w += 0.361;
    else if (ch == '%') w += 0.950;
    else if (ch == 'M' || ch == 'W' || ch == 'm' || ch == 'w') w += 0.86;
    else if (ch >= 'A' && ch <= 'Z') w += 0.70;
    else if (ch == 'i' || ch == 'l' || ch == 'j' || ch == 'I') w += 0.28;
    else w += 0.60;
  }
  return w;
}

HudBox gauge_box(const GaugeDesc& g, double aspect) {
  const double cx = g.at.x * aspect, cy = g.at.y, s = g.size, r = 0.5 * s;
  auto around = [&](double hw, double top, double bottom) { return HudBox{cx - hw, cy - top, cx + hw, cy + bottom}; };
  switch (g.kind()) {
    case GaugeKind::analog_dial:
    case GaugeKind::inclinometer:
    case GaugeKind::arc:
      return around(r, r, r);
    case GaugeKind::bar: {
      namespace k = bar_metrics;
      const auto& d = std::get<BarDesc>(g.body);
      const double wb = s * d.aspect, x0 = cx - wb / 2, x1 = cx + wb / 2;
      double left = x0 - 0.035 * s, right = x1 + k::column * s + 0.02 * s;
      if (d.major_step > 0) {
        std::string lab = fmt_or(d.label_format, widest_value(g), "888");
        left = x0 - k::label_gap * s - text_width_em(lab) * k::label_em * s;
      }
      for (const auto& m : d.recommended)
        right = std::max(right, m.label.empty() ? x1 + k::mark_base * s
                                                : x1 + k::mark_text * s + text_width_em(m.label) * k::mark_em * s);
      double top = cy - 0.5 * s - 0.5 * k::label_em * s, bottom = cy + 0.5 * s + 0.5 * k::label_em * s;
      if (!d.caption.empty()) {
        top = cy - 0.5 * s - (k::caption_y + 0.5 * k::caption_em) * s;
        double hw = text_width_em(d.caption) * k::caption_em * s / 2;
        left = std::min(left, cx - hw), right = std::max(right, cx + hw);
      }
      if (d.digital) {
        bottom = cy + 0.5 * s + (k::digital_y + 0.5 * k::digital_em) * s;
        double hw = text_width_em(fmt_or(d.digital_format, widest_value(g), "8.88")) * k::digital_em * s / 2;
        left = std::min(left, cx - hw), right = std::max(right, cx + hw);
      }
      return {left, top, right, bottom};
    }
    case GaugeKind::digital: {
      // Width: the widest of the value the format prints at either end of the range ("888" without
      // a range) plus the unit after it, and the caption; see digital_metrics.
      namespace k = digital_metrics;
      const auto& d = std::get<DigitalDesc>(g.body);
      double wv = text_width_em(fmt_or(d.format, 888.0, "888"));
      if (d.range.hi != d.range.lo)
        wv = std::max(text_width_em(fmt_or(d.format, d.range.lo * g.unit.scale + g.unit.offset, "888")),
                      text_width_em(fmt_or(d.format, d.range.hi * g.unit.scale + g.unit.offset, "888")));
      wv *= s;
      const bool unit_after = !g.unit.name.empty() && !caption_names_unit(d.caption, g.unit.name);
      double wu = unit_after ? k::unit_gap * s + text_width_em(g.unit.name) * k::unit_em * s : 0.0;
      double wc = text_width_em(d.caption) * k::caption_em * s;
      double w = std::max(wv + wu, wc);
      double top = d.caption.empty() ? k::value_top * s : (k::caption_y + 0.5 * k::caption_em) * s;
      double x0 = d.anchor == TextAnchor::left ? cx : d.anchor == TextAnchor::right ? cx - w : cx - w / 2;
      return {x0, cy - top, x0 + w, cy + k::value_bottom * s};
    }
    case GaugeKind::image:
      return around(r, r, r);
    case GaugeKind::text: {
      const auto& d = std::get<TextDesc>(g.body);
      double w = text_width_em(d.text) * s;
      double x0 = d.anchor == TextAnchor::left ? cx : d.anchor == TextAnchor::right ? cx - w : cx - w / 2;
      return {x0, cy - 0.5 * s, x0 + w, cy + 0.5 * s};
    }
    case GaugeKind::gear_sign: {
      const auto& d = std::get<GearSignDesc>(g.body);
      double row = 0.21 * s * (std::max<std::size_t>(d.gears.size(), 1) - 1) + 0.17 * s;
      return around(std::max(0.36 * s, row / 2), 0.48 * s, 0.56 * s);
    }
    case GaugeKind::brake_sign:
      return around(0.48 * s, 0.48 * s, 0.48 * s);
    case GaugeKind::banner: {
      const auto& d = std::get<BannerDesc>(g.body);
      double pad = 0.9 * s + (d.image.empty() ? 0.0 : 0.9 * s);
      double w = std::max({3.4 * s, text_width_em(d.text) * 0.42 * s + pad, text_width_em(d.detail) * 0.18 * s + pad});
      return around(w / 2, r, r);
    }
  }
  return around(r, r, r);
}

bool caption_names_unit(const std::string& caption, const std::string& unit) {
  if (unit.empty() || caption.size() < unit.size()) return false;
  auto lower = [](unsigned char c) { return static_cast<char>(std::tolower(c)); };
  auto word_char = [](unsigned char c) { return std::isalnum(c) != 0 || c >= 0x80; };
  for (std::size_t i = 0; i + unit.size() <= caption.size(); ++i) {
    bool same = true;
    for (std::size_t j = 0; j < unit.size() && same; ++j) same = lower(caption[i + j]) == lower(unit[j]);
    if (!same) continue;
    bool starts = i == 0 || !word_char(caption[i - 1]) || !word_char(unit.front());
    bool ends = i + unit.size() == caption.size() || !word_char(caption[i + unit.size()]) || !word_char(unit.back());
    if (starts && ends) return true;
  }
  return false;
}

// sRGB -> linear, WCAG 2.
double relative_luminance(HudColor c) {
  auto lin = [](std::uint8_t v) {
    double x = v / 255.0;
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}
double contrast_ratio(HudColor a, HudColor b) {
  double la = relative_luminance(a), lb = relative_luminance(b);
  if (la < lb) std::swap(la, lb);
  return (la + 0.05) / (lb + 0.05);
}
HudColor blend(HudColor fg, HudColor bg, double alpha) {
  auto mix = [&](std::uint8_t f, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(alpha * f + (1 - alpha) * b, 0.0, 255.0)));
  };
  return {mix(fg.r, bg.r), mix(fg.g, bg.g), mix(fg.b, bg.b)};
}

namespace {

// Smallest em height of any text a gauge draws, in area heights (mirrors hud_primitives.cpp).
double smallest_text_em(const GaugeDesc& g) {
  const double s = g.size, r = 0.5 * s;
  switch (g.kind()) {
    case GaugeKind::analog_dial: {
      const auto& d = std::get<AnalogDialDesc>(g.body);
      double em = 0.19 * r;
      if (!d.caption.empty()) em = std::min(em, 0.14 * r);
      if (d.digital && !g.unit.name.empty()) em = std::min(em, 0.12 * r);
      return em;
    }
    case GaugeKind::inclinometer: return 0.15 * r;
    case GaugeKind::arc: return std::get<ArcDesc>(g.body).caption.empty() ? 0.24 * r : 0.12 * r;
    case GaugeKind::bar: return std::min(0.075 * s, std::get<BarDesc>(g.body).caption.empty() ? 1.0 : 0.07 * s);
    case GaugeKind::digital: {
      const auto& d = std::get<DigitalDesc>(g.body);
      double em = g.unit.name.empty() ? s : 0.45 * s;
      return d.caption.empty() ? em : std::min(em, 0.34 * s);
    }
    case GaugeKind::text: return s;
    case GaugeKind::gear_sign: return 0.17 * s;
    case GaugeKind::brake_sign: return 0.34 * s;
    case GaugeKind::banner: return std::get<BannerDesc>(g.body).detail.empty() ? 0.42 * s : 0.18 * s;
    case GaugeKind::image: return 1.0;
  }
  return 1.0;
}

struct Linter {
  const HudLayout& L;
  const HudLintLimits& lim;
  const std::function<SignalInfo(std::string_view)>& signal;
  std::vector<HudFinding> out;

  // Severity follows the code: E... errors, W... warnings (hudlint --strict promotes them).
  void add(bool /*error*/, const char* code, const GaugeDesc* g, std::string msg) {
    HudFinding f;
    f.error = code[0] == 'E';
    f.code = code;
    f.message = std::move(msg);
    if (g) {
      f.gauge = g->name;
      f.file = g->file;
      f.line = g->line;
      f.column = g->column;
    } else {
      f.file = L.source_file;
    }
    out.push_back(std::move(f));
  }
  std::string shown(const GaugeDesc& g, double v) const {
    return fmt::format("{:g}{}{}", v * g.unit.scale + g.unit.offset, g.unit.name.empty() ? "" : " ", g.unit.name);
  }

  void range(const GaugeDesc& g, const ValueBand& r) {
    if (!(r.hi > r.lo))
      add(true, "E035", &g,
          fmt::format("gauge '{}': range {}..{} is {}", g.name, shown(g, r.lo), shown(g, r.hi),
                      r.hi == r.lo ? "empty" : "inverted (low end above high end)"));
  }
  void band(const GaugeDesc& g, const ValueBand& r, const ValueBand& b, const char* what) {
    if (b.lo > b.hi) {
      add(true, "E035", &g, fmt::format("gauge '{}': {} band {}..{} is inverted", g.name, what, shown(g, b.lo), shown(g, b.hi)));
      return;
    }
    const double eps = 1e-9 * std::max(1.0, std::abs(r.hi - r.lo));
    if (b.lo < r.lo - eps || b.hi > r.hi + eps)
      add(true, "W110", &g,
          fmt::format("gauge '{}': {} band {}..{} lies outside the range {}..{}", g.name, what, shown(g, b.lo),
                      shown(g, b.hi), shown(g, r.lo), shown(g, r.hi)));
  }
  void mark(const GaugeDesc& g, const ValueBand& r, double v, const char* what) {
    const double eps = 1e-9 * std::max(1.0, std::abs(r.hi - r.lo));
    if (v < r.lo - eps || v > r.hi + eps)
      add(true, "W112", &g,
          fmt::format("gauge '{}': {} at {} lies outside the range {}..{}", g.name, what, shown(g, v), shown(g, r.lo),
                      shown(g, r.hi)));
  }
  void ticks(const GaugeDesc& g, const ValueBand& r, double major, double minor) {
    auto divides = [](double span, double step) {
      double q = span / step;
      return std::abs(q - std::round(q)) < 1e-6 * std::max(1.0, q);
    };
    if (major < 0 || minor < 0) {
      add(true, "W111", &g, fmt::format("gauge '{}': tick steps must be positive", g.name));
      return;
    }
    if (!(r.hi > r.lo)) return;
    const double magnitude = std::max(std::abs(r.lo), std::abs(r.hi));
    for (double step : {major, minor})
      if (step > 0 && step < kMinTickStepRelative * magnitude) {
        add(true, "E026", &g,
            fmt::format("gauge '{}': tick step {} is too fine for the range {}..{}, limit {:g} of its largest end",
                        g.name, shown(g, step), shown(g, r.lo), shown(g, r.hi), kMinTickStepRelative));
        return;
      }
    if (major > 0 && (r.hi - r.lo) / major > 200)
      add(true, "W111", &g, fmt::format("gauge '{}': {:.0f} major ticks are too many to read", g.name, (r.hi - r.lo) / major));
    else if (major > 0 && !divides(r.hi - r.lo, major))
      add(false, "W111", &g,
          fmt::format("gauge '{}': major tick step {} does not divide the range {}..{}", g.name, shown(g, major),
                      shown(g, r.lo), shown(g, r.hi)));
    if (major > 0 && minor > 0 && !divides(major, minor))
      add(false, "W111", &g,
          fmt::format("gauge '{}': minor tick step {} does not divide the major step {}", g.name, shown(g, minor),
                      shown(g, major)));
  }
  void blink(const GaugeDesc& g, const Blink& b, const char* what) {
    if (!b.enabled()) return;
    if (b.frequency_hz < lim.blink_min_hz || b.frequency_hz > lim.blink_max_hz)
      add(true, "W116", &g,
          fmt::format("gauge '{}': {} blinks at {:g} Hz, outside {:g}..{:g} Hz", g.name, what, b.frequency_hz,
                      lim.blink_min_hz, lim.blink_max_hz));
    else if (b.frequency_hz > lim.max_flashes_per_s)
      add(true, "W116", &g,
          fmt::format("gauge '{}': {} flashes {:g} times per second; at most {:g} (photosensitivity)", g.name, what,
                      b.frequency_hz, lim.max_flashes_per_s));
    if (!(b.duty > 0.0 && b.duty < 1.0))
      add(true, "W116", &g, fmt::format("gauge '{}': {} blink duty {:g} must lie strictly between 0 and 1", g.name, what, b.duty));
  }
  void critical(const GaugeDesc& g, const CriticalBand& cb) {
    if (cb.cue == CriticalCue::none)
      add(true, "W117", &g,
          fmt::format("gauge '{}': a critical band is shown in red only; add a second cue (blink or outline)", g.name));
    if (cb.cue == CriticalCue::blink || cb.cue == CriticalCue::blink_and_outline) blink(g, cb.blink, "its critical cue");
  }
  void format(const GaugeDesc& g, const std::string& f) {
    std::string excess = number_format_excess(f);
    if (!excess.empty()) {
      add(true, "E026", &g,
          fmt::format("gauge '{}': number format \"{}\": {} is above the limit of {} characters", g.name, f, excess,
                      kMaxFormatWidth));
      return;
    }
    try {
      (void)fmt::format(fmt::runtime(f), 1.0);
    } catch (const fmt::format_error& e) {
      add(true, "E029", &g, fmt::format("gauge '{}': bad number format \"{}\": {}", g.name, f, e.what()));
    }
  }

  void gauge(const GaugeDesc& g) {
    std::visit(
        [&](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<T, AnalogDialDesc>) {
            range(g, d.range);
            ticks(g, d.range, d.major_step, d.minor_step);
            for (const auto& cb : d.critical) band(g, d.range, cb.band, "critical"), critical(g, cb);
            for (const auto& w : d.warning) band(g, d.range, w, "warning");
            for (const auto& b : d.recommended_bands) band(g, d.range, b, "recommended");
            for (const auto& m : d.recommended) mark(g, d.range, m.value, "recommended mark");
            for (const auto& m : d.labels) mark(g, d.range, m.value, "label");
            format(g, d.label_format);
            if (d.digital) format(g, d.digital_format);
            if (!(std::abs(d.sweep) > 0) || std::abs(d.sweep) > 2 * kPi)
              add(true, "E035", &g, fmt::format("gauge '{}': dial sweep must lie in (0, 360] deg", g.name));
          } else if constexpr (std::is_same_v<T, InclinometerDesc>) {
            if (!(d.range > 0) || d.range > kPi / 2)
              add(true, "E035", &g, fmt::format("gauge '{}': inclinometer range must lie in (0, 90] deg", g.name));
            else if (!(d.limit > 0) || d.limit > d.range)
              add(true, "W112", &g,
                  fmt::format("gauge '{}': roll limit {} lies outside the scale (0, {}]", g.name, shown(g, d.limit),
                              shown(g, d.range)));
            ticks(g, {-d.range, d.range}, d.major_step, d.minor_step);
            if (d.critical.band.lo < 0 || d.critical.band.lo > d.range)
              add(true, "W110", &g,
                  fmt::format("gauge '{}': critical roll {} lies outside the scale", g.name, shown(g, d.critical.band.lo)));
            critical(g, d.critical);
            for (const auto& w : d.warning) band(g, {0.0, d.range}, w, "warning");
            if (d.digital) format(g, d.digital_format);
          } else if constexpr (std::is_same_v<T, BarDesc> || std::is_same_v<T, ArcDesc>) {
            range(g, d.range);
            ticks(g, d.range, d.major_step, d.minor_step);
            for (const auto& cb : d.critical) band(g, d.range, cb.band, "critical"), critical(g, cb);
            for (const auto& w : d.warning) band(g, d.range, w, "warning");
            for (const auto& b : d.recommended_bands) band(g, d.range, b, "recommended");
            for (const auto& m : d.recommended) mark(g, d.range, m.value, "recommended mark");
            format(g, d.label_format);
            if (d.digital) format(g, d.digital_format);
          } else if constexpr (std::is_same_v<T, DigitalDesc>) {
            for (const auto& cb : d.critical) critical(g, cb);
            format(g, d.format);
          } else if constexpr (std::is_same_v<T, BannerDesc>) {
            if (d.priority == BannerPriority::danger && !g.blink.enabled() && d.image.empty())
              add(true, "W117", &g,
                  fmt::format("gauge '{}': a danger banner is shown in red only; make it blink or give it an image",
                              g.name));
          }
        },
        g.body);
    blink(g, g.blink, "the gauge");
    bool needs_source = g.kind() != GaugeKind::image && g.kind() != GaugeKind::text && g.kind() != GaugeKind::banner;
    if (needs_source && g.source.empty())
      add(true, "E013", &g, fmt::format("gauge '{}' has no source signal", g.name));
    if (g.color && *g.color == L.palette.danger && g.kind() == GaugeKind::digital)
      add(false, "W117", &g, fmt::format("gauge '{}' is always red: red is reserved for critical values", g.name));
    if (!(g.size > 0)) add(true, "W107", &g, fmt::format("gauge '{}': size must be positive", g.name));
  }

  void legibility() {
    const HudViewing& v = L.viewing;
    for (const auto& g : L.gauges) {
      double em = smallest_text_em(g);
      double cap_m = em * kCapHeightPerEm * v.area_height;
      double arcmin = 2.0 * std::atan(cap_m / (2.0 * v.eye_distance)) * (180.0 / kPi) * 60.0;
      if (arcmin < lim.min_char_arcmin)
        add(true, "W113", &g,
            fmt::format("gauge '{}': its smallest characters subtend {:.1f} arcmin at {:g} m; at least {:g} arcmin "
                        "(size >= {:.3f})",
                        g.name, arcmin, v.eye_distance, lim.min_char_arcmin, g.size * lim.min_char_arcmin / arcmin));
    }
    // Strokes: the finest line must cover at least one pixel of the target display.
    const double area_deg = 2.0 * std::atan(v.area_height / (2.0 * v.eye_distance)) * (180.0 / kPi);
    const double fine_px = L.palette.fine_stroke_width * area_deg * v.pixels_per_degree;
    if (fine_px < 1.0)
      add(true, "W113", nullptr,
          fmt::format("the fine stroke is {:.2f} px wide on a display of {:g} pixels per degree; at least 1 px",
                      fine_px, v.pixels_per_degree));
    // Colours: the palette's four roles plus any per-gauge override.
    struct Use {
      HudColor c;
      std::string what;
      const GaugeDesc* g;
    };
    std::vector<Use> colors{{L.palette.primary, "palette colour primary", nullptr},
                            {L.palette.recommended, "palette colour recommended", nullptr},
                            {L.palette.warning, "palette colour warning", nullptr},
                            {L.palette.danger, "palette colour danger", nullptr}};
    for (const auto& g : L.gauges)
      if (g.color) colors.push_back({*g.color, "colour of gauge '" + g.name + "'", &g});
    std::set<std::tuple<int, int, int>> distinct;
    for (const auto& u : colors) distinct.insert({u.c.r, u.c.g, u.c.b});
    if (static_cast<int>(distinct.size()) > lim.max_colors)
      add(true, "W115", nullptr,
          fmt::format("the layout uses {} colours; at most {} (the palette's roles)", distinct.size(), lim.max_colors));
    for (const auto& [c, what, gauge] : colors) {
      for (const auto& bg : v.worst_backgrounds) {
        HudColor behind = L.palette.halo_alpha > 0 ? blend(L.palette.halo, bg, L.palette.halo_alpha) : bg;
        double k = contrast_ratio(c, behind);
        if (k < lim.min_contrast)
          add(true, "W114", gauge,
              fmt::format("{} #{:02x}{:02x}{:02x} has contrast {:.2f}:1 over background #{:02x}{:02x}{:02x} "
                          "(with its halo); at least {:g}:1",
                          what, c.r, c.g, c.b, k, bg.r, bg.g, bg.b, lim.min_contrast));
      }
    }
  }

  void geometry() {
    const double aspect = L.viewing.reference_aspect;
    const double eps = 1e-9;
    std::vector<HudBox> boxes;
    for (const auto& g : L.gauges) {
      HudBox b = gauge_box(g, aspect);
      boxes.push_back(b);
      if (b.x0 < -eps || b.y0 < -eps || b.x1 > aspect + eps || b.y1 > 1 + eps)
        add(true, "W107", &g,
            fmt::format("gauge '{}' extends outside the HUD area: it spans x {:.3f}..{:.3f}, y {:.3f}..{:.3f} "
                        "(area fractions)",
                        g.name, b.x0 / aspect, b.x1 / aspect, b.y0, b.y1));
    }
    auto priority_name = [](BannerPriority p) {
      return p == BannerPriority::danger ? "danger" : p == BannerPriority::info ? "info" : "warning";
    };
    for (std::size_t i = 0; i < L.gauges.size(); ++i)
      for (std::size_t j = i + 1; j < L.gauges.size(); ++j) {
        const auto &a = L.gauges[i], &b = L.gauges[j];
        // Hidden at the start: shown by a scenario, whose lint checks what each task shows.
        if (!a.visible || !b.visible) continue;
        // Both findings below need the boxes to meet: test that first, the conditions only then
        // (a layout of 200 gauges has 20,000 pairs; the interval analysis is the costly part).
        if (!(intersect(boxes[i], boxes[j]).area() > 0)) continue;
        ConditionProgram sa, sb;
        std::vector<const ConditionProgram*> both = drawn_when(a, sa), wb = drawn_when(b, sb);
        both.insert(both.end(), wb.begin(), wb.end());
        if (!can_hold_together(both, signal)) continue;  // never drawn at the same time
        // Banners in one slot queue by priority; at the same priority only the order decides.
        if (a.kind() == GaugeKind::banner && b.kind() == GaugeKind::banner) {
          const auto &da = std::get<BannerDesc>(a.body), &db = std::get<BannerDesc>(b.body);
          if (same_banner_slot(boxes[i], boxes[j]) && da.priority == db.priority)
            add(false, "W118", &b,
                fmt::format("banners '{}' and '{}' share a slot and can hold at once, both at priority {}: '{}' is "
                            "drawn and '{}' waits until it clears",
                            a.name, b.name, priority_name(da.priority), a.name, b.name));
          continue;
        }
        std::string m = overlap_message(a, b, aspect, lim);
        if (!m.empty()) add(false, "W108", &b, m);
      }
    double covered = 0;
    int count = 0;
    for (std::size_t i = 0; i < L.gauges.size(); ++i) {
      if (!L.gauges[i].visible || L.gauges[i].kind() == GaugeKind::banner) continue;
      covered += boxes[i].area();
      ++count;
    }
    covered /= aspect;
    if (covered > lim.max_coverage)
      add(false, "W109", nullptr,
          fmt::format("gauges cover {:.0f}% of the HUD area; keep it under {:.0f}% so the work stays visible",
                      100 * covered, 100 * lim.max_coverage));
    if (count > lim.max_visible_gauges)
      add(false, "W109", nullptr,
          fmt::format("{} gauges are visible at once; at most {} (clutter)", count, lim.max_visible_gauges));
  }
};

}  // namespace

std::string number_format_excess(std::string_view f) {
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '{') continue;
    if (i + 1 < f.size() && f[i + 1] == '{') {
      ++i;  // "{{" is a literal brace
      continue;
    }
    size_t close = f.find('}', i);
    size_t colon = f.find(':', i);
    if (close == std::string_view::npos || colon == std::string_view::npos || colon > close) continue;
    // Each run of digits of the spec is a width or (after '.') a precision.
    for (size_t k = colon + 1; k < close;) {
      if (!std::isdigit(static_cast<unsigned char>(f[k]))) {
        ++k;
        continue;
      }
      bool precision = f[k - 1] == '.';
      size_t b = k;
      while (k < close && std::isdigit(static_cast<unsigned char>(f[k]))) ++k;
      std::string_view run = f.substr(b, k - b);
      if (run.size() > 3 || std::stoi(std::string(run)) > kMaxFormatWidth)
        return fmt::format("{} {}", precision ? "precision" : "width", run);
    }
    i = close;
  }
  return {};
}

std::vector<const ConditionProgram*> drawn_when(const GaugeDesc& g, ConditionProgram& scratch) {
  std::vector<const ConditionProgram*> out;
  if (!g.shown_when.empty()) out.push_back(&g.shown_when);
  if (const auto* brake = std::get_if<BrakeSignDesc>(&g.body); brake && !g.source.empty()) {
    scratch = comparison_condition(g.source, CondOp::Gt, brake->threshold);
    out.push_back(&scratch);
  }
  return out;
}

bool same_banner_slot(const HudBox& a, const HudBox& b) { return intersect(a, b).area() > 0; }

std::string overlap_message(const GaugeDesc& a, const GaugeDesc& b, double aspect, const HudLintLimits& lim) {
  HudBox ba = gauge_box(a, aspect), bb = gauge_box(b, aspect);
  double overlap = intersect(ba, bb).area();
  double smaller = std::min(ba.area(), bb.area());
  if (!(smaller > 0) || overlap <= lim.max_overlap * smaller) return {};
  auto box = [&](const HudBox& x) {
    return fmt::format("x {:.3f}..{:.3f}, y {:.3f}..{:.3f}", x.x0 / aspect, x.x1 / aspect, x.y0, x.y1);
  };
  return fmt::format("gauges '{}' ({}) and '{}' ({}) overlap ({:.0f}% of the smaller; area fractions)", a.name, box(ba),
                     b.name, box(bb), 100.0 * overlap / smaller);
}

std::vector<HudFinding> lint_hud(const HudLayout& layout, const HudLintLimits& limits,
                                 const std::function<SignalInfo(std::string_view)>& signal) {
  Linter l{layout, limits, signal, {}};
  std::set<std::string> names;
  for (const auto& g : layout.gauges) {
    if (!names.insert(g.name).second)
      l.add(true, "E027", &g, fmt::format("gauge name '{}' is used twice", g.name));
    l.gauge(g);
  }
  l.legibility();
  l.geometry();
  return l.out;
}

}  // namespace hudsim::dsl
