// The hud kind: viewing geometry, palette and gauges, lowered into HudLayout (dsl/desc_hud.h),
// then checked by lint_hud (layout, scales, legibility) whose findings become diagnostics.
//
//   hudsim 1 hud
//   hud "default" {
//     viewing { eye_distance = 0.9 m  area = (1.10, 0.62) m }
//     gauge tach analog {
//       source = engine.speed  at = (0.085, 0.80)  size = 0.27
//       range = 0..2500 rpm  ticks = 500 rpm  minor = 100 rpm  label_scale = 100
//       critical 2200..2500 rpm
//       cue = blink_outline  cue_blink = 2 Hz
//       mark 1800 rpm "PTO"
//       caption = "RPM x100"  digital = on  damping = 0.08 s
//     }
//     gauge out_of_fuel banner when fuel.level <= 1 % for 2 s { text = "OUT OF FUEL"  priority = danger  blink = 1 Hz }
//   }
#include <fmt/format.h>

#include <unordered_set>

#include <cmath>

#include "dsl/dsl.h"
#include "dsl/lint_hud.h"

namespace hudsim::dsl {
namespace {

constexpr double kPi = 3.14159265358979323846;

const Section viewing_section{
    "viewing",
    "Where the HUD is seen from: used by the legibility checks and to place the HUD area in the view.",
    {
        prop("eye_distance", number(dims::length).between(0.1, 100.0), "eye to the HUD's image plane")
            .defaults("0.9 m"),
        prop("area", vec(2, dims::length), "physical width and height of the HUD area").defaults("(1.10, 0.62) m"),
        prop("pixels_per_degree", number().between(1.0, 500.0), "angular resolution of the display at the eye")
            .defaults("20"),
        prop("aspect", number().between(0.2, 5.0), "width / height at which the layout is checked")
            .defaults("1.7778"),
        prop("area_in_view", vec(4), "the HUD area in the view image: (x, y, w, h) as fractions")
            .defaults("(0, 0, 1, 1)"),
        prop("backgrounds", list_of(colour()), "worst-case backgrounds (bright sky, dark soil)")
            .defaults("[#d6e6f5, #3a2e24]"),
        prop("clutter_limit", number().between(0.01, 1.0), "share of the HUD area gauges may cover before hudlint warns")
            .defaults("0.30"),
        prop("max_visible_gauges", number().between(1, 100), "gauges visible at once before hudlint warns (clutter)")
            .defaults("12"),
    }};

const Section palette_section{
    "palette",
    "The HUD's colours (at most four hues) and strokes (in HUD area heights).",
    {
        prop("primary", colour(), "scales, needles, text").defaults("#ecf4fa"),
        prop("recommended", colour(), "recommended marks and bands, highlights").defaults("#40e080"),
        prop("warning", colour(), "warning banners and bands").defaults("#ffb020"),
        prop("danger", colour(), "critical values and bands, danger banners").defaults("#ff3b30"),
        prop("halo", colour(), "the dark outline behind every stroke and glyph").defaults("#000000"),
        prop("halo_alpha", number().between(0.0, 1.0), "opacity of the halo").defaults("0.88"),
        prop("halo_width", number().between(0.0, 0.05), "halo width on each side").defaults("0.0028"),
        prop("stroke", number().between(0.0005, 0.05), "standard stroke width").defaults("0.0034"),
        prop("fine_stroke", number().between(0.0005, 0.05), "minor tick stroke width").defaults("0.0022"),
        prop("face_alpha", number().between(0.0, 1.0), "opacity of the dark face behind dials").defaults("0.34"),
    }};

const Section messages_section{
    "messages",
    "The message area: the current task's title and one message of the scenario (the first holding rule's).",
    {
        prop("at", vec(2), "centre of the area (fractions of the HUD area)").defaults("(0.5, 0.07)"),
        prop("size", number().between(0.01, 0.5), "height of the two lines (HUD area heights)").defaults("0.05"),
    }};

const Section alarms_section{
    "alarms",
    "The banner slot: the breakdown that ended the run, or the most important alarm, in its priority's colour.",
    {
        prop("at", vec(2), "centre of the banner (fractions of the HUD area)").defaults("(0.5, 0.42)"),
        prop("size", number().between(0.02, 0.5), "height of the banner (HUD area heights)").defaults("0.12"),
    }};

const Section gauge_section{
    "gauge",
    "One gauge, image, message, sign or banner. Keys a kind does not use are reported.",
    {
        prop("source", signal(), "the signal shown"),
        prop("unit", text(), "display unit of labels and values (default: the unit the range is written in)"),
        prop("at", vec(2), "centre in HUD area fractions: x left to right, y top to bottom").required(),
        prop("size", number().between(0.001, 1.0),
             "height in area heights: dial diameter, bar height, text size; digital: the digits' height, and the box is "
             "as wide as the widest value (`format` applied to both ends of `range`, \"888\" without one) plus the "
             "unit at 0.45 size, e.g. 3.2 x size for 0..2000 kg")
            .required(),
        prop("color", colour(), "colour of the live parts (default: the palette's primary)"),
        prop("visible", boolean(), "shown from the start (the scenario may show and hide gauges)").defaults("on"),
        prop("blink", number(dims::frequency).at_least(0.0), "the whole gauge blinks (banners)").defaults("0 Hz"),
        prop("duty", number().between(0.0, 1.0), "on-fraction of a blink period").defaults("0.5"),
        prop("damping", number(dims::time).at_least(0.0), "needle time constant, first order").defaults("0 s"),
        // scales
        prop("range", any_range(),
             "value range of the scale (analog, bar, arc; inclinometer: -a..a; digital: optional, sets the box's width)"),
        prop("start", number(dims::angle), "angle of the range's low end, clockwise from 12 o'clock"),
        prop("sweep", number(dims::angle), "angle from the low to the high end, clockwise"),
        prop("ticks", any_quantity(), "major tick step"),
        prop("minor", any_quantity(), "minor tick step"),
        prop("label_scale", number(), "labels show value / label_scale (RPM x100)").defaults("1"),
        prop("label_format", text(), "number format of the tick labels").defaults("\"{:.0f}\""),
        entry("label", {label("value", any_quantity()), label("text", text())}, "an explicit scale label").many(),
        entry("critical", {label("band", any_range(), "values")},
              "a critical band: drawn in red; inside it the gauge turns red and shows its cue")
            .many(),
        prop("cue", one_of({"blink", "outline", "blink_outline", "none"}), "the second cue that accompanies red")
            .defaults("blink_outline"),
        prop("cue_blink", number(dims::frequency).at_least(0.0), "blink frequency of the cue").defaults("2 Hz"),
        prop("cue_duty", number().between(0.0, 1.0), "on-fraction of a cue blink period").defaults("0.5"),
        entry("warning", {label("band", any_range())},
              "a warning band: drawn in amber; inside it the gauge's live parts turn amber (inclinometer: of |roll|)")
            .many(),
        entry("mark", {label("value", any_quantity()), optional_label("text", text())},
              "a recommended value: a green wedge (bar: a tick across the tape and a wedge with the text beside it)")
            .many(),
        entry("band", {label("values", any_range())}, "a recommended band, drawn green (bar: beside the tape)").many(),
        prop("caption", text(),
             "small text on the gauge (dial: under the digits, below the hub; digital: above the value); a caption "
             "naming the unit (\"LOAD kg\", \"RPM x100\" for rpm) stands for it: the unit is not printed again"),
        prop("digital", boolean(), "show the value as digits too"),
        prop("format", text(), "number format of the digital value (fmt syntax, e.g. \"{:.0f}\")"),
        prop("limit", number(dims::angle), "inclinometer: the rollover limit"),
        prop("aspect", number().between(0.02, 1.0), "bar: width / height").defaults("0.16"),
        prop("anchor", one_of({"left", "center", "right"}), "digital and text: alignment").defaults("center"),
        // images, messages, signs, banners
        prop("image", path(), "a PNG with alpha"),
        prop("text", text(), "text of a message or banner"),
        prop("detail", text(), "second line of a banner"),
        prop("priority", one_of({"danger", "warning", "info"}), "banner priority").defaults("warning"),
        entry("gear", {label("value", number()), label("text", text())}, "a gear of the gate (gear sign)").many(),
        prop("threshold", number().at_least(0.0), "brake sign: shown while the source exceeds it").defaults("0.05"),
        prop("letter", text(), "brake sign: the letter inside").defaults("\"P\""),
    }};

HudColor rgb(uint32_t c) {
  return {static_cast<uint8_t>((c >> 16) & 0xff), static_cast<uint8_t>((c >> 8) & 0xff), static_cast<uint8_t>(c & 0xff)};
}

// Range value of an expression checked as a range.
bool range_of(const Expr* x, ValueBand& out) {
  if (!x || x->kind != ExprKind::Range || x->args.size() != 2) return false;
  out = {x->args[0].number, x->args[1].number};
  return true;
}

// The lowering of one gauge; reads only the keys its kind uses (the others are reported).
struct GaugeReader {
  Block& b;
  GaugeDesc& g;
  Dim dim;  // of the range (or of the source's values)
  bool have_dim = false;

