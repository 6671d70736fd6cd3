// A minimal hud schema so that HUD layouts load and lint before the HUD helper's full schema
// (dsl/schema_hud.cpp, which owns the hud kind) lands. DELETE THIS FILE when schema_hud.cpp
// exists: both register the `gauge` key of the hud kind, and the schema self-test
// (Schema.TablesAreConsistent) fails on the duplicate.
//
//   hud "Default" {
//     gauge tach analog { source = engine.speed  range = 0..2500 rpm  at = (0.08, 0.80)  size = 0.12
//                         red = 2200..2500 rpm }
//   }
#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section gauge_section{
    "gauge",
    "A gauge on the windshield.",
    {
        prop("source", signal(), "the signal shown").required(),
        prop("range", any_range(), "scale range, in the signal's dimension"),
        prop("at", vec(2), "centre, as fractions of the HUD area (x right, y down)").required(),
        prop("size", number().between(0.0, 1.0), "height as a fraction of the HUD area's height").defaults("0.1"),
        prop("red", any_range(), "critical band drawn red (with a blinking outline)").many(),
        entry("mark", {label("value", any_quantity(), "the value"), optional_label("text", text(), "a short label")},
              "a recommended mark")
            .many(),
        prop("ticks", any_quantity(), "major tick spacing"),
        prop("format", text(), "fmt-style format of the digital value").defaults("\"{:.0f}\""),
        prop("caption", text(), "small caption").defaults("\"\""),
        prop("color", colour(), "colour of the live parts"),
    }};

HudColor to_color(uint32_t rgb) {
  return HudColor{static_cast<uint8_t>(rgb >> 16), static_cast<uint8_t>(rgb >> 8), static_cast<uint8_t>(rgb)};
}

void lower_hud(Block& root, HudLayout& hud) {
  hud.name = root.label_text(0);
  hud.source_file = root.session().sources.file(root.file()).path;
  const SensorCatalogue* sensors = root.session().sensors;
  for (Block g : root.all("gauge")) {
    GaugeDesc d;
    d.name = g.label_text(0);
    std::string kind = g.label_text(1);
    d.source = g.text("source");
    auto at = g.vector("at");
    if (at.size() == 2) d.at = {at[0], at[1]};
    d.size = g.number("size");
    if (g.has("color")) d.color = to_color(g.colour("color"));
    if (hud.find(d.name)) g.error(g.label(0)->range, fmt::format("gauge '{}' defined twice", d.name), "E027");
    // The source must be a sensor of the machine, and ranges must have its dimension.
    const SensorDesc* sensor = sensors ? sensors->find(d.source) : nullptr;
    if (sensors && !sensor) {
      std::vector<std::string_view> names;
      for (const auto& s : sensors->sensors) names.push_back(s.name);
      Diagnostic& e = g.error(g.expr("source")->range, fmt::format("unknown signal '{}'", d.source), "E023");
      auto near = nearest(d.source, names);
      if (!near.empty()) e.help(fmt::format("did you mean '{}'?", near));
    }
    auto check_dim = [&](const Expr* x) {
      if (!sensor || !x) return;
      const Expr& v = x->kind == ExprKind::Range ? x->args[0] : *x;
      if (v.kind != ExprKind::Number) return;
      auto a_dim = [](const Dim& dim) {
        if (dim.dimensionless()) return std::string("dimensionless");
        std::string n = dim.name();
        return (std::string_view("aeiou").find(n[0]) != std::string_view::npos ? "an " : "a ") + n;
      };
      const SourceFile& f = g.session().sources.file(x->range.file);
      std::string written = f.text.substr(x->range.begin, x->range.end - x->range.begin);
      if (v.dim != sensor->dim || (!v.has_unit && !sensor->dim.dimensionless()))
        g.error(x->range,
                v.has_unit ? fmt::format("incompatible units: '{}' is {}{}, but {} is {}", d.source, a_dim(sensor->dim),
                                         sensor->unit.empty() ? "" : " (" + sensor->unit + ")", written, a_dim(v.dim))
                           : fmt::format("incompatible units: '{}' is {}{}, but {} has no unit", d.source,
                                         a_dim(sensor->dim), sensor->unit.empty() ? "" : " (" + sensor->unit + ")", written),
                "E024");
    };
    if (sensor) {
      d.unit.name = sensor->unit;
      d.unit.scale = sensor->unit_factor != 0.0 ? 1.0 / sensor->unit_factor : 1.0;
    }
    check_dim(g.expr("range"));
    check_dim(g.expr("ticks"));
    Interval r = g.range("range");
    ValueBand range{r.lo, r.hi};
    std::vector<CriticalBand> red;
    for (Block band : g.all("red")) {
      check_dim(band.value());
      const Expr* x = band.value();
      if (x && x->kind == ExprKind::Range) red.push_back({{x->args[0].number, x->args[1].number}});
    }
    std::vector<ValueMark> marks;
    for (Block m : g.all("mark")) {
      check_dim(m.label(0));
      marks.push_back({m.label_number(0), m.label_count() > 1 ? m.label_text(1) : std::string()});
    }
    double ticks = g.number("ticks");
    std::string format = g.text("format");
    std::string caption = g.text("caption");
    if (kind == "analog") {
      AnalogDialDesc a;
      a.range = range;
      a.major_step = ticks;
      a.critical = red;
      a.recommended = marks;
      a.caption = caption;
      a.digital_format = format;
      d.body = a;
    } else if (kind == "bar") {
      BarDesc b;
      b.range = range;
      b.major_step = ticks;
      b.critical = red;
      b.recommended = marks;
      b.caption = caption;
      b.digital_format = format;
      d.body = b;
    } else if (kind == "arc") {
      ArcDesc a;
      a.range = range;
      a.major_step = ticks;
      a.critical = red;
      a.recommended = marks;
      a.caption = caption;
      a.digital_format = format;
      d.body = a;
    } else if (kind == "inclinometer") {
      InclinometerDesc i;
      if (r.hi > 0) i.range = r.hi;
      if (!red.empty()) i.limit = red.front().band.lo;
      d.body = i;
    } else {
      DigitalDesc dd;
      dd.format = format;
      dd.caption = caption;
      dd.critical = red;
      d.body = dd;
    }
    if ((kind == "analog" || kind == "bar" || kind == "arc") && !g.has("range"))
      g.error(g.key_range(), fmt::format("a {} gauge needs `range = a..b`", kind), "E013");
    const SourceFile& f = root.session().sources.file(g.range().file);
    d.file = f.path;
    f.line_col(g.range().begin, d.line, d.column);
    hud.gauges.push_back(std::move(d));
  }
}

const bool registered = register_schema<HudLayout>(
    "hud_bridge", "Gauges (minimal schema until the HUD's own lands).",
    {block("gauge",
           {label("name", name(), "the gauge's name (scenarios refer to it)"),
            label("kind", one_of({"analog", "bar", "arc", "digital", "inclinometer"}), "how it is drawn")},
           gauge_section, "a gauge")
         .many()},
    &lower_hud);

}  // namespace
}  // namespace hudsim::dsl
