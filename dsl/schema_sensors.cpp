// The machine's sensor catalogue:
//   sensors {
//     seed = 1
//     sensor cabin.roll {
//       unit = "deg"  range = -45..45 deg  doc = "..."
//       measure inclinometer { body = cabin  at = (0, 0, 1.2) m  axis = roll }
//       rate = 100 Hz  noise = 0.1 deg  quantum = 0.1 deg  filter = 0.2 s  latency = 20 ms
//     }
//   }
// Names of bodies, joints and element signals are resolved by the assembly (physics/sensors/);
// this file checks the form: the measurement kinds and their keys, dimensions and bounds.
#include <fmt/format.h>

#include <unordered_set>

#include <cmath>

#include "dsl/dsl.h"

namespace hudsim::dsl {

const char* measure_kind_name(MeasureKind k) {
  switch (k) {
    case MeasureKind::kNone: return "none";
    case MeasureKind::kSignal: return "signal";
    case MeasureKind::kInclinometer: return "inclinometer";
    case MeasureKind::kAccelerometer: return "accelerometer";
    case MeasureKind::kDistance: return "distance";
    case MeasureKind::kAngle: return "angle";
    case MeasureKind::kPosition: return "position";
    case MeasureKind::kHeading: return "heading";
    case MeasureKind::kJoint: return "joint";
    case MeasureKind::kConstant: return "constant";
    case MeasureKind::kPlaceholder: return "placeholder";
  }
  return "?";
}

namespace {

constexpr double kMaxLatency = 1.0;  // s: the delay line is allocated at load, one slot per step

// The keys each measurement kind takes: the single table behind the lowering and its messages.
struct KindSpec {
  MeasureKind kind;
  std::vector<std::string_view> required;
  std::vector<std::string_view> optional;
};
const std::vector<KindSpec>& kind_specs() {
  static const std::vector<KindSpec> specs = {
      {MeasureKind::kSignal, {"source"}, {"times"}},
      {MeasureKind::kInclinometer, {"body", "axis"}, {"at"}},
      {MeasureKind::kAccelerometer, {"body", "component"}, {"at"}},
      {MeasureKind::kDistance, {"body", "to"}, {"at", "to_at", "component", "axes"}},
      {MeasureKind::kAngle, {"body", "relative_to"}, {"about", "direction"}},
      {MeasureKind::kPosition, {"body", "component"}, {"at"}},
      {MeasureKind::kHeading, {"body"}, {}},
      {MeasureKind::kJoint, {"joint"}, {"coordinate"}},
      {MeasureKind::kConstant, {"value"}, {}},
      {MeasureKind::kPlaceholder, {"value", "reason"}, {}},
  };
  return specs;
}
std::vector<std::string_view> kind_names() {
  std::vector<std::string_view> out;
  for (const auto& s : kind_specs()) out.push_back(measure_kind_name(s.kind));
  return out;
}
std::string keys_of(const KindSpec& s) {
  std::string out;
  for (auto k : s.required) out += fmt::format("{}{}", out.empty() ? "" : ", ", k);
  for (auto k : s.optional) out += fmt::format("{}[{}]", out.empty() ? "" : ", ", k);
  return out;
}

const Section measure_section{
    "measure",
    "What the sensor measures. The kind (the label) says which keys apply: signal: source, [times]; "
    "inclinometer: body, axis, [at]; accelerometer: body, component, [at]; distance: body, to, [at, to_at, "
    "component, axes]; angle: body, relative_to, [about, direction]; position: body, component, [at]; "
    "heading: body; joint: joint, [coordinate]; constant: value; placeholder: value, reason. Points are in the body's "
    "authored frame (from its origin, not its centre of mass); the names of bodies, joints and element "
    "signals are resolved when the machine is assembled.",
    {
        prop("source", list_of(name()),
             "signal: the element signal read (engine.speed), or a list whose mean is taken"),
        prop("times", list_of(name()),
             "signal: multiplies each source by this signal (wheel speed times its loaded radius)"),
        prop("body", name(), "the body carrying the sensor (distance: the body measured from)"),
        prop("at", vec(3, dims::length), "the sensor's point on the body, body frame").defaults("(0, 0, 0) m"),
        prop("axis", one_of({"roll", "pitch"}),
             "inclinometer: roll = atan2(f_y, f_z), pitch = atan2(-f_x, sqrt(f_y^2 + f_z^2)) of the specific "
             "force f = a - g in body axes (a steady lateral acceleration shows as roll)"),
        prop("component", one_of({"x", "y", "z", "length"}),
             "distance: one component of the vector or its length; position: a world coordinate; "
             "accelerometer: a body-axis component of f = a - g"),
        prop("to", name(), "distance: the body measured to"),
        prop("to_at", vec(3, dims::length), "distance: the point on `to`, its body frame").defaults("(0, 0, 0) m"),
        prop("axes", one_of({"world", "body"}), "distance: components in world axes or in `body`'s axes")
            .defaults("world"),
        prop("relative_to", name(),
             "angle: a body (encoder: zero when both bodies' axes are aligned), ground (the world axes) or "
             "horizon (gravity-referenced: zero when `direction` is level, pointing along up x about)"),
        prop("about", vec(3), "angle: rotation axis in body axes; positive is right-handed about it")
            .defaults("(0, 1, 0)"),
        prop("direction", vec(3),
             "angle: the body direction whose rotation is read, perpendicular to `about` (default: the body's x "
             "axis, or y when `about` is along x)"),
        prop("joint", name(), "joint: the tree joint whose coordinate is read"),
        prop("coordinate", integer().at_least(0.0),
             "joint: which coordinate of a joint with several (model-info names it joint.<i>); default: the only one"),
        prop("value", any_quantity(), "constant, placeholder: the value; its dimension is the range's"),
        prop("reason", text(), "placeholder: what the real measurement waits for (shown in model-info)"),
    }};

const Section sensor_section{
    "sensor",
    "One signal the machine publishes. Processing runs in this order: sample-and-hold at the rate, bias and "
    "noise (per sample), low-pass filter (every step), quantisation, latency. Noise, bias and quantum have the "
    "range's dimension.",
    {
        prop("unit", text(), "display unit (km/h, rpm, deg, %, kg ...); its dimension must match the range")
            .defaults("\"\""),
        prop("range", any_range(), "declared range of the value; conditions and gauges are checked against it")
            .required(),
        prop("nominal", any_quantity(),
             "the value in ordinary operation, in the range's dimension and inside it; hudsnap's preview starts "
             "its slider there (default: mid-range)"),
        prop("doc", text(), "what the sensor measures, one line").required(),
        prop("discrete", boolean(), "the signal takes whole values only (gear number)").defaults("off"),
        block("measure", {label("kind", one_of(kind_names()), "what is measured")}, measure_section,
              "what the sensor measures (without it the signal is published by another system)"),
        prop("rate", number(dims::frequency).at_least(0.0), "sample rate; the reading holds between samples "
             "(0: every step)").defaults("0 Hz"),
        prop("noise", any_quantity().at_least(0.0), "standard deviation of additive Gaussian noise, per sample (before the filter)"),
        prop("bias", any_quantity(), "constant offset added to the reading"),
        prop("quantum", any_quantity().at_least(0.0), "quantisation step (the reading is rounded to a multiple)"),
        prop("filter", number(dims::time).at_least(0.0), "time constant of a first-order low-pass (0: none)")
            .defaults("0 s"),
        prop("latency", number(dims::time).between(0.0, kMaxLatency),
             "delay of the reading, rounded to whole physics steps").defaults("0 s"),
        prop("seed", integer().at_least(0.0),
             "this sensor's noise seed (default: from the catalogue's seed and the sensor's name)"),
    }};

const Section sensors_section{
    "sensors",
    "The sensor catalogue: the signals the HUD and scenarios may use, and how each is measured.",
    {
        prop("seed", integer().at_least(0.0), "seed of the sensors' noise; the same seed repeats a run bit for bit")
            .defaults("1"),
        block("sensor", {label("name", name(), "signal name, e.g. engine.speed")}, sensor_section,
              "declares one signal")
            .many(),
    }};

std::array<double, 3> vec3(const Block& b, std::string_view key) {
  auto v = b.vector(key);
  std::array<double, 3> out{0, 0, 0};
  for (std::size_t i = 0; i < 3 && i < v.size(); ++i) out[i] = v[i];
  return out;
}
double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
std::array<double, 3> unit(std::array<double, 3> v) {
  const double n = norm(v);
  for (auto& c : v) c /= n;
  return v;
}

// A processing quantity of the range's dimension (noise, bias, quantum); SI, 0 when absent.
double quantity(Block& s, const SensorDesc& d, std::string_view key) {
  if (!s.has(key)) return 0.0;
  const Expr* x = s.expr(key);
  if (!x || x->kind != ExprKind::Number) return 0.0;
  if (x->dim != d.dim)
    s.error(x->range,
            fmt::format("dimension mismatch: '{}' of sensor '{}' is {}, the range is {}", key, d.name,
                        x->dim.dimensionless() ? "dimensionless" : x->dim.name(),
                        d.dim.dimensionless() ? "dimensionless" : d.dim.name()),
            "E011")
        .help(d.dim.dimensionless() ? std::string("write a plain number")
                                    : fmt::format("write it in a unit of {} ({})", d.dim.name(), d.dim.si_unit()));
  return x->number;
}

void lower_measure(Block& m, SensorDesc& d) {
  MeasureDesc& md = d.measure;
  const std::string kind = m.label_text(0);
  const KindSpec* spec = nullptr;
  for (const auto& s : kind_specs())
    if (kind == measure_kind_name(s.kind)) spec = &s;
  if (!spec) return;  // the enum check reported it
  md.kind = spec->kind;
  const char* article = std::string_view("aeiou").find(kind[0]) != std::string_view::npos ? "an" : "a";
  for (auto key : spec->required)
    if (!m.has(key)) {
      const Key* k = m.section()->find(key);
      m.error(m.key_range(), fmt::format("{} {} measurement needs `{}`", article, kind, key), "E013")
          .help(fmt::format("add `{} = <{}>`", key, k ? k->value.describe() : "value"));
    }
  auto enum_of = [&](std::string_view key) { return m.text(key); };
  switch (md.kind) {
    case MeasureKind::kSignal:
      md.sources = m.names("source");
      if (m.has("times")) {
        md.times = m.names("times");
        if (md.times.size() != md.sources.size())
          m.error(m.where("times"),
                  fmt::format("`times` lists {} signal{}, `source` {}: give one factor per source", md.times.size(),
                              md.times.size() == 1 ? "" : "s", md.sources.size()),
                  "E029");
      }
      break;
    case MeasureKind::kInclinometer:
      md.body = m.text("body");
      md.at = vec3(m, "at");
      md.tilt = enum_of("axis") == "pitch" ? TiltAxis::kPitch : TiltAxis::kRoll;
      break;
    case MeasureKind::kAccelerometer:
    case MeasureKind::kPosition: {
      md.body = m.text("body");
      md.at = vec3(m, "at");
      const std::string c = enum_of("component");
      md.component = c == "x" ? Component::kX : c == "y" ? Component::kY : c == "z" ? Component::kZ : Component::kLength;
      if (md.kind == MeasureKind::kPosition && c == "length")
        m.error(m.where("component"), "a position measurement reads one world coordinate: x, y or z", "E016");
      break;
    }
    case MeasureKind::kDistance: {
      md.body = m.text("body");
      md.at = vec3(m, "at");
      md.to = m.text("to");
      md.to_at = vec3(m, "to_at");
      const std::string c = m.has("component") ? enum_of("component") : std::string("length");
      md.component = c == "x" ? Component::kX : c == "y" ? Component::kY : c == "z" ? Component::kZ : Component::kLength;
      md.axes = enum_of("axes") == "body" ? Axes::kBody : Axes::kWorld;
      break;
    }
    case MeasureKind::kAngle: {
      md.body = m.text("body");
      md.relative_to = m.text("relative_to");
      md.horizon = md.relative_to == "horizon";
      auto about = vec3(m, "about");
      if (norm(about) < 1e-9) {
        m.error(m.where("about"), "the rotation axis `about` is zero", "E029");
        about = {0, 1, 0};
      }
      md.about = unit(about);
      if (m.has("direction")) {
        auto dir = vec3(m, "direction");
        const double along = dir[0] * md.about[0] + dir[1] * md.about[1] + dir[2] * md.about[2];
        for (int i = 0; i < 3; ++i) dir[i] -= along * md.about[i];
        if (norm(dir) < 1e-6 * std::max(1.0, norm(vec3(m, "direction"))))
          m.error(m.where("direction"), "`direction` is parallel to `about`: the angle about it is undefined", "E029")
              .help("give a body direction perpendicular to the rotation axis");
        else
          md.direction = unit(dir);
      } else {
        md.direction = std::abs(md.about[0]) > 0.9 ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{1, 0, 0};
        const double along = md.direction[0] * md.about[0] + md.direction[1] * md.about[1] +
                             md.direction[2] * md.about[2];
        for (int i = 0; i < 3; ++i) md.direction[i] -= along * md.about[i];
        md.direction = unit(md.direction);
      }
      break;
    }
    case MeasureKind::kHeading: md.body = m.text("body"); break;
    case MeasureKind::kJoint:
      md.joint = m.text("joint");
      if (m.has("coordinate")) md.joint += fmt::format(".{}", m.integer("coordinate"));
      break;
    case MeasureKind::kConstant:
    case MeasureKind::kPlaceholder:
      if (m.has("value")) {
        const Expr* x = m.expr("value");
        md.value = x ? x->number : 0.0;
        if (x && x->dim != d.dim)
          m.error(x->range,
                  fmt::format("dimension mismatch: the value of sensor '{}' is {}, the range is {}", d.name,
                              x->dim.dimensionless() ? "dimensionless" : x->dim.name(),
                              d.dim.dimensionless() ? "dimensionless" : d.dim.name()),
                  "E011");
      }
      if (md.kind == MeasureKind::kPlaceholder) md.reason = m.text("reason");
      break;
    case MeasureKind::kNone: break;
  }
  // The dimension the kind measures must be the range's.
  Dim measured = d.dim;
  const char* what = "";
  switch (md.kind) {
    case MeasureKind::kInclinometer: case MeasureKind::kAngle: case MeasureKind::kHeading:
      measured = dims::angle, what = "an angle"; break;
    case MeasureKind::kDistance: case MeasureKind::kPosition: measured = dims::length, what = "a length"; break;
    case MeasureKind::kAccelerometer: measured = dims::acceleration, what = "an acceleration"; break;
    default: break;
  }
  if (measured != d.dim)
    m.error(m.key_range(),
            fmt::format("dimension mismatch: {} {} measurement reads {}, the range of sensor '{}' is {}", article, kind,
                        what, d.name, d.dim.dimensionless() ? "dimensionless" : d.dim.name()),
            "E011")
        .help(fmt::format("declare the range in a unit of {} ({})", measured.name(), measured.si_unit()));
  // Keys the kind does not take (the lowering above read only its own).
  if (m.entry())
    for (const Entry& c : m.entry()->children) {
      if (c.used) continue;
      c.used = true;
      m.error(c.key_range, fmt::format("'{}' does not apply to {} {} measurement", c.key, article, kind), "E012")
          .note(fmt::format("{} {} measurement takes: {}", article, kind, keys_of(*spec)));
    }
}

void lower_processing(Block& s, SensorDesc& d) {
  ProcessingDesc& p = d.processing;
  p.rate = s.number("rate");
  p.noise = quantity(s, d, "noise");
  p.bias = quantity(s, d, "bias");
  p.quantum = quantity(s, d, "quantum");
  p.filter = s.number("filter");
  p.latency = s.number("latency");
  if (s.has("seed")) {
    p.has_seed = true;
    p.seed = static_cast<std::uint64_t>(s.number("seed"));
  }
  const bool processed = p.rate > 0 || p.noise > 0 || p.bias != 0 || p.quantum > 0 || p.filter > 0 || p.latency > 0;
  if (processed && d.measure.kind == MeasureKind::kNone)
    s.error(s.key_range(), fmt::format("sensor '{}' has processing settings but no `measure`", d.name), "E013")
        .help("say what it measures (`measure signal { source = ... }`) or leave out rate, noise, bias, quantum, "
              "filter and latency");
}

void lower_sensors(Block& root, MachineDesc& m) {
  std::unordered_set<std::string> declared;  // sensor names (a linear-time duplicate check)
  Block sensors = root.child("sensors");
  for (const Key& k : measure_section.keys) root.session().mark_queried(&k);  // each kind reads its own keys
  if (sensors.present()) m.sensors.seed = static_cast<std::uint64_t>(sensors.number("seed"));
  for (Block s : sensors.all("sensor")) {
    SensorDesc d;
    d.name = s.label_text(0);
    d.unit = s.text("unit");
    d.doc = s.text("doc");
    d.discrete = s.boolean("discrete");
    Interval r = s.range("range");
    d.lo = r.lo;
    d.hi = r.hi;
    if (d.lo == d.hi)
      s.error(s.where("range"), fmt::format("the range of sensor '{}' is empty", d.name))
          .help("give the lowest and the highest value the sensor can report");
    const Expr* range = s.expr("range");
    if (range && range->kind == ExprKind::Range) d.dim = range->args[0].dim;
    if (!d.unit.empty()) {
      auto unit = parse_unit(d.unit);
      if (!unit) {
        s.error(s.where("unit"), fmt::format("unknown unit \"{}\"", d.unit), "E010");
      } else {
        d.unit_factor = unit->factor;
        d.unit_offset = unit->offset;
        if (unit->dim != d.dim)
          s.error(s.where("unit"),
                  fmt::format("dimension mismatch: unit \"{}\" is {}, the range is {}", d.unit,
                              unit->dim.name(), d.dim.name()),
                  "E011");
      }
    } else if (!d.dim.dimensionless()) {
      s.error(s.where("range"), fmt::format("the range is {} but the sensor declares no unit", d.dim.name()), "E011")
          .help(fmt::format("add `unit = \"{}\"`", d.dim.si_unit()));
    }
    if (!declared.insert(d.name).second)
      s.error(s.label(0)->range, fmt::format("sensor '{}' declared twice", d.name), "E027");
    d.nominal = 0.5 * (d.lo + d.hi);
    if (s.has("nominal")) {
      const Expr* x = s.expr("nominal");
      if (x && x->kind == ExprKind::Number) {
        if (x->dim != d.dim)
          s.error(x->range,
                  fmt::format("dimension mismatch: the nominal value of sensor '{}' is {}, the range is {}", d.name,
                              x->dim.dimensionless() ? "dimensionless" : x->dim.name(),
                              d.dim.dimensionless() ? "dimensionless" : d.dim.name()),
                  "E011")
              .help(d.dim.dimensionless() ? std::string("write a plain number")
                                          : fmt::format("write it in a unit of {} ({})", d.dim.name(), d.dim.si_unit()));
        else if (x->number < std::min(d.lo, d.hi) || x->number > std::max(d.lo, d.hi))
          s.error(x->range,
                  fmt::format("the nominal value {:g}{} of sensor '{}' lies outside its range {:g}..{:g}{}", x->number / d.unit_factor,
                              d.unit.empty() ? "" : " " + d.unit, d.name, d.lo / d.unit_factor, d.hi / d.unit_factor,
                              d.unit.empty() ? "" : " " + d.unit),
                  "E025")
              .help("give a value inside `range` (the value in ordinary operation, where the preview starts)");
        else
          d.nominal = x->number;
      }
    }
    Block measure = s.child("measure");
    if (measure.present()) lower_measure(measure, d);
    lower_processing(s, d);
    const SourceFile& f = s.session().sources.file(s.range().file);
    d.file = f.path;
    f.line_col(s.range().begin, d.line, d.column);
    m.sensors.sensors.push_back(std::move(d));
  }
}

const bool registered = register_schema<MachineDesc>(
    "sensors", "The sensor catalogue.",
    {block("sensors", {}, sensors_section, "the signals the machine publishes")}, &lower_sensors);

}  // namespace
}  // namespace hudsim::dsl