  void check_dim(const Expr* x, const char* what) {
    if (!x || !have_dim) return;
    Dim d = x->kind == ExprKind::Range && !x->args.empty() ? x->args[0].dim : x->dim;
    if (d != dim)
      b.error(x->range, fmt::format("dimension mismatch: {} is {}, the range is {}", what, d.name(), dim.name()), "E011");
  }

  void display_unit() {
    if (b.has("unit")) {
      std::string u = b.text("unit");
      if (auto unit = parse_unit(u)) {
        if (!have_dim || unit->dim == dim) g.unit = {u, 1.0 / unit->factor, -unit->offset / unit->factor};
        if (have_dim && unit->dim != dim)
          b.error(b.where("unit"),
                  fmt::format("dimension mismatch: unit \"{}\" is {}, the range is {}", u, unit->dim.name(), dim.name()),
                  "E011");
      } else {
        b.error(b.where("unit"), fmt::format("unknown unit \"{}\"", u), "E010");
      }
      return;
    }
    const Expr* r = b.has("range") ? b.expr("range") : nullptr;
    if (r && r->kind == ExprKind::Range && r->args.size() == 2 && r->args[1].has_unit) {
      const std::string& u = r->args[1].text;
      if (auto unit = parse_unit(u)) g.unit = {u, 1.0 / unit->factor, -unit->offset / unit->factor};
    }
  }

