// The machine's sensor catalogue: `sensors { sensor engine.speed { unit = "rpm" range = 0..2500 rpm ... } }`.
#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section sensor_section{
    "sensor",
    "One signal the machine publishes.",
    {
        prop("unit", text(), "display unit (km/h, rpm, deg, %, kg ...); its dimension must match the range")
            .defaults("\"\""),
        prop("range", any_range(), "declared range of the value; conditions and gauges are checked against it")
            .required(),
        prop("doc", text(), "what the sensor measures, one line").required(),
        prop("discrete", boolean(), "the signal takes whole values only (gear number)").defaults("off"),
    }};

const Section sensors_section{
    "sensors",
    "The sensor catalogue: the signals the HUD and scenarios may use.",
    {block("sensor", {label("name", name(), "signal name, e.g. engine.speed")}, sensor_section,
           "declares one signal")
         .many()}};

void lower_sensors(Block& root, MachineDesc& m) {
  Block sensors = root.child("sensors");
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
    for (const auto& other : m.sensors.sensors)
      if (other.name == d.name) s.error(s.label(0)->range, fmt::format("sensor '{}' declared twice", d.name), "E027");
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
