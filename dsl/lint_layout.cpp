// hudlint checks of a HUD layout that need only the layout description: gauges outside the HUD
// area, overlapping gauges, clutter, and per gauge: bands outside the range or overlapping, ticks
// that do not divide the range, marks outside the range. (Legibility checks need the viewing
// geometry and fonts: they belong to the HUD's own lint file, dsl/lint_hud.cpp.)
//
// Gauge boxes are approximated as size x size squares centred on `at` (size in area heights;
// bars size x size*aspect), at the layout's reference aspect.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {
namespace {

constexpr double kMaxCoverage = 0.30;  // share of the HUD area covered by gauges
constexpr double kMaxOverlap = 0.02;   // overlap allowed, share of the smaller box

struct Box {
  double x0, y0, x1, y1;  // in area-height units: x in [0, aspect], y in [0, 1]
  double area() const { return std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0); }
};

Box box_of(const GaugeDesc& g, double aspect) {
  double cx = g.at.x * aspect, cy = g.at.y, h = g.size / 2;
  double w = h;
  if (auto* b = std::get_if<BarDesc>(&g.body)) w = h * b->aspect;  // a bar is narrow
  return {cx - w, cy - h, cx + w, cy + h};
}

struct Scale {
  const ValueBand* range = nullptr;
  double major = 0.0;
  const std::vector<CriticalBand>* critical = nullptr;
  const std::vector<ValueMark>* marks = nullptr;
};

Scale scale_of(const GaugeDesc& g) {
  Scale s;
  if (auto* a = std::get_if<AnalogDialDesc>(&g.body)) s = {&a->range, a->major_step, &a->critical, &a->recommended};
  if (auto* b = std::get_if<BarDesc>(&g.body)) s = {&b->range, b->major_step, &b->critical, &b->recommended};
  if (auto* r = std::get_if<ArcDesc>(&g.body)) s = {&r->range, r->major_step, &r->critical, &r->recommended};
  return s;
}

// A value in the gauge's display unit ("2200 rpm").
std::string show(const GaugeDesc& g, double v) {
  return fmt::format("{:.6g}{}", v * g.unit.scale + g.unit.offset, g.unit.name.empty() ? "" : " " + g.unit.name);
}

void lint_layout(LintContext& c) {
  if (c.tree.hud_file != c.root && c.tree.scenario_file != c.root) return;
  if (c.tree.hud_file < 0) return;
  // A scenario's HUD is linted when the HUD file itself is linted (or through the scenario once).
  const HudLayout& hud = c.tree.hud;
  const double aspect = hud.viewing.reference_aspect > 0 ? hud.viewing.reference_aspect : 16.0 / 9.0;
  auto where = [&](const GaugeDesc& g) { return c.session.range_at(g.file, g.line, g.column); };
  double covered = 0.0;
  for (size_t i = 0; i < hud.gauges.size(); ++i) {
    const GaugeDesc& g = hud.gauges[i];
    Box b = box_of(g, aspect);
    covered += b.area();
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > aspect || b.y1 > 1)
      c.session.diags.warning("W107", where(g), fmt::format("gauge '{}' reaches outside the HUD area", g.name))
          .note(fmt::format("its box spans x {:.3f}..{:.3f}, y {:.3f}..{:.3f} of the area (0..1)", b.x0 / aspect,
                            b.x1 / aspect, b.y0, b.y1));
    for (size_t j = 0; j < i; ++j) {
      const GaugeDesc& o = hud.gauges[j];
      Box ob = box_of(o, aspect);
      Box x{std::max(b.x0, ob.x0), std::max(b.y0, ob.y0), std::min(b.x1, ob.x1), std::min(b.y1, ob.y1)};
      double smaller = std::min(b.area(), ob.area());
      if (smaller > 0 && x.area() > kMaxOverlap * smaller)
        c.session.diags.warning("W108", where(g), fmt::format("gauges '{}' and '{}' overlap", g.name, o.name))
            .note(fmt::format("by {:.0f} % of the smaller one", 100 * x.area() / smaller), where(o));
    }
    Scale s = scale_of(g);
    if (!s.range) continue;
    const ValueBand& r = *s.range;
    double span = r.hi - r.lo;
    if (s.critical)
      for (size_t k = 0; k < s.critical->size(); ++k) {
        const ValueBand& band = (*s.critical)[k].band;
        if (band.lo < r.lo || band.hi > r.hi)
          c.session.diags.warning("W110", where(g), fmt::format("a band of gauge '{}' ({}..{}) lies outside its range {}..{}",
                                                                g.name, show(g, band.lo), show(g, band.hi), show(g, r.lo), show(g, r.hi)));
        for (size_t l = 0; l < k; ++l) {
          const ValueBand& other = (*s.critical)[l].band;
          if (band.lo < other.hi && other.lo < band.hi)
            c.session.diags.warning("W110", where(g), fmt::format("bands {}..{} and {}..{} of gauge '{}' overlap",
                                                                  show(g, other.lo), show(g, other.hi), show(g, band.lo),
                                                                  show(g, band.hi), g.name));
        }
      }
    if (s.major > 0 && span > 0) {
      double n = span / s.major;
      if (std::fabs(n - std::round(n)) > 1e-6 * std::max(1.0, n))
        c.session.diags.warning("W111", where(g), fmt::format("ticks of {} do not divide the range {}..{} of gauge '{}'",
                                                              show(g, s.major) , show(g, r.lo), show(g, r.hi), g.name))
            .note(fmt::format("the range holds {:.3g} tick steps", n));
    }
    if (s.marks)
      for (const auto& m : *s.marks)
        if (m.value < r.lo || m.value > r.hi)
          c.session.diags.warning("W112", where(g), fmt::format("mark {} of gauge '{}' lies outside its range {}..{}",
                                                                show(g, m.value), g.name, show(g, r.lo), show(g, r.hi)));
  }
  double area = aspect * 1.0;
  if (covered / area > kMaxCoverage)
    c.session.diags.warning("W109", c.session.range_at(hud.source_file, 1, 1),
                            fmt::format("the gauges cover {:.0f} % of the HUD area (limit {:.0f} %)", 100 * covered / area,
                                        100 * kMaxCoverage))
        .help("move gauges out of the trainee's line of sight or make them smaller");
}

const bool registered = register_lint("layout", &lint_layout);

}  // namespace
}  // namespace hudsim::dsl