  ValueBand range(bool required = true) {
    ValueBand r;
    const Expr* x = b.has("range") ? b.expr("range") : nullptr;
    if (!range_of(x, r)) {
      if (required)
        b.error(b.range(), fmt::format("gauge '{}' ({}) needs a `range = lo..hi`", g.name, b.label_text(1)), "E013");
      return r;
    }
    dim = x->args[0].dim;
    have_dim = true;
    return r;
  }
  // A step is a difference: 20 degC is a step of 20 K.
  double step(const char* key) {
    if (!b.has(key)) return 0.0;
    const Expr* x = b.expr(key);
    check_dim(x, key);
    return b.number(key) - (x ? x->offset : 0.0);
  }
  std::vector<CriticalBand> critical() {
    std::vector<CriticalBand> out;
    std::vector<Block> all = b.all("critical");
    if (all.empty()) return out;
    std::string cue = b.text("cue");
    CriticalCue k = cue == "blink"     ? CriticalCue::blink
                    : cue == "outline" ? CriticalCue::outline
                    : cue == "none"    ? CriticalCue::none
                                       : CriticalCue::blink_and_outline;
    Blink blink{b.number("cue_blink"), b.number("cue_duty")};
    for (Block c : all) {
      CriticalBand cb;
      const Expr* x = c.label(0);
      range_of(x, cb.band);
      check_dim(x, "the critical band");
      cb.cue = k;
      cb.blink = blink;
      out.push_back(cb);
    }
    return out;
  }
  std::vector<ValueBand> bands(const char* key) {
    std::vector<ValueBand> out;
    for (Block e : b.all(key)) {
      ValueBand v;
      const Expr* x = e.label(0);
      range_of(x, v);
      check_dim(x, key);
      out.push_back(v);
    }
    return out;
  }
  std::vector<ValueMark> marks(const char* key) {
    std::vector<ValueMark> out;
    for (Block e : b.all(key)) {
      const Expr* x = e.label(0);
      check_dim(x, key);
      out.push_back({x && x->kind == ExprKind::Number ? x->number : 0.0, e.label_count() > 1 ? e.label_text(1) : ""});
    }
    return out;
  }
  std::string text_or(const char* key, std::string fallback) { return b.has(key) ? b.text(key) : fallback; }
  double angle_or(const char* key, double fallback) { return b.has(key) ? b.number(key) : fallback; }
  bool bool_or(const char* key, bool fallback) { return b.has(key) ? b.boolean(key) : fallback; }

  TextAnchor anchor() {
    std::string a = b.text("anchor");
    return a == "left" ? TextAnchor::left : a == "right" ? TextAnchor::right : TextAnchor::center;
  }

