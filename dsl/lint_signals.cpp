// hudlint: every gauge source of a HUD must be a sensor of the machine in use (the one the
// scenario imports, or the one the HUD file imports), with a display unit of the same dimension.
// (Condition sources are checked when conditions compile: E023/E024.)
#include <fmt/format.h>

#include "dsl/dsl_lint.h"

namespace hudsim::dsl {
namespace {

std::string a_dim(const Dim& d) {
  if (d.dimensionless()) return "dimensionless";
  std::string n = d.name();
  return (std::string_view("aeiou").find(n[0]) != std::string_view::npos ? "an " : "a ") + n;
}

void lint_signals(LintContext& c) {
  if (c.tree.hud_file < 0 || c.tree.machine_file < 0) return;
  if (c.tree.hud_file != c.root && c.tree.scenario_file != c.root) return;
  const SensorCatalogue& sensors = c.tree.machine.sensors;
  std::vector<std::string_view> names;
  for (const auto& s : sensors.sensors) names.push_back(s.name);
  for (const GaugeDesc& g : c.tree.hud.gauges) {
    if (g.source.empty()) continue;
    SourceRange where = c.session.range_at(g.file, g.line, g.column);
    const SensorDesc* s = sensors.find(g.source);
    if (!s) {
      Diagnostic& d = c.session.diags.error(
          "E023", where, fmt::format("gauge '{}' shows '{}', which is not a sensor of {}", g.name, g.source,
                                     c.tree.machine.source_file));
      suggest(d, g.source, names, "sensors");
      continue;
    }
    if (g.unit.name.empty()) continue;
    auto unit = parse_unit(g.unit.name);
    if (unit && unit->dim != s->dim)
      c.session.diags.error("E024", where,
                            fmt::format("gauge '{}' shows '{}' in {} ({}), but the sensor is {} ({})", g.name, g.source,
                                        g.unit.name, a_dim(unit->dim), a_dim(s->dim), s->unit.empty() ? "no unit" : s->unit));
  }
}

const bool registered = register_lint("signals", &lint_signals);

}  // namespace
}  // namespace hudsim::dsl