  void body(const std::string& kind) {
    if (kind == "analog") {
      AnalogDialDesc d;
      d.range = range();
      d.start_angle = angle_or("start", d.start_angle);
      d.sweep = angle_or("sweep", d.sweep);
      d.major_step = step("ticks");
      d.minor_step = step("minor");
      d.label_scale = b.number("label_scale");
      d.label_format = b.text("label_format");
      d.labels = marks("label");
      d.critical = critical();
      d.warning = bands("warning");
      d.recommended = marks("mark");
      d.recommended_bands = bands("band");
      d.caption = b.text("caption");
      d.digital = bool_or("digital", false);
      d.digital_format = text_or("format", d.digital_format);
      g.body = d;
    } else if (kind == "inclinometer") {
      InclinometerDesc d;
      ValueBand r = range(false);
      if (have_dim) {
        if (dim != dims::angle)
          b.error(b.where("range"), fmt::format("an inclinometer's range is an angle, not {}", dim.name()), "E011");
        if (std::abs(r.lo + r.hi) > 1e-9 * std::max(1.0, std::abs(r.hi)))
          b.error(b.where("range"), "an inclinometer's range is symmetric: write -a..a", "E029");
        d.range = std::max(std::abs(r.lo), std::abs(r.hi));
      } else {
        dim = dims::angle;
        have_dim = true;
      }
      if (b.has("limit")) d.limit = b.number("limit");
      if (b.has("ticks")) d.major_step = step("ticks");
      if (b.has("minor")) d.minor_step = step("minor");
      auto c = critical();
      if (c.size() > 1) b.error(b.where("critical"), "an inclinometer takes one critical band (of |roll|)", "E029");
      if (!c.empty()) d.critical = c[0];
      d.warning = bands("warning");
      d.digital = bool_or("digital", true);
      d.digital_format = text_or("format", d.digital_format);
      g.body = d;
    } else if (kind == "bar") {
      BarDesc d;
      d.range = range();
      d.aspect = b.number("aspect");
      d.major_step = step("ticks");
      d.minor_step = step("minor");
      d.label_format = b.text("label_format");
      d.critical = critical();
      d.warning = bands("warning");
      d.recommended = marks("mark");
      d.recommended_bands = bands("band");
      d.caption = b.text("caption");
      d.digital = bool_or("digital", true);
      d.digital_format = text_or("format", d.digital_format);
      g.body = d;
    } else if (kind == "arc") {
      ArcDesc d;
      d.range = range();
      d.start_angle = angle_or("start", d.start_angle);
      d.sweep = angle_or("sweep", d.sweep);
      d.major_step = step("ticks");
      d.minor_step = step("minor");
      d.label_format = b.text("label_format");
      d.critical = critical();
      d.warning = bands("warning");
      d.recommended = marks("mark");
      d.recommended_bands = bands("band");
      d.caption = b.text("caption");
      d.digital = bool_or("digital", true);
      d.digital_format = text_or("format", d.digital_format);
      g.body = d;
    } else if (kind == "digital") {
      DigitalDesc d;
      d.range = range(false);  // optional: the display unit and the widest value (the box's width)
      d.format = text_or("format", d.format);
      d.anchor = anchor();
      d.caption = b.text("caption");
      d.critical = critical();
      d.warning = bands("warning");
      g.body = d;
    } else if (kind == "image") {
      ImageDesc d;
      d.path = b.path("image");
      if (!b.has("image")) b.error(b.range(), fmt::format("image '{}' needs `image = \"file.png\"`", g.name), "E013");
      g.body = d;
    } else if (kind == "text") {
      TextDesc d;
      d.text = b.text("text");
      d.anchor = anchor();
      if (!b.has("text")) b.error(b.range(), fmt::format("message '{}' needs `text = \"...\"`", g.name), "E013");
      g.body = d;
    } else if (kind == "gear") {
      GearSignDesc d;
      auto gears = marks("gear");
      if (!gears.empty()) d.gears = gears;
      g.body = d;
    } else if (kind == "brake") {
      BrakeSignDesc d;
      d.threshold = b.number("threshold");
      d.letter = b.text("letter");
      g.body = d;
    } else if (kind == "banner") {
      BannerDesc d;
      d.text = b.text("text");
      d.detail = b.text("detail");
      std::string p = b.text("priority");
      d.priority = p == "danger" ? BannerPriority::danger : p == "info" ? BannerPriority::info : BannerPriority::warning;
      if (b.has("image")) d.image = b.path("image");
      if (!b.has("text")) b.error(b.range(), fmt::format("banner '{}' needs `text = \"...\"`", g.name), "E013");
      g.body = d;
    }
  }
};

// The keys each gauge kind reads (besides the common ones); used for "does not apply" messages.
const char* kind_keys(const std::string& kind) {
  if (kind == "analog")
    return "range, start, sweep, ticks, minor, label_scale, label_format, label, critical, cue, cue_blink, cue_duty, "
           "warning, mark, band, caption, digital, format";
  if (kind == "inclinometer")
    return "range, limit, ticks, minor, critical, cue, cue_blink, cue_duty, warning, digital, format";
  if (kind == "bar")
    return "range, aspect, ticks, minor, label_format, critical, cue, cue_blink, cue_duty, warning, mark, band, "
           "caption, digital, format";
  if (kind == "arc")
    return "range, start, sweep, ticks, minor, label_format, critical, cue, cue_blink, cue_duty, warning, mark, "
           "band, caption, digital, format";
  if (kind == "digital") return "range, format, anchor, caption, critical, cue, cue_blink, cue_duty, warning";
  if (kind == "image") return "image";
  if (kind == "text") return "text, anchor";
  if (kind == "gear") return "gear";
  if (kind == "brake") return "threshold, letter";
  if (kind == "banner") return "text, detail, priority, image";
  return "";
}

// "a bar", "an inclinometer".
std::string with_article(const std::string& word) {
  return (std::string("aeiou").find(word.empty() ? 'x' : word[0]) != std::string::npos ? "an " : "a ") + word;
}

// Entries of a gauge its kind did not read: reported here, with the keys the kind takes.
void report_inapplicable(Block& b, const std::string& kind) {
  if (!b.entry()) return;
  for (const Entry& c : b.entry()->children) {
    if (c.used) continue;
    c.used = true;
    bool cue = c.key == "cue" || c.key == "cue_blink" || c.key == "cue_duty";
    Diagnostic& d = b.error(c.key_range,
                            cue ? fmt::format("'{}' has no effect: this {} gauge has no `critical` band", c.key, kind)
                                : fmt::format("'{}' does not apply to {} gauge", c.key, with_article(kind)),
                            "E012");
    if (!cue)
      d.note(fmt::format("{} gauge takes: {}; every gauge takes: source, unit, at, size, color, visible, blink, "
                         "duty, damping",
                         with_article(kind), kind_keys(kind)));
  }
}

void lower_hud(Block& root, HudLayout& L) {
  // One gauge section serves every kind; each kind reads its own keys (the others are reported
  // per entry by report_inapplicable), so every key counts as read by this loader.
  for (const Key& k : gauge_section.keys) root.session().mark_queried(&k);
  L.name = root.label_text(0);
  L.source_file = root.session().sources.file(root.file()).path;
  bool area_ok = true;  // the legibility checks below divide by the area
  if (Block v = root.child("viewing"); true) {
    L.viewing.eye_distance = v.number("eye_distance");
    auto area = v.vector("area");
    if (area.size() == 2) L.viewing.area_width = area[0], L.viewing.area_height = area[1];
    // Every legibility check divides by the area: a zero or negative one is one error here, not a
    // cascade of "size >= inf" and negative-pixel warnings.
    area_ok = L.viewing.area_width > 0 && L.viewing.area_height > 0;
    if (!area_ok)
      v.error(v.where("area"),
              fmt::format("the HUD area is {} m x {} m: its width and height must be positive", L.viewing.area_width,
                          L.viewing.area_height),
              "E045")
          .help("the physical size of the HUD area on the windshield, e.g. `area = (1.10, 0.62) m`");
    L.viewing.pixels_per_degree = v.number("pixels_per_degree");
    L.viewing.reference_aspect = v.number("aspect");
    L.viewing.clutter_limit = v.number("clutter_limit");
    L.viewing.max_visible_gauges = static_cast<int>(v.number("max_visible_gauges"));
    auto in_view = v.vector("area_in_view");
    if (in_view.size() == 4) L.viewing.area_in_view = {in_view[0], in_view[1], in_view[2], in_view[3]};
    if (in_view.size() == 4 && !(in_view[2] > 0 && in_view[3] > 0))
      v.error(v.where("area_in_view"),
              fmt::format("the HUD area in the view is {} x {} (fractions of the view): its width and height must be "
                          "positive", in_view[2], in_view[3]),
              "E045")
          .help("(x, y, w, h) as fractions of the view image, e.g. `area_in_view = (0, 0, 1, 1)`");
    L.viewing.worst_backgrounds.clear();
    if (const Expr* bg = v.expr("backgrounds"); bg && bg->kind == ExprKind::List)
      for (const auto& c : bg->args) L.viewing.worst_backgrounds.push_back(rgb(colour_value(c)));
  }
  for (auto [key, slot] : {std::pair{"messages", &L.messages}, std::pair{"alarms", &L.alarms}}) {
    Block b = root.child(key);
    auto at = b.vector("at");
    if (at.size() == 2) slot->at = {at[0], at[1]};
    slot->size = b.number("size");
  }
  if (Block p = root.child("palette"); true) {
    L.palette.primary = rgb(p.colour("primary"));
    L.palette.recommended = rgb(p.colour("recommended"));
    L.palette.warning = rgb(p.colour("warning"));
    L.palette.danger = rgb(p.colour("danger"));
    L.palette.halo = rgb(p.colour("halo"));
    L.palette.halo_alpha = p.number("halo_alpha");
    L.palette.halo_width = p.number("halo_width");
    L.palette.stroke_width = p.number("stroke");
    L.palette.fine_stroke_width = p.number("fine_stroke");
    L.palette.face_alpha = p.number("face_alpha");
  }
  std::vector<SourceRange> where;
  const ConditionScope scope = root.session().condition_scope();
  const int errors_before = root.session().diags.error_count();
  std::unordered_set<std::string> declared;  // gauge names (a linear-time duplicate check)
  for (Block b : root.all("gauge")) {
    GaugeDesc g;
    g.name = b.label_text(0);
    const std::string kind = b.label_text(1);
    if (!declared.insert(g.name).second)
      b.error(b.label(0)->range, fmt::format("gauge '{}' declared twice", g.name), "E027");
    g.source = b.text("source");
    auto at = b.vector("at");
    if (at.size() == 2) g.at = {at[0], at[1]};
    g.size = b.number("size");
    if (b.has("color")) g.color = rgb(b.colour("color"));
    g.visible = b.boolean("visible");
    g.blink = {b.number("blink"), b.number("duty")};
    g.damping = b.number("damping");
    if (const Expr* w = b.when()) compile_condition(*w, scope, root.session().diags, g.shown_when);
    GaugeReader r{b, g, {}, false};
    r.body(kind);
    r.display_unit();
    report_inapplicable(b, kind);
    bool needs_source = kind != "image" && kind != "text" && kind != "banner";
    if (needs_source && g.source.empty())
      b.error(b.range(), fmt::format("gauge '{}' ({}) needs `source = signal.name`", g.name, kind), "E013");
    const SourceFile& f = root.session().sources.file(b.range().file);
    g.file = f.path;
    f.line_col(b.range().begin, g.line, g.column);
    where.push_back(b.label(0) ? b.label(0)->range : b.range());
    L.gauges.push_back(std::move(g));
  }
  // Layout and legibility checks, on a layout that lowered without errors, reported at the gauge
  // they concern. Codes the lowering already reports itself (missing source, duplicates) are left out.
  if (root.session().diags.error_count() > errors_before || !area_ok) return;
  HudLintLimits limits;
  limits.max_coverage = L.viewing.clutter_limit;
  limits.max_visible_gauges = L.viewing.max_visible_gauges;
  for (const HudFinding& f : lint_hud(L, limits, scope.signal)) {
    if (f.code == "E013" || f.code == "E027") continue;
    SourceRange at = root.range();
    int i = f.gauge.empty() ? -1 : L.index_of(f.gauge);
    if (i >= 0) at = where[static_cast<std::size_t>(i)];
    if (f.error)
      root.session().diags.error(f.code, at, f.message);
    else
      root.session().diags.warning(f.code, at, f.message);
  }
}

const bool registered = register_schema<HudLayout>(
    "hud", "A HUD layout: viewing geometry, palette and gauges on the windshield.",
    {
        block("viewing", {}, viewing_section, "viewing geometry").optional_block(),
        block("palette", {}, palette_section, "colours and strokes").optional_block(),
        block("messages", {}, messages_section, "where the scenario's task title and message are drawn")
            .optional_block(),
        block("alarms", {}, alarms_section, "where the scenario's breakdown or alarm banner is drawn").optional_block(),
        block("gauge",
              {label("name", name(), "the gauge's name (scenarios show, hide and highlight it by name)"),
               label("kind", one_of({"analog", "inclinometer", "bar", "arc", "digital", "image", "text", "gear",
                                     "brake", "banner"}),
                     "what it is")},
              gauge_section, "a gauge")
            .many()
            .with_when(false),
    },
    &lower_hud);

}  // namespace
}  // namespace hudsim::dsl
